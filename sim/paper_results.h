// The numbers of the paper's section 4 ("Removing Tetrahedra from a Manifold Mesh", Forest,
// Delingette, Ayache), transcribed from its four tables, for printing beside ours. Fractions
// in [0, 1].
#pragma once

#include <array>

namespace cautery::sim {

struct PaperRow {
    const char* mesh;
    int operations;
    // Importance of the algorithm.
    double removable, vertex_problems, edge_problems;
    // Algorithm on the vertices.
    double simple_path, extended_path, vertex_unresolved, vertex_cardinality;
    // Algorithm on the edges.
    double half_adjacency, whole_adjacency, edge_unresolved, edge_cardinality;
    // Global figures.
    double unsolved, mean_cardinality, problems_unsolved, problems_mean_cardinality;
};

inline constexpr std::array<PaperRow, 5> kPaperResults{{
    {"1 cylinder", 130, .893, .092, .015, .500, .417, .083, 3.1, .000, .500, .500, 6.0, .015, 1.2,
     .142, 3.5},
    {"2 thin sheet", 265, .623, .317, .060, .631, .226, .143, 3.1, .187, .375, .438, 4.7, .071, 1.8,
     .190, 3.3},
    {"3 liver 3970", 460, .841, .135, .024, .710, .226, .064, 2.9, .182, .273, .545, 5.0, .022, 1.3,
     .137, 3.0},
    {"4 liver 8454", 1448, .838, .144, .018, .644, .255, .101, 3.2, .462, .192, .346, 4.0, .021,
     1.3, .128, 3.3},
    {"5 liver 9933", 2268, .861, .133, .006, .631, .213, .156, 3.3, .429, .214, .357, 3.8, .023,
     1.3, .165, 3.3},
}};

}  // namespace cautery::sim
