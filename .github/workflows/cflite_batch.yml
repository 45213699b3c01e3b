# ClusterFuzzLite batch fuzzing (fuzz/README.md, "ClusterFuzzLite"): once a day, and by hand, an
# hour of fuzzing per sanitizer on the default branch's head, growing the corpus that code-change
# fuzzing starts from. Without a storage repository the corpus and crashes are kept as artifacts
# of the runs; with one (a repository of your own and a PERSONAL_ACCESS_TOKEN secret that can push
# to it) uncomment the storage-repo lines here and in the other cflite_*.yml files. Pruning runs
# in cflite_cron.yml, as batch fuzzing needs.
name: ClusterFuzzLite batch fuzzing
on:
  schedule:
    - cron: '17 2 * * *'
  workflow_dispatch:
permissions: read-all
jobs:
  BatchFuzzing:
    runs-on: ubuntu-latest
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
      - name: Run fuzzers (${{ matrix.sanitizer }})
        id: run
        uses: google/clusterfuzzlite/actions/run_fuzzers@v1
        with:
          github-token: ${{ secrets.GITHUB_TOKEN }}
          fuzz-seconds: 3600
          mode: 'batch'
          sanitizer: ${{ matrix.sanitizer }}
          output-sarif: true
          # storage-repo: https://${{ secrets.PERSONAL_ACCESS_TOKEN }}@github.com/OWNER/STORAGE-REPO.git
          # storage-repo-branch: main
          # storage-repo-branch-coverage: gh-pages
