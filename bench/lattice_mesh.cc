#include "bench/lattice_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "bench/workload.h"
#include "testkit/grid_mesh.h"

namespace cautery::bench {

MeshData lattice_mesh(std::size_t target_tets, std::uint64_t seed) {
    const int n = std::max(
        1, static_cast<int>(std::lround(std::cbrt(static_cast<double>(target_tets) / 6.0))));
    MeshData m = testkit::grid_mesh(n, n, n);
    Rng rng(seed ^ 0x6b75686eull);  // "kuhn"
    const auto jitter = [&rng] { return rng.uniform(-0.1, 0.1); };
    // Half of testkit's tets are oriented one way, half the other (odd and even permutations).
    // The largest move (0.17) is far below the smallest height of a Kuhn tet (0.58): none can
    // flip, which this checks.
    const auto volume = [&m](const std::array<std::uint32_t, 4>& t) {
        return signed_volume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]);
    };
    std::vector<char> positive(m.tets.size());
    for (std::size_t i = 0; i < m.tets.size(); ++i) positive[i] = volume(m.tets[i]) > 0;
    for (Point3& p : m.points) p = p + Point3{jitter(), jitter(), jitter()};
    for (std::size_t i = 0; i < m.tets.size(); ++i)
        if (!((positive[i] ? 1 : -1) * volume(m.tets[i]) > 1e-3))
            throw std::logic_error("lattice_mesh: a jittered tet is flat or inverted");
    return m;
}

}  // namespace cautery::bench
