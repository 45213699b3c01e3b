// The global half of "two tets meet only in a common face, edge or vertex" (definition 2.1):
// pairs of tets that intersect anywhere else, found with CGAL's box intersection (every pair
// whose bounding boxes touch) and judged with exact orientation predicates. The local half,
// across shared faces, is check_geometry's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/conformal_validator.h"
#include "core/mesh_data.h"

namespace cautery {

struct IntersectingPair {
    std::uint32_t a, b;  //!< tet ids, a < b
    int shared;          //!< how many vertices the two tets share (0, 1 or 2)
    std::string why;     //!< e.g. "intersect (sharing no vertex)"
};

struct IntersectionReport {
    std::size_t candidates = 0;           //!< pairs whose boxes touch
    std::size_t found = 0;                //!< intersecting pairs, all of them
    std::vector<IntersectingPair> pairs;  //!< the first `max_pairs` of them, by (a, b)
    [[nodiscard]] bool ok() const { return found == 0; }
    //! Adds each kept pair to `report` as a problem, and a line counting the ones not kept.
    void append_to(ConformalReport& report) const;
};

//! \brief The pairs of alive tets of `data` whose closed sets meet outside the face, edge or
//! vertex they share: sharing no vertex, they must not touch at all; sharing one vertex, they
//! must meet only there; sharing an edge, only along it. Pairs sharing a face (check_geometry's
//! face test) or all four vertices (a duplicate: check_conformal_combinatorial's) are not
//! judged here, nor are tets that are flat, repeat a vertex, have a vertex index out of range or
//! a non-finite coordinate (the other checks report those). Exact: a touch counts, however
//! small. Keeps the `max_pairs` smallest pairs by (a, b); `found` counts them all.
[[nodiscard]] IntersectionReport find_intersections(const MeshData& data,
                                                    std::size_t max_pairs = 1000);

}  // namespace cautery
