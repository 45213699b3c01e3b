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
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    ReadResult r;
    if (!fuzz::read_input("read_medit", read_medit, "mesh", text, {"medit"}, r)) return 0;
    fuzz::check_reads_back("read_medit", read_medit, "mesh", "to_medit", to_medit(r.mesh), r.mesh,
                           false, fuzz::EntitiesKept::kDropped);
    return 0;
}
