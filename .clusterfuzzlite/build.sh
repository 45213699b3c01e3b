#!/bin/bash -eu
# Builds the cautery fuzz targets the OSS-Fuzz way: $CXX with $CXXFLAGS (which carry the
# sanitizer and coverage flags), linked with $LIB_FUZZING_ENGINE, into $OUT, with seed corpora,
# dictionaries, options, and the pre-generated meshes in $OUT/cautery_meshes/. No CMake and no
# TetGen or CGAL: core/, io/ and fuzz/ need only the standard library and zlib (io/'s
# compressed .vtu; tetgen_input is left out).
#
# Locally (clang + libFuzzer, libstdc++):
#   CXX=clang++ CXXFLAGS="-O1 -g -fsanitize=address,undefined -fsanitize=fuzzer-no-link" \
#   LIB_FUZZING_ENGINE=-fsanitize=fuzzer OUT=/tmp/cautery-cfl .clusterfuzzlite/build.sh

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

# The library sources (tests excluded) and the fuzz support code.
sources=()
for f in "$repo"/core/*.cc "$repo"/io/*.cc; do
    [[ "$f" == *_test.cc ]] || sources+=("$f")
done
sources+=("$repo/fuzz/fuzz_meshes.cc" "$repo/fuzz/removal_harness.cc" "$repo/fuzz/reader_checks.cc")

compile() {  # source -> object in $work, named after its folder and file
    local src=$1 obj extra=""
    obj="$work/$(basename "$(dirname "$src")")_$(basename "${src%.cc}").o"
    # As in the CMake build: comparison tracing pays off in the parsers (io/), but in core's
    # loops over ids and the harness's loops over every tet it only costs time.
    if [[ "$CXXFLAGS" == *fuzzer-no-link* && ( "$src" == */core/* || "$src" == */fuzz/* ) ]]; then
        extra="-fno-sanitize-coverage=trace-cmp"
    fi
    # shellcheck disable=SC2086  # CXXFLAGS is a list of flags
    $CXX $CXXFLAGS $extra -std=c++20 -I"$repo" -c "$src" -o "$obj"
}
export -f compile
export CXX CXXFLAGS repo work
printf '%s\n' "${sources[@]}" | xargs -P "$jobs" -I{} bash -c 'compile "$@"' _ {}
rm -f "$work/libcautery_fuzz.a"
ar rcs "$work/libcautery_fuzz.a" "$work"/*.o

targets=(removal_sequence differential_solver read_gmsh read_vtk read_vtu read_tetgen read_medit)
for t in "${targets[@]}"; do
    # shellcheck disable=SC2086
    $CXX $CXXFLAGS -std=c++20 -I"$repo" "$repo/fuzz/$t.cc" "$work/libcautery_fuzz.a" \
        $LIB_FUZZING_ENGINE -lz -o "$OUT/$t"
    if [[ -d "$repo/corpus/$t" ]]; then
        rm -f "$OUT/${t}_seed_corpus.zip"
        (cd "$repo/corpus/$t" && zip -q -r "$OUT/${t}_seed_corpus.zip" .)
    fi
    [[ -f "$repo/corpus/$t.dict" ]] && cp "$repo/corpus/$t.dict" "$OUT/$t.dict"
    [[ -f "$repo/corpus/$t.options" ]] && cp "$repo/corpus/$t.options" "$OUT/$t.options"
done

# Meshes the removal targets read at run time (found next to the binary).
mkdir -p "$OUT/cautery_meshes"
cp "$repo"/corpus/meshes/*.msh "$OUT/cautery_meshes/"
for f in liver cylinder cube_low_res msh4_cube; do
    cp "$repo/data/meshes/$f.msh" "$OUT/cautery_meshes/"
done
echo "build.sh: ${#targets[@]} fuzz targets in $OUT"
