// A main() for the fuzz targets without libFuzzer: runs LLVMFuzzerTestOneInput on every file
// given (directories are walked, in sorted order), so ctest replays each corpus with any
// compiler and every past crash stays fixed. Usage: replay_TARGET FILE_OR_DIR... (arguments
// starting with '-' are libFuzzer flags and ignored).
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
// Optional in a fuzz target, as in libFuzzer.
extern "C" __attribute__((weak)) int LLVMFuzzerInitialize(int* argc, char*** argv);

namespace {

namespace fs = std::filesystem;

bool read_bytes(const fs::path& path, std::vector<std::uint8_t>& out) {
    std::ifstream f(path, std::ios::binary);
    if (!f) return false;
    out.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    return !f.bad();
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s FILE_OR_DIR...\n", argv[0]);
        return 2;
    }
    if (LLVMFuzzerInitialize != nullptr) LLVMFuzzerInitialize(&argc, &argv);

    std::vector<fs::path> files;
    for (int i = 1; i < argc; ++i) {
        if (argv[i][0] == '-') continue;  // libFuzzer flags (-runs=0 ...): a drop-in for fuzz_*
        const fs::path arg(argv[i]);
        std::error_code ec;
        if (fs::is_directory(arg, ec)) {
            for (const auto& e : fs::recursive_directory_iterator(arg, ec))
                if (e.is_regular_file()) files.push_back(e.path());
            if (ec) {
                std::fprintf(stderr, "%s: cannot walk directory: %s\n", argv[i], ec.message().c_str());
                return 2;
            }
        } else if (fs::is_regular_file(arg, ec)) {
            files.push_back(arg);
        } else {
            std::fprintf(stderr, "%s: no such file or directory\n", argv[i]);
            return 2;
        }
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) {
        std::fprintf(stderr, "no input files under the given paths\n");
        return 2;
    }

    const auto start = std::chrono::steady_clock::now();
    std::vector<std::uint8_t> bytes;
    for (const auto& f : files) {
        if (!read_bytes(f, bytes)) {
            std::fprintf(stderr, "%s: cannot read\n", f.string().c_str());
            return 2;
        }
        // Named before it runs: if it crashes, this is the last line of the log.
        std::fprintf(stderr, "replay %s (%zu bytes)\n", f.string().c_str(), bytes.size());
        std::fflush(stderr);
        // A copy sized exactly, so reads past the end are caught by the sanitizers.
        std::vector<std::uint8_t> exact(bytes.begin(), bytes.end());
        static std::uint8_t empty_input = 0;  // libFuzzer never passes a null pointer either
        LLVMFuzzerTestOneInput(exact.empty() ? &empty_input : exact.data(), exact.size());
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "replayed %zu inputs in %.2f s: no crash\n", files.size(), s);
    return 0;
}
