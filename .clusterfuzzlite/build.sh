#!/bin/bash -eu
# Builds every cautery fuzz target the ClusterFuzzLite / OSS-Fuzz way: $CXX with $CXXFLAGS (which
# carry the sanitizer and coverage flags, and -stdlib=libc++ in the base image), linked with
# $LIB_FUZZING_ENGINE, into $OUT, with seed corpora, dictionaries, options and the meshes the
# removal targets read ($OUT/cautery_meshes/). No CMake. TetGen is compiled from its source (the
# distribution's source package, fetched by the Dockerfile into $SRC/tetgen-*; TETGEN_SRC
# overrides) with the same compiler and standard library but without instrumentation; CGAL is
# header-only, over the C libraries GMP and MPFR, linked statically; zlib (io/'s compressed
# .vtu) is the one more library.
#
# Locally, with Debian's clang, libc++ (libc++-14-dev, libc++abi-14-dev) and a TetGen source tree:
#   CXX=clang++ CXXFLAGS="-O1 -g -stdlib=libc++ -fsanitize=address,undefined -fsanitize=fuzzer-no-link" \
#   LIB_FUZZING_ENGINE=-fsanitize=fuzzer OUT=/tmp/cautery-cfl TETGEN_SRC=/path/to/tetgen-1.5.0 \
#   .clusterfuzzlite/build.sh
# (Debian's libFuzzer runtime is a libstdc++ build: drop -stdlib=libc++ to link here; OSS-Fuzz's
# runtime carries a private libc++ and links with either.)
set -euo pipefail

repo=${CAUTERY_SRC:-}
if [[ -z "$repo" ]]; then
    if [[ -n "${SRC:-}" && -d "$SRC/cautery/core" ]]; then
        repo=$SRC/cautery
    else
        repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
    fi
fi
: "${CXX:?set CXX}" "${LIB_FUZZING_ENGINE:?set LIB_FUZZING_ENGINE}" "${OUT:?set OUT}"
CXXFLAGS=${CXXFLAGS:-}
work=${WORK:-$(mktemp -d)}/cautery-objects
mkdir -p "$work" "$OUT"
jobs=${CAUTERY_BUILD_JOBS:-$(nproc)}

tetgen_src=${TETGEN_SRC:-}
if [[ -z "$tetgen_src" && -n "${SRC:-}" ]]; then
    tetgen_src=$(find "$SRC" -maxdepth 1 -type d -name 'tetgen-*' | sort | head -n 1)
fi
[[ -n "$tetgen_src" && -f "$tetgen_src/tetgen.cxx" ]] || {
    echo "build.sh: no TetGen source (set TETGEN_SRC to a directory with tetgen.cxx)" >&2
    exit 1
}

# OSS-Fuzz's UBSan flags add -fsanitize=unsigned-integer-overflow (recoverable, not undefined
# behaviour): cautery's hashes and index arithmetic wrap on purpose, and so does libstdc++'s own
# string compare, so with halt_on_error every target stopped at its first input unless the runner
# set silence_unsigned_overflow=1. It is off here, as in the CMake fuzz preset (its `undefined`
# group has no unsigned overflow check), so that the build does not depend on the runner's options.
if [[ "$CXXFLAGS" == *unsigned-integer-overflow* ]]; then
    CXXFLAGS="$CXXFLAGS -fno-sanitize=unsigned-integer-overflow"
fi

# $CXXFLAGS without instrumentation: for TetGen (third-party code, not under test; the fuzzers
# run it in a forked child).
plain_flags=()
for f in $CXXFLAGS; do
    case "$f" in
        -fsanitize* | -fno-sanitize* | -fprofile-instr-generate | -fcoverage-mapping) ;;
        *) plain_flags+=("$f") ;;
    esac
done

# The standard library's out-of-line template code gets no coverage instrumentation, as in CMake
# (fuzz/coverage_ignorelist.txt; fuzz/README.md, "Throughput of removal_fast"): with the engine's
# coverage flags, every instrumented compile (the libraries and the targets' own sources) names it.
coverage_flags=()
[[ "$CXXFLAGS" == *fuzzer-no-link* || "$CXXFLAGS" == *-fsanitize-coverage=* ]] &&
    coverage_flags=("-fsanitize-coverage-ignorelist=$repo/fuzz/coverage_ignorelist.txt")

# The fuzz support (the harness, the mesh table, the readers' checks, the mutator) is the judge,
# not the code under test: as in the CMake build (fuzz/CMakeLists.txt, `fuzz_judge`) it keeps the
# sanitizers and gets no coverage instrumentation (its loops over every tet gave features that
# only cost libFuzzer's bookkeeping). $CXXFLAGS less the engine's coverage flags:
judge_flags=()
sanitized=0
for f in $CXXFLAGS; do
    case "$f" in
        -fsanitize=fuzzer-no-link | -fsanitize=fuzzer | -fsanitize-coverage=*) ;;
        *) judge_flags+=("$f") ;;
    esac
    case "$f" in
        -fsanitize=fuzzer-no-link | -fsanitize=fuzzer) ;;
        -fsanitize=*) sanitized=1 ;;
    esac
done
# Under the sanitizers UBSan's checks push core's one-line accessors (TetMesh::vertex, alive,
# neighbor) past clang's inline threshold: core/ and the judge get a higher one, as in CMake.
inline_flags=()
((sanitized)) && inline_flags=(-mllvm -inline-threshold=500)
# The fuzz preset is RelWithDebInfo: core's CAUTERY_ASSERTs are compiled out (NDEBUG) there, and
# here the same (the asserts are the debug and asan trees' business).
release_flags=(-DNDEBUG)

