# ClusterFuzzLite continuous builds (fuzz/README.md, "ClusterFuzzLite"): every push to main
# uploads its fuzz builds, so that code-change fuzzing can tell a crash a pull request brings
# from one main already had (and reports only the first).
name: ClusterFuzzLite continuous builds
on:
  push:
    branches:
      - main
permissions: read-all
jobs:
  Build:
    runs-on: ubuntu-latest
    concurrency:
      group: ${{ github.workflow }}-${{ matrix.sanitizer }}-${{ github.ref }}
      cancel-in-progress: true
    strategy:
      fail-fast: false
      matrix:
        sanitizer: [address, undefined]
    steps:
      - name: Build fuzzers (${{ matrix.sanitizer }})
        id: build
        uses: google/clusterfuzzlite/actions/build_fuzzers@v1
        with:
          language: c++
          sanitizer: ${{ matrix.sanitizer }}
          upload-build: true
