// Fuzz target: the MEDIT .mesh reader on arbitrary bytes, then the MEDIT writer and the reader
// again on whatever it accepted.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz/reader_checks.h"
#include "io/medit.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace cautery;
    const std::string reader = "read_medit";
    const std::string name = "input.mesh";
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    ReadResult r;
    if (!fuzz::run_reader(
            reader, [&] { return read_medit(text, name); }, {{name, text}}, r))
        return 0;
    fuzz::check_read_result(reader, r, {"medit"});

    const std::string again_text = to_medit(r.mesh);
    ReadResult again;
    if (!fuzz::run_reader(
            reader, [&] { return read_medit(again_text, "again.mesh"); },
            {{"again.mesh", again_text}}, again))
        fuzz::reader_fail(reader, "rejects what to_medit wrote from its own result");
    fuzz::check_round_trip(reader, "to_medit", r.mesh, again.mesh, false,
                           fuzz::EntitiesKept::kDropped);
    return 0;
}