# Sources: the libraries (tests excluded), the fuzz support, then TetGen.
sources=()
for f in "$repo"/core/*.cc "$repo"/io/*.cc "$repo"/geom/*.cc "$repo"/gen/*.cc; do
    [[ "$f" == *_test.cc ]] || sources+=("$f")
done
sources+=("$repo/fuzz/fuzz_meshes.cc" "$repo/fuzz/removal_harness.cc" "$repo/fuzz/removal_input.cc"
    "$repo/fuzz/removal_mutator.cc" "$repo/fuzz/reader_checks.cc")

compile() {  # source -> object in $work, named after its folder and file
    local src=$1 obj extra=()
    obj="$work/$(basename "$(dirname "$src")")_$(basename "${src%.*}").o"
    case "$src" in
        */tetgen.cxx)
            # shellcheck disable=SC2086  # plain flags are a list
            $CXX $PLAIN_FLAGS -DTETLIBRARY -w -c "$src" -o "$obj"
            return ;;
        */predicates.cxx)  # Shewchuk's predicates must not be optimized (TetGen's makefile)
            # shellcheck disable=SC2086
            $CXX $PLAIN_FLAGS -O0 -w -c "$src" -o "$obj"
            return ;;
    esac
    # As in the CMake build: comparison tracing pays off in the parsers (io/), but in core's
    # loops over ids it only costs time; geom/ neither (its copies of core's out-of-line inline
    # functions were the ones the linker took). The judge (fuzz/) has no coverage at all.
    # (By the path inside the repository: the checkout's own path may contain /fuzz/.)
    local flags="$CXXFLAGS $COVERAGE_FLAGS" rel=${src#"$repo"/}
    case "$rel" in
        fuzz/*) flags=$JUDGE_FLAGS ;;
        core/* | geom/*)
            [[ "$CXXFLAGS" == *fuzzer-no-link* ]] && extra+=(-fno-sanitize-coverage=trace-cmp) ;;
    esac
    # shellcheck disable=SC2206  # a list of flags
    case "$rel" in core/* | fuzz/*) extra+=($INLINE_FLAGS) ;; esac
    # CGAL (geom/) over GMP and MPFR's C interface only: gmpxx is a libstdc++ library.
    [[ "$rel" == geom/* ]] && extra+=(-DBOOST_ALL_NO_LIB)
    # shellcheck disable=SC2086  # the flags are lists
    $CXX $flags $RELEASE_FLAGS "${extra[@]}" -std=c++20 -I"$repo" -isystem "$TETGEN_DIR" -c "$src" \
        -o "$obj"
}
export -f compile
PLAIN_FLAGS="${plain_flags[*]}"
JUDGE_FLAGS="${judge_flags[*]}"
INLINE_FLAGS="${inline_flags[*]}"
RELEASE_FLAGS="${release_flags[*]}"
COVERAGE_FLAGS="${coverage_flags[*]}"
TETGEN_DIR=$tetgen_src
export CXX CXXFLAGS PLAIN_FLAGS JUDGE_FLAGS INLINE_FLAGS RELEASE_FLAGS COVERAGE_FLAGS TETGEN_DIR repo work
printf '%s\n' "${sources[@]}" "$tetgen_src/tetgen.cxx" "$tetgen_src/predicates.cxx" |
    xargs -P "$jobs" -I{} bash -c 'compile "$@"' _ {}
rm -f "$work/libcautery_fuzz.a"
ar rcs "$work/libcautery_fuzz.a" "$work"/*.o

# Static GMP and MPFR (CGAL's exact arithmetic), so that the fuzzers run on a bare runner image.
gmp_libs=()
for lib in mpfr gmp; do
    a=$(find /usr/lib /usr/local/lib -name "lib$lib.a" 2>/dev/null | head -n 1)
    if [[ -n "$a" ]]; then gmp_libs+=("$a"); else gmp_libs+=("-l$lib"); fi
done

# target [extra sources...]: each target's own source (plus the mutator's libFuzzer hooks for
# the removal targets), linked with the library archive and the engine.
targets=(removal_fast removal_sequence differential_solver tetgen_input read_gmsh read_vtk
    read_vtu read_tetgen read_medit)
for t in "${targets[@]}"; do
    own=("$repo/fuzz/$t.cc")
    [[ "$t" == removal_fast || "$t" == removal_sequence ]] && own+=("$repo/fuzz/removal_mutator_hooks.cc")
    # shellcheck disable=SC2086
    $CXX $CXXFLAGS "${coverage_flags[@]}" $RELEASE_FLAGS -std=c++20 -I"$repo" "${own[@]}" "$work/libcautery_fuzz.a" "${gmp_libs[@]}" \
        $LIB_FUZZING_ENGINE -lz -o "$OUT/$t"
    if [[ -d "$repo/corpus/$t" ]]; then
        rm -f "$OUT/${t}_seed_corpus.zip"
        (cd "$repo/corpus/$t" && zip -q -r "$OUT/${t}_seed_corpus.zip" .)
    fi
    [[ -f "$repo/corpus/$t.dict" ]] && cp "$repo/corpus/$t.dict" "$OUT/$t.dict"
    [[ -f "$repo/corpus/$t.options" ]] && cp "$repo/corpus/$t.options" "$OUT/$t.options"
done

# Meshes the removal targets read at run time (found next to the binary): the families as
# pre-generated, so that an input means the same mesh here as in the repository's replay.
mkdir -p "$OUT/cautery_meshes"
cp "$repo"/corpus/meshes/*.msh "$OUT/cautery_meshes/"
for f in liver cylinder cube_low_res msh4_cube; do
    cp "$repo/data/meshes/$f.msh" "$OUT/cautery_meshes/"
done
echo "build.sh: ${#targets[@]} fuzz targets in $OUT"
