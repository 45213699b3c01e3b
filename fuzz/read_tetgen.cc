// Fuzz target: the TetGen .node/.ele reader. The input is the .node text, a NUL byte, then the
// .ele text (no NUL: all .node, empty .ele). Then the writer and the reader again.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz/reader_checks.h"
#include "io/tetgen_format.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace cautery;
    const std::string reader = "read_tetgen";
    const std::string node_name = "input.node", ele_name = "input.ele";
    const std::string_view all(reinterpret_cast<const char*>(data), size);
    const std::size_t cut = all.find('\0');
    const std::string_view node = all.substr(0, cut);
    const std::string_view ele =
        cut == std::string_view::npos ? std::string_view() : all.substr(cut + 1);
    ReadResult r;
    if (!fuzz::run_reader(
            reader, [&] { return read_tetgen(node, ele, node_name, ele_name); },
            {{node_name, node}, {ele_name, ele}}, r))
        return 0;
    fuzz::check_read_result(reader, r, {"tetgen"});

    const TetgenText again_text = to_tetgen(r.mesh);
    ReadResult again;
    if (!fuzz::run_reader(
            reader,
            [&] { return read_tetgen(again_text.node, again_text.ele, "again.node", "again.ele"); },
            {{"again.node", again_text.node}, {"again.ele", again_text.ele}}, again))
        fuzz::reader_fail(reader, "rejects what to_tetgen wrote from its own result");
    fuzz::check_round_trip(reader, "to_tetgen", r.mesh, again.mesh, false,
                           fuzz::EntitiesKept::kDropped);
    return 0;
}
