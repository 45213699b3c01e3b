// A main() for the fuzz targets without libFuzzer: runs LLVMFuzzerTestOneInput on every file
// given (directories are walked, in sorted order), so ctest replays each corpus with any
// compiler and every past crash stays fixed. Usage: replay_TARGET FILE_OR_DIR... (arguments
// starting with '-' are libFuzzer flags and ignored). CAUTERY_REPLAY_REPEAT=N runs the whole
// list N times (a throughput measurement: the summary gives inputs per CPU second).
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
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
                std::fprintf(stderr, "%s: cannot walk directory: %s\n", argv[i],
                             ec.message().c_str());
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

    long repeat = 1;
    if (const char* env = std::getenv("CAUTERY_REPLAY_REPEAT"); env != nullptr) {
        repeat = std::strtol(env, nullptr, 10);
        if (repeat < 1) {
            std::fprintf(stderr, "CAUTERY_REPLAY_REPEAT must be a positive count, not '%s'\n", env);
            return 2;
        }
    }
    std::vector<std::vector<std::uint8_t>> inputs(files.size());
    for (std::size_t i = 0; i < files.size(); ++i)
        if (!read_bytes(files[i], inputs[i])) {
            std::fprintf(stderr, "%s: cannot read\n", files[i].string().c_str());
            return 2;
        }

    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    for (long round = 0; round < repeat; ++round)
        for (std::size_t i = 0; i < files.size(); ++i) {
            // Named before it runs: if it crashes, this is the last line of the log.
            if (repeat == 1) {
                std::fprintf(stderr, "replay %s (%zu bytes)\n", files[i].string().c_str(),
                             inputs[i].size());
                std::fflush(stderr);
            }
            // A copy sized exactly, so reads past the end are caught by the sanitizers.
            std::vector<std::uint8_t> exact(inputs[i].begin(), inputs[i].end());
            static std::uint8_t empty_input = 0;  // libFuzzer never passes a null pointer either
            LLVMFuzzerTestOneInput(exact.empty() ? &empty_input : exact.data(), exact.size());
        }
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    const double runs = static_cast<double>(files.size()) * static_cast<double>(repeat);
    std::fprintf(stderr, "replayed %zu inputs", files.size());
    if (repeat > 1) std::fprintf(stderr, " x %ld", repeat);
    std::fprintf(stderr, " in %.2f s (%.2f cpu s, %.0f inputs per cpu s): no crash\n", s, cpu,
                 cpu > 0 ? runs / cpu : 0.0);
    return 0;
}
