# ClusterFuzzLite project file (fuzz/README.md, "ClusterFuzzLite"); the build is build.sh.
language: c++
sanitizers:
  - address
  - undefined
fuzzing_engines:
  - libfuzzer
