# ClusterFuzzLite / OSS-Fuzz image for cautery. The base image's clang builds with libc++, so
# Debian's libtet (a libstdc++ build) is not linked: the removal targets read the meshes
# pre-generated into corpus/meshes/ instead (see fuzz/README.md). Beyond the standard library
# only zlib is needed (io/ reads zlib-compressed .vtu).
FROM gcr.io/oss-fuzz-base/base-builder
RUN apt-get update && apt-get install -y zlib1g-dev
COPY . $SRC/cautery
WORKDIR $SRC/cautery
COPY .clusterfuzzlite/build.sh $SRC/
