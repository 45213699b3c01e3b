// Fuzz target: random point sets and small PLCs (boxes, extruded star polygons) handed to
// TetGen through gen/'s runner. TetGen's refusals (runtime_error) are fine; whatever it
// accepts must be conformal and manifold (independent validators), and is then carved.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/manifold_validator.h"
#include "core/tet_mesh.h"
#include "fuzz/byte_reader.h"
#include "fuzz/failure.h"
#include "fuzz/fuzz_meshes.h"
#include "fuzz/removal_harness.h"
#include "fuzz/removal_input.h"
#include "gen/tetgen_runner.h"
#include "geom/conformal_geometry.h"

namespace {

using namespace cautery;
using namespace cautery::fuzz;
using gen::detail::Plc;

constexpr std::uint8_t kVersion = 1;
constexpr std::size_t kMaxCarve = 16;
// TetGen finishes these inputs in well under a second; some invalid PLCs make its refinement
// loop forever (corpus/tetgen_input/regression-tetgen-hang-*): those runs are stopped and
// count as a refusal, like TetGen's own errors.
constexpr double kTetgenSeconds = 10;

enum Kind : std::uint8_t { kPoints, kBox, kPrism, kNumKinds };

// A coordinate in [0, 1]: fine (16 bits) or on a coarse 16-level grid, which makes duplicate,
// collinear and coplanar points common.
double coord(ByteReader& in, bool coarse) { return coarse ? (in.u8() % 16) / 15.0 : in.unit(); }

Plc points_input(ByteReader& in, bool coarse) {
    Plc plc;
    const std::size_t n = 4 + in.u8() % 60;
    for (std::size_t i = 0; i < n; ++i) {
        const double x = coord(in, coarse), y = coord(in, coarse), z = coord(in, coarse);
        plc.points.push_back({x, y, z});
    }
    return plc;
}

Plc box_input(ByteReader& in, bool coarse) {
    Plc plc;
    const double sx = 0.1 + 0.9 * in.u8() / 255.0, sy = 0.1 + 0.9 * in.u8() / 255.0,
                 sz = 0.1 + 0.9 * in.u8() / 255.0;
    for (int k = 0; k < 8; ++k)
        plc.points.push_back({(k & 1) ? sx : 0.0, (k & 2) ? sy : 0.0, (k & 4) ? sz : 0.0});
    plc.facets = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                  {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    const std::size_t interior = in.u8() % 30;
    for (std::size_t i = 0; i < interior; ++i) {
        const double x = 0.05 + 0.9 * coord(in, coarse), y = 0.05 + 0.9 * coord(in, coarse),
                     z = 0.05 + 0.9 * coord(in, coarse);
        plc.points.push_back({x * sx, y * sy, z * sz});
    }
    return plc;
}

// A star-shaped polygon around the z axis extruded to height h; `twist` turns the top so the
// side quads are no longer planar (an invalid PLC, to exercise TetGen's refusals).
Plc prism_input(ByteReader& in, bool coarse, bool twist) {
    Plc plc;
    const std::size_t k = 3 + in.u8() % 10;
    const double h = 0.1 + 0.9 * in.u8() / 255.0;
    const double turn = twist ? (in.u8() - 127.5) / 127.5 * 0.3 : 0.0;
    std::vector<double> angle(k), radius(k);
    double min_r = 1.0;
    for (std::size_t i = 0; i < k; ++i) {
        angle[i] = 2 * std::numbers::pi * (static_cast<double>(i) + 0.8 * (in.u8() / 255.0 - 0.5)) /
                   static_cast<double>(k);
        radius[i] = 0.3 + 0.7 * in.u8() / 255.0;
        min_r = std::min(min_r, radius[i]);
    }
    for (int level = 0; level < 2; ++level)
        for (std::size_t i = 0; i < k; ++i) {
            const double a = angle[i] + (level ? turn : 0.0);
            plc.points.push_back(
                {radius[i] * std::cos(a), radius[i] * std::sin(a), level ? h : 0.0});
        }
    std::vector<std::uint32_t> bottom, top;
    for (std::size_t i = 0; i < k; ++i) {
        bottom.push_back(static_cast<std::uint32_t>(k - 1 - i));
        top.push_back(static_cast<std::uint32_t>(k + i));
    }
    plc.facets = {bottom, top};
    for (std::size_t i = 0; i < k; ++i) {
        const auto a = static_cast<std::uint32_t>(i), b = static_cast<std::uint32_t>((i + 1) % k);
        plc.facets.push_back(
            {a, b, b + static_cast<std::uint32_t>(k), a + static_cast<std::uint32_t>(k)});
    }
    // Interior points well inside the star's kernel (a disc of radius min_r * cos(pi / k) / 2).
    const std::size_t interior = in.u8() % 20;
    const double core = 0.5 * min_r * std::cos(std::numbers::pi / static_cast<double>(k));
    for (std::size_t i = 0; i < interior; ++i) {
        const double a = 2 * std::numbers::pi * coord(in, coarse), r = core * coord(in, coarse);
        const double z = h * (0.05 + 0.9 * coord(in, coarse));
        plc.points.push_back({r * std::cos(a), r * std::sin(a), z});
    }
    return plc;
}

double bbox_volume(const std::vector<Point3>& pts) {
    Point3 lo = pts.front(), hi = pts.front();
    for (const Point3& p : pts) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    return (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
}

[[noreturn]] void die(const std::string& what, const std::string& switches, const Plc& plc) {
    report_and_abort("tetgen_input: " + what + "\nswitches '" + switches + "', " +
                     std::to_string(plc.points.size()) + " points, " +
                     std::to_string(plc.facets.size()) + " facets");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    ByteReader in(data, size);
    if (size < 4 || in.u8() != kVersion) return -1;
    const auto kind = static_cast<Kind>(in.u8() % kNumKinds);
    const std::uint8_t sw = in.u8();
    const bool coarse = (sw & 0x40) != 0;
    Plc plc = kind == kPoints ? points_input(in, coarse)
              : kind == kBox  ? box_input(in, coarse)
                              : prism_input(in, coarse, (sw & 0x80) != 0);

    // Switches: always quiet; refinement bounded so a mesh stays at a few thousand tets.
    static constexpr const char* kQuality[4] = {"", "q3.0", "q2.0", "q1.4"};
    static constexpr double kVolumeDivisor[4] = {0, 50, 300, 1500};
    std::string switches = kind == kPoints ? "Q" : "pQ";
    switches += kQuality[sw & 3];
    const double vol = bbox_volume(plc.points);
    if (kVolumeDivisor[(sw >> 2) & 3] > 0 && vol > 0) {
        char a[40];
        std::snprintf(a, sizeof a, "a%.6g", vol / kVolumeDivisor[(sw >> 2) & 3]);
        switches += a;
    }
    if (kind != kPoints && (sw & 0x10)) switches += "Y";
    if (sw & 0x20) switches += "M";

    MeshData mesh;
    try {
        mesh = gen::detail::run_tetgen(plc, switches, nullptr, kTetgenSeconds);
    } catch (const std::runtime_error& e) {
#ifdef CAUTERY_FUZZ_REPLAY
        std::fprintf(stderr, "  TetGen refused: %s\n", e.what());
#endif
        (void)e;
        return 0;  // TetGen refused (flat point set, intersecting facets...): not our failure
    }
    if (mesh.tets.empty()) return 0;

    // Whatever TetGen accepted: a conformal, manifold mesh, judged independently.
    for (const auto& t : mesh.tets)
        for (auto v : t)
            if (v >= mesh.points.size()) die("a tet index is out of range", switches, plc);
    if (const std::string c = conformal_summary(mesh); !c.empty())
        die("TetGen's mesh is not conformal:\n" + c, switches, plc);
    if (const ManifoldReport m = check_manifold(mesh); !m.ok())
        die("TetGen's mesh is not manifold:\n" + m.summary(), switches, plc);

    // Then carve it.
    const FuzzMesh fm = make_fuzz_mesh(std::move(mesh), "tetgen '" + switches + "'");
    static RemovalHarness h;
    h.reset(fm, full_check_from_env());
    const std::size_t carve = in.u8() % (kMaxCarve + 1);
    for (std::size_t i = 0; i < carve; ++i) {
        const std::uint16_t k = in.u16();
        RemovalOp op;
        op.kind = OpKind::remove_kth;
        op.k[0] = k;
        op.options = in.u8();
        h.run(op, RemovalLimits{});
    }
    finish_input(h);
    return 0;
}
