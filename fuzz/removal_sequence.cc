// Fuzz target: a removal sequence on a cached mesh. The input picks the mesh and then a
// versioned list of operations (solver removals, cautery steps, batches, single removals,
// undo); removal_harness.h checks every step. Format: fuzz/README.md, "removal_sequence".
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "fuzz/byte_reader.h"
#include "fuzz/fuzz_meshes.h"
#include "fuzz/removal_harness.h"

namespace {

using namespace cautery;
using namespace cautery::fuzz;

constexpr std::uint8_t kVersion = 1;
constexpr std::size_t kMaxOps = 48;          // longer inputs are cut: each op costs
constexpr std::size_t kMaxCauteryTets = 24;  // tets one cautery step may target
constexpr std::size_t kMaxBatch = 6;

enum Op : std::uint8_t { kRemoveKth, kCautery, kBatch, kSingle, kUndo, kNumOps };

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
    if (argc != nullptr && *argc > 0) set_program_path((*argv)[0]);
    preload_if_asked(all_mesh_keys());
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    ByteReader in(data, size);
    if (size < 5 || in.u8() != kVersion) return -1;  // not this encoding: keep out of the corpus
    const std::uint8_t family = in.u8(), size_index = in.u8(), seed = in.u8();
    const std::size_t period = 1 + in.u8() % 8;
    const FuzzMesh& base = fuzz_mesh(mesh_key(family, size_index, seed));
    RemovalHarness h(base, full_check_from_env());

    for (std::size_t n = 0; n < kMaxOps && !in.empty(); ++n) {
        const auto op = static_cast<Op>(in.u8() % kNumOps);
        switch (op) {
            case kRemoveKth: {
                const std::uint16_t k = in.u16();
                const SolverOptions o = solver_options_from_byte(in.u8());
                const TetId t = h.kth_alive(k);
                h.begin_op("remove alive tet #" + std::to_string(k) + " (tet " +
                           std::to_string(t.value()) + ") with " + describe(o));
                if (t.valid()) (void)h.remove_with_solver(t, o);
                break;
            }
            case kCautery: {
                const double fx = in.u8() / 255.0, fy = in.u8() / 255.0, fz = in.u8() / 255.0;
                const double fr = (1 + in.u8()) / 256.0;
                const SolverOptions o = solver_options_from_byte(in.u8());
                const Point3 d = base.hi - base.lo;
                const Point3 c{base.lo.x + fx * d.x, base.lo.y + fy * d.y, base.lo.z + fz * d.z};
                const double r = fr * 0.25 * std::sqrt(dot(d, d));
                h.begin_op("cautery at (" + std::to_string(c.x) + "," + std::to_string(c.y) + "," +
                           std::to_string(c.z) + ") radius " + std::to_string(r) + " with " +
                           describe(o));
                h.cautery(c, r, o, kMaxCauteryTets);
                break;
            }
            case kBatch: {
                const std::size_t count = 1 + in.u8() % kMaxBatch;
                std::vector<TetId> set;
                std::string desc = "batch of alive tets #";
                for (std::size_t i = 0; i < count; ++i) {
                    const std::uint16_t k = in.u16();
                    if (i > 0) desc += ',';
                    desc += std::to_string(k);
                    if (const TetId t = h.kth_alive(k); t.valid()) set.push_back(t);
                }
                h.begin_op(desc);
                h.remove_batch(std::move(set));
                break;
            }
            case kSingle: {
                const std::uint16_t k = in.u16();
                const TetId t = h.kth_alive(k);
                h.begin_op("single removal of alive tet #" + std::to_string(k) + " (tet " +
                           std::to_string(t.value()) + ")");
                if (t.valid()) h.remove_single(t);
                break;
            }
            case kUndo:
            case kNumOps:
                h.begin_op("undo");
                h.undo();
                break;
        }
        if ((n + 1) % period == 0) h.full_check();
    }
    h.begin_op("final full check");
    h.full_check(true);
#ifdef CAUTERY_FUZZ_REPLAY
    std::fprintf(stderr, "  %s\n", h.summary().c_str());
#endif
    return 0;
}
