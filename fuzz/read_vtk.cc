// Fuzz target: the legacy VTK reader (ASCII and big-endian BINARY unstructured grids) on
// arbitrary bytes, then both VTK writers and the reader again on whatever it accepted.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz/reader_checks.h"
#include "io/vtk.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace cautery;
    const std::string reader = "read_vtk";
    const std::string name = "input.vtk";
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    ReadResult r;
    if (!fuzz::run_reader(
            reader, [&] { return read_vtk(text, name); }, {{name, text}}, r))
        return 0;
    fuzz::check_read_result(reader, r, {"vtk-ascii", "vtk-binary"});

    for (const bool binary : {false, true}) {
        const std::string how = binary ? "to_vtk binary" : "to_vtk ascii";
        const std::string again_text = to_vtk(r.mesh, binary);
        ReadResult again;
        if (!fuzz::run_reader(
                reader, [&] { return read_vtk(again_text, "again.vtk"); },
                {{"again.vtk", again_text}}, again))
            fuzz::reader_fail(reader, "rejects what " + how + " wrote from its own result");
        fuzz::check_round_trip(reader, how, r.mesh, again.mesh, true, fuzz::EntitiesKept::kKept);
    }
    return 0;
}
