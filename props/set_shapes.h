// The shapes of tet sets the 3.3.2 property draws, among them those that break set tests: tets
// of one star that share only its centre (a bow-tie, whose removal leaves an inner vertex's link
// an annulus), tets that share only an edge (splitting its fan), a whole star (the vertex or
// edge disappears), and a tube of tets between two separate places of the surface (a tunnel).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "props/reference_mesh.h"

namespace cautery::props {

enum class SetShape {
    blob,        //!< face-connected tets around the seed
    star_part,   //!< some tets of a star of one of the seed's corners
    scattered,   //!< tets anywhere
    bow_tie,     //!< tets of one star pairwise sharing only its centre (an inner one if any)
    edge_only,   //!< tets around one edge pairwise sharing only that edge (an inner one if any)
    whole_star,  //!< every alive tet around a corner or an edge of the seed, or all but one
    tunnel,      //!< a face path from the surface through the seed to another part of it
};
[[nodiscard]] const char* to_string(SetShape s);

//! \brief A set of alive tets of `m` of the given shape, grown from the alive tet `seed`:
//! sorted, holding the seed (a bow-tie: the nearest tet with an inner corner, when the seed has
//! none), of about `size` tets (fewer when the mesh has no room). `pick(n)`
//! draws a number below n (n >= 1): the caller's randomness.
[[nodiscard]] std::vector<std::uint32_t> grow_set(
    const ReferenceMesh& m, std::uint32_t seed, SetShape shape, std::size_t size,
    const std::function<std::uint32_t(std::uint32_t)>& pick);

//! \brief For bow-ties: is the centre the set's tets share an inner vertex (its link a sphere)?
[[nodiscard]] bool shares_only_an_inner_vertex(const ReferenceMesh& m,
                                               const std::vector<std::uint32_t>& set);

}  // namespace cautery::props
