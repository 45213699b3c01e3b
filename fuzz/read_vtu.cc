// Fuzz target: the VTK XML .vtu reader (ascii, inline base64, appended raw or base64 data,
// uncompressed or zlib) on arbitrary bytes, then the .vtu writer in one of its encodings
// (chosen by the input's size) and the reader again on whatever it accepted.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz/reader_checks.h"
#include "io/vtu.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace cautery;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    ReadResult r;
    if (!fuzz::read_input("read_vtu", read_vtu, "vtu", text,
                          {"vtu-ascii", "vtu-binary", "vtu-zlib"}, r))
        return 0;

    using E = VtuWriteOptions::Encoding;
    static constexpr VtuWriteOptions kVariants[] = {{E::kAscii, false, true, false, 32768},
                                                    {E::kBinary, false, true, false, 32768},
                                                    {E::kAppendedRaw, false, false, true, 32768},
                                                    {E::kAppendedBase64, false, true, false, 32768},
                                                    {E::kBinary, true, false, false, 4096},
                                                    {E::kAppendedRaw, true, true, true, 1000}};
    const VtuWriteOptions& o = kVariants[size % std::size(kVariants)];
    const std::string how = "to_vtu variant " + std::to_string(size % std::size(kVariants));
    fuzz::check_reads_back("read_vtu", read_vtu, "vtu", how, to_vtu(r.mesh, o), r.mesh, true,
                           fuzz::EntitiesKept::kKept);
    return 0;
}
