# ClusterFuzzLite / OSS-Fuzz image for cautery. The base image's clang builds with libc++, so
# Debian's libtet (a libstdc++ build) is not linked: the removal targets read the meshes
# pre-generated into corpus/meshes/ instead (see fuzz/README.md). Only the standard library
# is needed, so nothing is installed beyond the base image.
FROM gcr.io/oss-fuzz-base/base-builder
COPY . $SRC/cautery
WORKDIR $SRC/cautery
COPY .clusterfuzzlite/build.sh $SRC/
