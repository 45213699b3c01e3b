// Writes the seed corpora of the reader fuzz targets: the real files of data/meshes,
// data/io-tests and data/io-tests/external (Gmsh, VTK 9, meshio and TetGen wrote those), the
// small reference meshes converted by every writer in every encoding (Gmsh binary in both byte
// orders, .vtu appended and zlib) with region labels, and truncated and corrupted variants
// (cut files, huge counts, a flipped byte, a dropped line).
// Usage: fuzz_make_reader_seeds REPO_DIR (writes REPO_DIR/corpus/read_*/).
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "io/mesh_io.h"

namespace {

namespace fs = std::filesystem;
using cautery::MeshData;

std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void spit(const fs::path& p, const std::string& s) {
    std::ofstream f(p, std::ios::binary);
    f << s;
}

// The first line holding a lone unsigned integer (a count, in every format here), replaced.
std::string with_count(const std::string& text, const std::string& count) {
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        const std::string line = text.substr(start, end - start);
        const bool number =
            !line.empty() && line.find_first_not_of("0123456789\r") == std::string::npos;
        if (number) return text.substr(0, start) + count + text.substr(end);
        start = end + 1;
    }
    return text;
}

std::string without_middle_line(const std::string& text) {
    const std::size_t mid = text.find('\n', text.size() / 2);
    if (mid == std::string::npos) return text;
    const std::size_t next = text.find('\n', mid + 1);
    return text.substr(0, mid) + (next == std::string::npos ? "" : text.substr(next));
}

// Seeds and their variants for one target; small files only get variants, and only when
// `variants` (the encodings of one writer share them: one set is enough).
void add(std::map<std::string, std::string>& seeds, const std::string& name,
         const std::string& text, bool variants = true) {
    seeds[name] = text;
    if (text.size() > 40000 || !variants) return;
    seeds[name + ".cut-third"] = text.substr(0, text.size() / 3);
    seeds[name + ".cut-two-thirds"] = text.substr(0, 2 * text.size() / 3);
    seeds[name + ".huge-count"] = with_count(text, "4000000000");
    seeds[name + ".overflow-count"] = with_count(text, "99999999999999999999999");
    seeds[name + ".no-middle-line"] = without_middle_line(text);
    std::string flipped = text;
    if (!flipped.empty()) flipped[flipped.size() / 2] = '\xff';
    seeds[name + ".flipped-byte"] = flipped;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace cautery;
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s REPO_DIR\n", argv[0]);
        return 2;
    }
    const fs::path repo(argv[1]);
    std::map<std::string, std::map<std::string, std::string>> targets;  // target -> seeds
    auto ext_target = [](const std::string& ext) -> std::string {
        if (ext == ".msh") return "read_gmsh";
        if (ext == ".vtk") return "read_vtk";
        if (ext == ".vtu") return "read_vtu";
        if (ext == ".mesh") return "read_medit";
        return "";
    };
    try {
        // Real files.
        std::vector<MeshData> small;
        for (const char* dir : {"data/meshes", "data/io-tests", "data/io-tests/external"}) {
            for (const auto& e : fs::directory_iterator(repo / dir)) {
                if (!e.is_regular_file()) continue;
                const std::string ext = e.path().extension().string();
                const std::string stem = e.path().stem().string();
                if (ext == ".node") {
                    const fs::path ele = fs::path(e.path()).replace_extension(".ele");
                    if (fs::exists(ele))
                        add(targets["read_tetgen"], stem + ".node+ele",
                            slurp(e.path()) + std::string(1, '\0') + slurp(ele));
                    continue;
                }
                const std::string t = ext_target(ext);
                if (t.empty()) continue;
                add(targets[t], e.path().filename().string(), slurp(e.path()));
                if (std::string(dir) == "data/meshes") {
                    MeshData m = read_mesh(e.path().string()).mesh;
                    if (m.tets.size() <= 700) small.push_back(std::move(m));
                }
            }
        }
        // Every writer on the small reference meshes, with three regions; vtk/vtu with
        // removed_at as well.
        for (std::size_t i = 0; i < small.size(); ++i) {
            MeshData m = small[i];
            const std::string n = "ref" + std::to_string(i);
            m.labels.assign(m.tets.size(), 0);
            for (std::size_t t = 0; t < m.tets.size(); ++t)
                m.labels[t] = static_cast<std::int32_t>(1 + t % 3);
            add(targets["read_gmsh"], n + ".to_gmsh", to_gmsh(m));
            for (const auto version :
                 {GmshWriteOptions::Version::k22, GmshWriteOptions::Version::k41})
                for (const int order : {0, 1, 2}) {  // ascii, binary LE, binary BE
                    const GmshWriteOptions o{version, order > 0, order == 2};
                    const std::string v = version == GmshWriteOptions::Version::k41 ? "41" : "22";
                    add(targets["read_gmsh"],
                        n + ".to_gmsh" + v +
                            (order == 0   ? ""
                             : order == 1 ? "-le"
                                          : "-be"),
                        to_gmsh(m, o), order == 1);
                }
            add(targets["read_medit"], n + ".to_medit", to_medit(m));
            const TetgenText tg = to_tetgen(m);
            add(targets["read_tetgen"], n + ".to_tetgen", tg.node + std::string(1, '\0') + tg.ele);
            m.removed_at.assign(m.tets.size(), -1);
            for (std::size_t t = 0; t < m.tets.size(); t += 3)
                m.removed_at[t] = static_cast<std::int32_t>(t);
            for (const bool binary : {false, true}) {
                const std::string b = binary ? ".binary" : ".ascii";
                add(targets["read_vtk"], n + ".to_vtk" + b, to_vtk(m, binary));
                add(targets["read_vtu"], n + ".to_vtu" + b, to_vtu(m, binary));
            }
            using E = VtuWriteOptions::Encoding;
            const std::pair<const char*, VtuWriteOptions> vtu[] = {
                {".appended", {E::kAppendedRaw, false, true, false, 32768}},
                {".appended-base64-be32", {E::kAppendedBase64, false, false, true, 32768}},
                {".zlib", {E::kBinary, true, true, false, 32768}},
                {".zlib-blocks-be32", {E::kBinary, true, false, true, 256}},
                {".appended-zlib", {E::kAppendedRaw, true, true, false, 512}}};
            for (const auto& [suffix, o] : vtu)
                add(targets["read_vtu"], n + ".to_vtu" + suffix, to_vtu(m, o),
                    std::string_view(suffix) == ".zlib");
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "make_reader_seeds: %s\n", e.what());
        return 1;
    }
    for (const auto& [target, seeds] : targets) {
        const fs::path dir = repo / "corpus" / target;
        fs::create_directories(dir);
        for (const auto& [name, text] : seeds) spit(dir / ("seed-" + name), text);
        std::printf("%s: %zu seeds\n", target.c_str(), seeds.size());
    }
    return 0;
}
