#include "props/paper_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cautery::props {

namespace {

using Set = std::vector<std::uint32_t>;

Set sorted_union(Set a, const Set& b) {
    a.insert(a.end(), b.begin(), b.end());
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    return a;
}

bool contains(const Set& s, std::uint32_t t) { return std::find(s.begin(), s.end(), t) != s.end(); }

// Has t a surface face through v?
bool touches_surface_at(const ReferenceMesh& m, std::uint32_t t, std::uint32_t v) {
    const int iv = m.corner(t, v);
    for (int f = 0; f < 4; ++f)
        if (f != iv && m.surface_face(t, f)) return true;
    return false;
}

// The pieces of the alive star of u once `cut` is taken out, joined through faces through u.
std::vector<Set> star_pieces(const ReferenceMesh& m, std::uint32_t u, const Set& cut) {
    Set star;
    for (std::uint32_t t : m.incident(u))
        if (m.alive(t) && !contains(cut, t)) star.push_back(t);
    return m.pieces_around(u, star);
}

bool local(const ReferenceMesh& m, std::uint32_t target, const Set& s) {
    return std::all_of(s.begin(), s.end(), [&](std::uint32_t t) { return m.touches(t, target); });
}

// 3.4.2: breadth-first paths inside the star of v, then the extended paths.
void vertex_search(const ReferenceMesh& m, std::uint32_t target, std::uint32_t v, int max_depth,
                   bool extended, bool restrict, Criterion criterion, ReferenceResult& out) {
    struct Node {
        std::uint32_t tet;
        std::size_t parent;
        int depth;
    };
    constexpr std::size_t kRoot = std::numeric_limits<std::size_t>::max();
    std::vector<Node> nodes{{target, kRoot, 1}};
    Set seen{target};
    const bool by_size = criterion == Criterion::cardinality;
    auto better = [&](const Set& s) {
        if (!out.found) return true;
        return by_size ? s.size() < out.tets.size()
                       : reference_volume(m, s) < reference_volume(m, out.tets);
    };
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const Node node = nodes[i];
        if (node.tet != target && touches_surface_at(m, node.tet, v)) {
            Set path;
            for (std::size_t k = i; k != kRoot; k = nodes[k].parent) path.push_back(nodes[k].tet);
            std::sort(path.begin(), path.end());
            // Breadth first: every later path is as large, though not as voluminous.
            if (!better(path)) {
                if (by_size) break;
                continue;
            }
            if (m.manifold_after_removing(path)) {
                out = {true, path, Strategy::simple_path, out.singularity};
            } else if (extended) {
                // "the path divides the adjacency of one of the tetrahedron vertices into two
                // connected components": try the path with each piece.
                for (std::uint32_t u : m.corners_of(sorted_union(path, {target}))) {
                    const std::vector<Set> pieces = star_pieces(m, u, path);
                    if (pieces.size() < 2) continue;
                    for (const Set& piece : pieces) {
                        const Set candidate = sorted_union(path, piece);
                        if (restrict && !local(m, target, candidate)) continue;
                        if (better(candidate) && m.manifold_after_removing(candidate))
                            out = {true, candidate, Strategy::extended_path, out.singularity};
                    }
                }
            }
            continue;
        }
        if (node.depth >= max_depth) continue;
        for (int f = 0; f < 4; ++f) {
            if (f == m.corner(node.tet, v)) continue;
            const std::uint32_t n = m.alive_across(node.tet, f);
            if (n == kNone || contains(seen, n)) continue;
            seen.push_back(n);
            nodes.push_back({n, i, node.depth + 1});
        }
    }
}

// The tets met walking around edge (a, b) from the target out through its face `exit`.
Set fan_side(const ReferenceMesh& m, std::uint32_t target, int exit, std::uint32_t a,
             std::uint32_t b) {
    Set side;
    std::uint32_t prev = target;
    std::uint32_t cur = m.alive_across(target, exit);
    while (cur != kNone && cur != target) {
        side.push_back(cur);
        std::uint32_t next = kNone;
        for (int f = 0; f < 4; ++f) {
            if (f == m.corner(cur, a) || f == m.corner(cur, b)) continue;
            const std::uint32_t n = m.alive_across(cur, f);
            if (n != prev) next = n;
        }
        prev = cur;
        cur = next;
    }
    std::sort(side.begin(), side.end());
    return side;
}

