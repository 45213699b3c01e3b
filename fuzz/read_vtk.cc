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
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    ReadResult r;
    if (!fuzz::read_input("read_vtk", read_vtk, "vtk", text, {"vtk-ascii", "vtk-binary"}, r))
        return 0;
    for (const bool binary : {false, true})
        fuzz::check_reads_back("read_vtk", read_vtk, "vtk",
                               binary ? "to_vtk binary" : "to_vtk ascii", to_vtk(r.mesh, binary),
                               r.mesh, true, fuzz::EntitiesKept::kKept);
    return 0;
}
