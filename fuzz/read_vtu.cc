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
    const std::string reader = "read_vtu";
    const std::string name = "input.vtu";
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    ReadResult r;
    if (!fuzz::run_reader(
            reader, [&] { return read_vtu(text, name); }, {{name, text}}, r))
        return 0;
    fuzz::check_read_result(reader, r, {"vtu-ascii", "vtu-binary", "vtu-zlib"});

    using E = VtuWriteOptions::Encoding;
    static constexpr VtuWriteOptions kVariants[] = {{E::kAscii, false, true, false, 32768},
                                                    {E::kBinary, false, true, false, 32768},
                                                    {E::kAppendedRaw, false, false, true, 32768},
                                                    {E::kAppendedBase64, false, true, false, 32768},
                                                    {E::kBinary, true, false, false, 4096},
                                                    {E::kAppendedRaw, true, true, true, 1000}};
    const VtuWriteOptions& o = kVariants[size % std::size(kVariants)];
    const std::string how = "to_vtu variant " + std::to_string(size % std::size(kVariants));
    const std::string again_text = to_vtu(r.mesh, o);
    ReadResult again;
    if (!fuzz::run_reader(
            reader, [&] { return read_vtu(again_text, "again.vtu"); }, {{"again.vtu", again_text}},
            again))
        fuzz::reader_fail(reader, "rejects what " + how + " wrote from its own result");
    fuzz::check_round_trip(reader, how, r.mesh, again.mesh, true, fuzz::EntitiesKept::kKept);
    return 0;
}
