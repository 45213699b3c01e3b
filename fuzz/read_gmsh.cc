// Fuzz target: the Gmsh reader (legacy $NOD/$ELM, 2.2 and 4.1 ASCII) on arbitrary bytes, then
// the Gmsh 2.2 writer and reader again on whatever it accepted.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz/reader_checks.h"
#include "io/gmsh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace cautery;
    const std::string reader = "read_gmsh";
    const std::string name = "input.msh";
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    ReadResult r;
    if (!fuzz::run_reader(
            reader, [&] { return read_gmsh(text, name); }, {{name, text}}, r))
        return 0;
    fuzz::check_read_result(reader, r, {"gmsh-legacy", "gmsh-2.2", "gmsh-4.1"});

    const std::string again_text = to_gmsh(r.mesh);
    ReadResult again;
    if (!fuzz::run_reader(
            reader, [&] { return read_gmsh(again_text, "again.msh"); }, {{"again.msh", again_text}},
            again))
        fuzz::reader_fail(reader, "rejects what to_gmsh wrote from its own result");
    fuzz::check_round_trip(reader, "to_gmsh", r.mesh, again.mesh, false,
                           fuzz::EntitiesKept::kLabelsStandIn);
    return 0;
}