// 3.4.3: the two sides of the fan around the edge, then the whole fan.
void edge_search(const ReferenceMesh& m, std::uint32_t target, std::uint32_t a, std::uint32_t b,
                 Criterion criterion, ReferenceResult& out) {
    std::vector<int> exits;
    for (int f = 0; f < 4; ++f)
        if (f != m.corner(target, a) && f != m.corner(target, b)) exits.push_back(f);
    const Set left = sorted_union(fan_side(m, target, exits[0], a, b), {target});
    const Set right = sorted_union(fan_side(m, target, exits[1], a, b), {target});
    const bool left_first = criterion == Criterion::cardinality
                                ? left.size() <= right.size()
                                : reference_volume(m, left) <= reference_volume(m, right);
    for (const Set* s : {left_first ? &left : &right, left_first ? &right : &left})
        if (m.manifold_after_removing(*s)) {
            out = {true, *s, Strategy::half_adjacency, out.singularity};
            return;
        }
    const Set whole = sorted_union(left, right);
    if (m.manifold_after_removing(whole))
        out = {true, whole, Strategy::whole_adjacency, out.singularity};
}

}  // namespace

double reference_volume(const ReferenceMesh& m, const Set& s) {
    double sum = 0;
    for (std::uint32_t t : s) {
        const auto& c = m.tet(t);
        const Point3& a = m.point(c[0]);
        const double u[3] = {m.point(c[1]).x - a.x, m.point(c[1]).y - a.y, m.point(c[1]).z - a.z};
        const double v[3] = {m.point(c[2]).x - a.x, m.point(c[2]).y - a.y, m.point(c[2]).z - a.z};
        const double w[3] = {m.point(c[3]).x - a.x, m.point(c[3]).y - a.y, m.point(c[3]).z - a.z};
        const double det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
                           u[2] * (v[0] * w[1] - v[1] * w[0]);
        sum += std::abs(det) / 6;
    }
    return sum;
}

ReferenceResult paper_solve(const ReferenceMesh& m, std::uint32_t target, int max_depth,
                            bool extended, bool restrict, Criterion criterion) {
    ReferenceResult out;
    const Set alone{target};
    if (m.manifold_after_removing(alone)) {
        out = {true, alone, Strategy::single, "none"};
        return out;
    }
    // 3.4.1: where is the problem? By the faces of the target on the surface.
    std::vector<int> faces;
    for (int f = 0; f < 4; ++f)
        if (m.surface_face(target, f)) faces.push_back(f);
    const auto& c = m.tet(target);
    if (faces.size() == 1) {
        const std::uint32_t v = c[static_cast<std::size_t>(faces[0])];
        out.singularity = "vertex " + std::to_string(v);
        vertex_search(m, target, v, max_depth, extended, restrict, criterion, out);
    } else if (faces.size() == 2) {
        const std::uint32_t a = c[static_cast<std::size_t>(faces[0])];
        const std::uint32_t b = c[static_cast<std::size_t>(faces[1])];
        out.singularity = "edge (" + std::to_string(a) + "," + std::to_string(b) + ")";
        edge_search(m, target, a, b, criterion, out);
    } else if (faces.empty()) {
        // Inside the mesh but touching the surface: one touching corner is a vertex problem.
        Set touching;
        for (std::uint32_t v : c)
            if (m.surface_vertex(v)) touching.push_back(v);
        if (touching.size() == 1) {
            out.singularity = "vertex " + std::to_string(touching[0]);
            vertex_search(m, target, touching[0], max_depth, extended, restrict, criterion, out);
        } else {
            out.singularity = "multiple";
        }
    }
    return out;
}

}  // namespace cautery::props
