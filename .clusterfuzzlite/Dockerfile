# ClusterFuzzLite / OSS-Fuzz image for cautery (fuzz/README.md, "ClusterFuzzLite"). The base
# image's clang builds with libc++, so no prebuilt C++ library of the distribution can be linked:
# TetGen comes as the distribution's source package (built by build.sh with the same compiler),
# CGAL is header-only (over GMP and MPFR, C libraries), zlib is a C library (io/ reads
# zlib-compressed .vtu). The removal targets read the meshes
# pre-generated into corpus/meshes/.
FROM gcr.io/oss-fuzz-base/base-builder:v1
RUN sed -i 's/^# *deb-src/deb-src/' /etc/apt/sources.list && \
    apt-get update && \
    apt-get install -y --no-install-recommends dpkg-dev zip libcgal-dev libboost-dev libgmp-dev \
        libmpfr-dev zlib1g-dev && \
    cd $SRC && apt-get source tetgen && \
    rm -rf /var/lib/apt/lists/*
COPY . $SRC/cautery
WORKDIR $SRC/cautery
COPY .clusterfuzzlite/build.sh $SRC/
