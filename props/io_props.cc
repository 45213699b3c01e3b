// Property 8: every writer of io/ with its reader gives the mesh back exactly: the same points
// (bit for bit), the same tets in the same order and corner order, removed_at where the format
// keeps it (.vtk, .vtu), the labels everywhere and Gmsh's entities where the format has them
// (.vtk, .vtu, .msh). In memory for each writer and every encoding (Gmsh binary, .vtu zlib...),
// and through files by extension.
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>

#include "io/mesh_io.h"
#include "props/generators.h"
#include "props/prop_runner.h"

namespace cautery::props {
namespace {

struct Format {
    const char* name;
    bool keeps_removed_at;  //!< else it writes the alive tets only
    enum class Entities { kKept, kLabelsStandIn, kDropped } entities;
    std::function<ReadResult(const MeshData&)> round_trip;
    const char* reported;  //!< ReadResult::format
};

const std::vector<Format>& formats() {
    static const std::vector<Format> f = {
        {"gmsh 2.2", false, Format::Entities::kLabelsStandIn,
         [](const MeshData& m) { return read_gmsh(to_gmsh(m), "p.msh"); }, "gmsh-2.2"},
        {"vtk ascii", true, Format::Entities::kKept,
         [](const MeshData& m) { return read_vtk(to_vtk(m, false), "p.vtk"); }, "vtk-ascii"},
        {"vtk binary", true, Format::Entities::kKept,
         [](const MeshData& m) { return read_vtk(to_vtk(m, true), "p.vtk"); }, "vtk-binary"},
        {"vtu ascii", true, Format::Entities::kKept,
         [](const MeshData& m) { return read_vtu(to_vtu(m, false), "p.vtu"); }, "vtu-ascii"},
        {"vtu binary", true, Format::Entities::kKept,
         [](const MeshData& m) { return read_vtu(to_vtu(m, true), "p.vtu"); }, "vtu-binary"},
        {"tetgen", false, Format::Entities::kDropped,
         [](const MeshData& m) {
             const TetgenText t = to_tetgen(m);
             return read_tetgen(t.node, t.ele, "p.node", "p.ele");
         },
         "tetgen"},
        {"medit", false, Format::Entities::kDropped,
         [](const MeshData& m) { return read_medit(to_medit(m), "p.mesh"); }, "medit"},
    };
    return f;
}

//! Points equal bit for bit (so -0.0 and 0.0 differ, and no rounding hides).
bool same_bits(const std::vector<Point3>& a, const std::vector<Point3>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (auto [x, y] : {std::pair{a[i].x, b[i].x}, {a[i].y, b[i].y}, {a[i].z, b[i].z}})
            if (std::bit_cast<std::uint64_t>(x) != std::bit_cast<std::uint64_t>(y)) return false;
    return true;
}

//! A finite double from raw bits, so every exponent and mantissa pattern can turn up.
double finite_from_bits(std::uint64_t bits) {
    double d = std::bit_cast<double>(bits);
    if (!std::isfinite(d)) d = std::bit_cast<double>(bits & ~(std::uint64_t{1} << 62));
    return d;
}

//! A per-tet field as a reader gives it back: none when every entry is 0 (unlabelled).
std::vector<std::int32_t> as_read(std::vector<std::int32_t> v) {
    for (const std::int32_t x : v)
        if (x != 0) return v;
    return {};
}

//! Labels or entities for `n` tets: none, a few regions (0 among them), or any 32-bit values.
std::vector<std::int32_t> gen_tags(std::size_t n, const char* what) {
    const int kind = *choice(0, 3).as(std::string(what) + " (0 none, 1 few, 2 any)");
    count(what, kind == 0 ? "none" : kind == 1 ? "a few regions" : "any 32-bit values");
    std::vector<std::int32_t> v;
    if (kind == 0) return v;
    const auto values = *rc::gen::container<std::vector<std::int32_t>>(
        n, kind == 1 ? rc::gen::inRange<std::int32_t>(0, 4) : rc::gen::arbitrary<std::int32_t>());
    return values;
}

//! The mesh to write: a carved mesh (all tets with removed_at, or only the alive part), its
//! points optionally replaced by arbitrary finite doubles, with or without labels and entities.
MeshData mesh_to_write(const Scenario& s) {
    const Carver c = play(s);
    MeshData d = *rc::gen::arbitrary<bool>().as("alive part only") ? c.mesh().alive_data()
                                                                   : c.mesh().to_data();
    if (*choice(0, 3).as("coordinates (0 mesh, 1 round, 2 arbitrary bits)") == 2) {
        for (Point3& p : d.points) {
            const auto bits =
                *rc::gen::resize(100, rc::gen::arbitrary<std::array<std::uint64_t, 3>>());
            p = {finite_from_bits(bits[0]), finite_from_bits(bits[1]), finite_from_bits(bits[2])};
        }
    } else if (*choice(0, 2) == 1) {
        for (Point3& p : d.points) p = {std::round(p.x * 1e3) / 1e3, -p.y, p.z * 1e-300};
    }
    d.labels = gen_tags(d.tets.size(), "labels");
    d.entities = gen_tags(d.tets.size(), "entities");
    return d;
}

void expect_same(const MeshData& want, const ReadResult& got, const Format& f) {
    std::string why;
    if (!same_bits(want.points, got.mesh.points))
        why = "points differ";
    else if (want.tets != got.mesh.tets)
        why = "tets differ";
    else if (f.keeps_removed_at && want.removed_at != got.mesh.removed_at)
        why = "removed_at differs";
    else if (want.labels != got.mesh.labels)
        why = "labels differ";
    else if (want.entities != got.mesh.entities)
        why = "entities differ";
    else if (!f.keeps_removed_at && !got.mesh.removed_at.empty())
        why = "removed_at appeared";
    else if (got.skipped_elements != 0)
        why = "skipped elements";
    else if (got.format != f.reported)
        why = "format reported as '" + got.format + "'";
    if (!why.empty())
        throw CheckFailure(std::string(f.name) + " round trip of a mesh with " +
                           std::to_string(want.points.size()) + " points and " +
                           std::to_string(want.tets.size()) + " tets: " + why);
}

//! What reading back a file of format `f` must give: everything, or, for a format without cell
//! data, every point and only the alive tets with their labels (a removed tet written as a
//! plain tet would come back to life). Entities: kept, dropped, or (Gmsh) the labels when the
//! mesh has none, as every region must be an entity of its own in Gmsh.
MeshData what_the_format_keeps(const MeshData& d, const Format& f) {
    MeshData want;
    want.points = d.points;
    for (std::size_t t = 0; t < d.tets.size(); ++t) {
        if (!f.keeps_removed_at && !d.removed_at.empty() && d.removed_at[t] >= 0) continue;
        want.tets.push_back(d.tets[t]);
        if (f.keeps_removed_at && !d.removed_at.empty()) want.removed_at.push_back(d.removed_at[t]);
        if (!d.labels.empty()) want.labels.push_back(d.labels[t]);
        if (!d.entities.empty()) want.entities.push_back(d.entities[t]);
    }
    if (f.entities == Format::Entities::kDropped) want.entities.clear();
    if (f.entities == Format::Entities::kLabelsStandIn && want.entities.empty())
        want.entities = want.labels;
    want.labels = as_read(want.labels);
    want.entities = as_read(want.entities);
    return want;
}

CAUTERY_PROP(RoundTrip, EveryWriterWithItsReader, 100, ()) {
    const Scenario s = *gen_scenario().as("scenario");
    const MeshData d = mesh_to_write(s);
    for (const Format& f : formats()) {
        expect_same(what_the_format_keeps(d, f), f.round_trip(d), f);
        count("round trips", f.name);
    }
}

//! Gmsh 4.1 gives a physical group to an entity, not to a tet. Where an entity of `want` holds
//! tets of several labels, what comes back must still tell the (entity, label) pairs apart:
//! the tets of a pair share an entity, different pairs have different ones, and the first pair
//! of an entity (in tet order) keeps its tag. Returns the problem, or "".
std::string split_entities_problem(const MeshData& want, const MeshData& got) {
    if (want.entities.empty() || got.entities.size() != want.entities.size())
        return want.entities == got.entities ? "" : "entities differ";
    std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> by_pair;
    std::map<std::int32_t, std::pair<std::int32_t, std::int32_t>> by_got;
    std::set<std::int32_t> first_seen;
    for (std::size_t t = 0; t < want.entities.size(); ++t) {
        const std::pair<std::int32_t, std::int32_t> pair{want.entities[t],
                                                         want.labels.empty() ? 0 : want.labels[t]};
        const std::int32_t e = got.entities[t];
        const auto [a, fresh_pair] = by_pair.emplace(pair, e);
        const auto [b, fresh_entity] = by_got.emplace(e, pair);
        if (a->second != e || b->second != pair)
            return "tet " + std::to_string(t) + ": entities mix up (entity, label) pairs";
        if (fresh_pair && first_seen.insert(pair.first).second && e != pair.first)
            return "tet " + std::to_string(t) + ": the first pair of entity " +
                   std::to_string(pair.first) + " came back as entity " + std::to_string(e);
    }
    return "";
}

//! Every encoding of the two writers that have options: Gmsh 2.2 and 4.1, ASCII and binary in
//! both byte orders; .vtu ascii, inline, appended raw and base64, zlib with small and large
//! blocks, UInt32 and UInt64 headers, both byte orders.
CAUTERY_PROP(RoundTrip, EveryEncoding, 60, ()) {
    const Scenario s = *gen_scenario().as("scenario");
    const MeshData d = mesh_to_write(s);
    GmshWriteOptions g;
    g.version = *rc::gen::arbitrary<bool>() ? GmshWriteOptions::Version::k41
                                            : GmshWriteOptions::Version::k22;
    g.binary = *rc::gen::arbitrary<bool>();
    g.big_endian = g.binary && *rc::gen::arbitrary<bool>();
    const bool v41 = g.version == GmshWriteOptions::Version::k41;
    const std::string gname = std::string(v41 ? "gmsh 4.1" : "gmsh 2.2") +
                              (g.binary ? (g.big_endian ? " binary BE" : " binary LE") : "");
    count("gmsh", gname);
    const Format gmsh{"gmsh", false, Format::Entities::kLabelsStandIn, nullptr,
                      v41 ? (g.binary ? "gmsh-4.1-binary" : "gmsh-4.1")
                          : (g.binary ? "gmsh-2.2-binary" : "gmsh-2.2")};
    MeshData want = what_the_format_keeps(d, gmsh);
    const ReadResult back = read_gmsh(to_gmsh(d, g), "p.msh");
    if (v41) {
        if (const std::string why = split_entities_problem(want, back.mesh); !why.empty())
            throw CheckFailure(gname + " round trip: " + why);
        want.entities = back.mesh.entities;  // checked just above
    }
    expect_same(want, back, gmsh);

    using E = VtuWriteOptions::Encoding;
    VtuWriteOptions v;
    v.encoding = static_cast<E>(*choice(0, 4).as("vtu encoding"));
    v.zlib = v.encoding != E::kAscii && *rc::gen::arbitrary<bool>();
    v.header64 = *rc::gen::arbitrary<bool>();
    v.big_endian = *rc::gen::arbitrary<bool>();
    v.block_size = std::array<std::size_t, 3>{3, 64, 32768}[*choice(0, 3)];
    count("vtu", std::to_string(static_cast<int>(v.encoding)) + (v.zlib ? " zlib" : ""));
    const Format vtu{"vtu", true, Format::Entities::kKept, nullptr,
                     v.encoding == E::kAscii ? "vtu-ascii"
                     : v.zlib                ? "vtu-zlib"
                                             : "vtu-binary"};
    expect_same(what_the_format_keeps(d, vtu), read_vtu(to_vtu(d, v), "p.vtu"), vtu);
}

CAUTERY_PROP(RoundTrip, ThroughFilesByExtension, 20, ()) {
    const Scenario s = *gen_scenario().as("scenario");
    const MeshData d = mesh_to_write(s);
    const auto dir =
        std::filesystem::temp_directory_path() / ("cautery-props-io-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    struct ByExtension {
        const char* ext;
        const Format& format;
    };
    const auto& f = formats();
    for (const ByExtension& e :
         {ByExtension{"msh", f[0]}, {"vtk", f[1]}, {"vtu", f[3]}, {"node", f[5]}, {"mesh", f[6]}}) {
        const std::string path = (dir / (std::string("m.") + e.ext)).string();
        write_mesh(path, d);
        expect_same(what_the_format_keeps(d, e.format), read_mesh(path), e.format);
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cautery::props
