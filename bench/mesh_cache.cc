#include "bench/mesh_cache.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "bench/lattice_mesh.h"

#include "gen/generators.h"

namespace cautery::bench {

namespace {

// Layout (native byte order; the cache is local to one machine):
//   "CAUTBNCH" | u32 version | u32 zero | u64 points | u64 tets | f64 generate seconds |
//   points (3 x f64 each) | tets (4 x u32 each) | u64 FNV-1a of every byte before it.
constexpr char kMagic[8] = {'C', 'A', 'U', 'T', 'B', 'N', 'C', 'H'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8 + 8 + 8;

std::uint64_t fnv1a(const unsigned char* p, std::size_t n,
                    std::uint64_t h = 14695981039346656037ull) {
    for (std::size_t i = 0; i < n; ++i) {
        h ^= p[i];
        h *= 1099511628211ull;
    }
    return h;
}

template <class T>
void put(std::vector<unsigned char>& out, const T& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    out.insert(out.end(), p, p + sizeof(T));
}

template <class T>
T get(const std::vector<unsigned char>& in, std::size_t& at) {
    T v;
    std::memcpy(&v, in.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
}

[[noreturn]] void fail(const std::string& path, std::size_t offset, const std::string& problem) {
    throw std::runtime_error(path + ": byte " + std::to_string(offset) + ": " + problem);
}

}  // namespace

std::string MeshSpec::file_name() const {
    return shape + "-" + std::to_string(target) + "-s" + std::to_string(seed) + ".mesh";
}

std::string cache_directory(const std::string& flag) {
    if (!flag.empty()) return flag;
    if (const char* env = std::getenv("CAUTERY_BENCH_CACHE"); env != nullptr && *env != '\0')
        return env;
    return CAUTERY_BENCH_DEFAULT_CACHE;
}

void write_cache_file(const std::string& path, const MeshData& data, double generate_seconds) {
    std::vector<unsigned char> out;
    out.reserve(kHeaderBytes + 24 * data.points.size() + 16 * data.tets.size() + 8);
    out.insert(out.end(), kMagic, kMagic + 8);
    put(out, kVersion);
    put(out, std::uint32_t{0});
    put(out, static_cast<std::uint64_t>(data.points.size()));
    put(out, static_cast<std::uint64_t>(data.tets.size()));
    put(out, generate_seconds);
    for (const Point3& p : data.points) {
        put(out, p.x);
        put(out, p.y);
        put(out, p.z);
    }
    for (const auto& t : data.tets)
        for (std::uint32_t v : t) put(out, v);
    put(out, fnv1a(out.data(), out.size()));

    const std::string tmp =
        path + ".tmp" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (!f) throw std::runtime_error(tmp + ": cannot open for writing");
        f.write(reinterpret_cast<const char*>(out.data()),
                static_cast<std::streamsize>(out.size()));
        if (!f) throw std::runtime_error(tmp + ": write failed");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw std::runtime_error(path + ": cannot rename the temporary file into place");
    }
}

CachedMesh read_cache_file(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw std::runtime_error(path + ": cannot open");
    const std::vector<unsigned char> in((std::istreambuf_iterator<char>(f)),
                                        std::istreambuf_iterator<char>());
    if (in.size() < kHeaderBytes + 8) fail(path, in.size(), "truncated header");
    if (std::memcmp(in.data(), kMagic, 8) != 0)
        fail(path, 0, "not a cautery bench mesh (bad magic)");
    std::size_t at = 8;
    const auto version = get<std::uint32_t>(in, at);
    if (version != kVersion)
        fail(
            path, 8,
            "format version " + std::to_string(version) + ", expected " + std::to_string(kVersion));
    at += 4;
    const auto np = get<std::uint64_t>(in, at);
    const auto nt = get<std::uint64_t>(in, at);
    CachedMesh result;
    result.generate_seconds = get<double>(in, at);
    // Compare counts against the size first, so a corrupt count cannot overflow the products.
    const std::uint64_t payload = in.size() - kHeaderBytes - 8;
    if (np > payload / 24 || nt > payload / 16 || 24 * np + 16 * nt != payload)
        fail(path, 16,
             std::to_string(np) + " points and " + std::to_string(nt) +
                 " tets do not match the file size " + std::to_string(in.size()));
    std::size_t end = in.size() - 8;
    std::size_t sum_at = end;
    if (get<std::uint64_t>(in, sum_at) != fnv1a(in.data(), end))
        fail(path, end, "checksum mismatch (file corrupt)");
    result.data.points.resize(np);
    for (auto& p : result.data.points) {
        p.x = get<double>(in, at);
        p.y = get<double>(in, at);
        p.z = get<double>(in, at);
    }
    result.data.tets.resize(nt);
    for (auto& t : result.data.tets)
        for (auto& v : t) {
            v = get<std::uint32_t>(in, at);
            if (v >= np) fail(path, at - 4, "vertex index " + std::to_string(v) + " out of range");
        }
    result.from_cache = true;
    return result;
}

CachedMesh load_or_generate(const MeshSpec& spec, const std::string& dir) {
    if (spec.shape == kLatticeShape) {  // about a second at 10M tets: not worth a cache file
        const auto t0 = std::chrono::steady_clock::now();
        CachedMesh lattice;
        lattice.data = lattice_mesh(spec.target, spec.seed);
        lattice.generate_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return lattice;
    }
    const std::string path = (std::filesystem::path(dir) / spec.file_name()).string();
    if (std::filesystem::exists(path)) {
        try {
            return read_cache_file(path);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "cautery_bench: %s; regenerating\n", e.what());
        }
    }
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec)
        throw std::runtime_error(dir + ": cannot create the mesh cache directory: " + ec.message());
    std::fprintf(stderr, "cautery_bench: generating %s %zu (seed %llu) with TetGen...\n",
                 spec.shape.c_str(), spec.target, static_cast<unsigned long long>(spec.seed));
    const auto t0 = std::chrono::steady_clock::now();
    CachedMesh result;
    result.data = gen::generate(spec.shape, spec.target, spec.seed);
    result.generate_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "cautery_bench: %zu tets in %.1f s -> %s\n", result.data.tets.size(),
                 result.generate_seconds, path.c_str());
    write_cache_file(path, result.data, result.generate_seconds);
    return result;
}

}  // namespace cautery::bench
