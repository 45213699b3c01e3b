#!/usr/bin/env python3
# Regenerates props/mutants/*.patch from the current sources: each mutant is one textual edit of
# a file in core/, geom/, io/, sim/ or app/, applied to a scratch copy and written as `diff -u`. Run
# it when a patch stops applying (scripts/mutation-check says so); an edit whose text is gone fails
# loudly.
#
#   props/mutants/regenerate.py            # rewrite every patch
#   props/mutants/regenerate.py --check    # only check that every edit still finds its text
#
# A mutant may name further judges than the property suite (JUDGES): the patch says so in a
# "Judges:" line before its diff, which patch(1) skips as it skips the first.
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))

# (name, file, [(old text, new text), ...], what the bug is)
MUTANTS = [
    ("01-removable-one-face-wrong-vertex", "core/removability.cc",
     "return !mesh.is_surface_vertex(mesh.vertex(t, faces[0]));",
     "return !mesh.is_surface_vertex(mesh.vertex(t, (faces[0] + 1) % 4));",
     "3.3.1, one surface face: tests a corner of the face instead of the opposite vertex"),
    ("02-removable-two-faces-ends-not-edge", "core/removability.cc",
     "return !tet_edge_on_surface(mesh, t, faces[0], faces[1]);",
     "return !(mesh.is_surface_vertex(mesh.vertex(t, faces[0])) &&\n"
     "                     mesh.is_surface_vertex(mesh.vertex(t, faces[1])));",
     "3.3.1, two surface faces: tests the edge's two ends instead of the edge"),
    ("03-removable-zero-faces-three-corners", "core/removability.cc",
     "            for (int i = 0; i < 4; ++i)\n                if (mesh.is_surface_vertex(mesh.vertex(t, i))) return false;",
     "            for (int i = 0; i < 3; ++i)\n                if (mesh.is_surface_vertex(mesh.vertex(t, i))) return false;",
     "3.3.1, no surface face: an off-by-one skips the last corner"),
    ("04-path-depth-off-by-one", "core/vertex_singularity.cc",
     "if (node.depth >= options.max_path_depth) continue;",
     "if (node.depth > options.max_path_depth) continue;",
     "3.4.2: the breadth-first search goes one tet deeper than max_path_depth"),
    ("05-extended-path-wrong-component", "core/vertex_singularity.cc",
     "            extended.assign_union(path, comp);",
     "            extended.assign_union(path, comps.front());",
     "3.4.2 extended paths: always adds the first component of the split star"),
    ("06-edge-fan-split-at-wrong-tet", "core/edge_singularity.cc",
     [("        side.push_back(cur);\n        TetId next = kNoTet;", "        TetId next = kNoTet;"),
      ("        prev = cur;\n        cur = next;",
       "        if (next.valid()) side.push_back(cur);\n        prev = cur;\n        cur = next;")],
     "3.4.3: the fan side stops one tet short of the surface (the last tet is dropped)"),
    ("07-stale-surface-counter-after-remove", "core/tet_mesh.cc",
     "    for (int f = 0; f < 4; ++f) add_tet_surface(t, f, neighbor(t, f).valid() ? +1 : -1);\n    removed_at_[t.value()] = step;",
     "    for (int f = 0; f < 4; ++f)\n        if (neighbor(t, f).valid()) add_tet_surface(t, f, +1);\n    removed_at_[t.value()] = step;",
     "remove(): the removed tet's own surface faces are not taken off the vertex counters"),
    ("08-half-applied-plan", "core/plan.cc",
     "    if (!distinct_and_alive(mesh, plan)) return false;\n    for (TetId t : plan.tets) mesh.remove(t, step);",
     "    if (plan.tets.empty()) return false;\n    for (TetId t : plan.tets) {\n        if (t.value() >= mesh.num_tets() || !mesh.alive(t)) return false;\n        mesh.remove(t, step);\n    }",
     "apply_plan checks each tet while removing: a stale plan is half applied"),
    ("09-validator-accepts-pinched-link", "core/manifold_validator.cc",
     [("        if (fans_at > 1) ++pinched;", "        if (fans_at > 2) ++pinched;"),
      ("    if (verdict && (pinched > 0 || bad_vertex != m)) return settled();",
       "    if (verdict && pinched > 0) return settled();"),
      ("    if (has_boundary && (pieces != 1 || bad_vertex != m))",
       "    if (has_boundary && pieces != 1)")],
     "validator: a link vertex in two fans does not count as pinched, and the boundary "
     "test only counts pieces, so a pinched link passes"),
    # 10 and 35 follow the set test's walks of 2026-12-25 (only what stays is walked, the counts
    # decide the rest): the same bugs where that code has them.
    ("10-set-test-ignores-two-tet-fans", "core/set_removability.cc",
     "        e.connected = !e.lost && one.back_in_set;",
     "        e.connected = !e.lost;",
     "3.3.2 edge test: a fan with one run of the set, both ends on the surface and no surface "
     "face in the set, is assumed connected (the walk that tells a chain, split in two, from a "
     "cycle is not read)"),
    ("11-set-test-misses-faces-towards-the-set", "core/set_removability.cc",
     "    for (std::uint32_t k = s.rim_begin[vi]; k < s.rim_begin[vi + 1]; ++k)",
     "    for (std::uint32_t k = s.rim_begin[vi]; k < s.rim_begin[vi]; ++k)",
     "3.3.2 vertex test: faces shared with another removed tet are not counted as new surface"),
    ("12-classify-two-corners-as-vertex", "core/classification.cc",
     "    if (c.surface_vertices.size() == 1) {",
     "    if (c.surface_vertices.size() <= 2) {",
     "3.4.1 beyond the paper: two surface corners classified as one vertex singularity"),
    ("13-stale-surface-counter-after-restore", "core/tet_mesh.cc",
     "    for (int f = 0; f < 4; ++f) add_tet_surface(t, f, neighbor(t, f).valid() ? -1 : +1);\n    removed_at_[t.value()] = kAlive;",
     "    for (int f = 0; f < 4; ++f)\n        if (!neighbor(t, f).valid()) add_tet_surface(t, f, +1);\n    removed_at_[t.value()] = kAlive;",
     "restore(): the neighbours' faces that stop being surface are not taken off the counters"),
    ("14-build-counts-dead-tets", "core/tet_mesh.cc",
     "        if (!m.alive(id)) continue;\n        ++m.alive_count_;",
     "        ++m.alive_count_;",
     "build(): tets already removed in the data are counted alive with their surface"),
    ("15-surface-edge-wrong-faces", "core/tet_mesh.cc",
     "            if (f != ia && f != ib && is_surface_face(t, f)) return true;",
     "            if (f != ia && is_surface_face(t, f)) return true;",
     "is_surface_edge(): also looks at a face that does not contain the edge"),
    ("16-edge-solver-larger-side-first", "core/edge_singularity.cc",
     "                                ? left.size() <= right.size()",
     "                                ? left.size() >= right.size()",
     "3.4.3: the larger side of the fan is tried first"),
    ("17-vertex-search-leaves-the-star", "core/vertex_singularity.cc",
     "            if (f == iv) continue;\n            const TetId n = across[static_cast<std::size_t>(f)];\n            if (!n.valid() || met.marked(n)) continue;",
     "            const TetId n = mesh.neighbor(node.tet, f);\n            if (!n.valid() || met.marked(n)) continue;",
     "3.4.2: the search crosses faces that do not contain the singular vertex"),
    ("18-vtu-reader-offset-off-by-one", "io/vtu.cc",
     "const std::uint64_t begin = i == 0 ? 0 : off[i - 1];",
     "const std::uint64_t begin = i <= 1 ? 0 : off[i - 1];",
     "io: the .vtu reader starts the second cell at offset 0 (off by one in the offsets)"),
    # Mutants 19 on: kinds the suite of 2026-12-14 (66a7fd1) let through; each kill is named in
    # props/README.md.
    ("19-set-test-skips-interior-vertices", "core/set_removability.cc",
     "    for (std::uint32_t vi = 0; vi < s.vertices.size(); ++vi) {\n",
     "    for (std::uint32_t vi = 0; vi < s.vertices.size(); ++vi) {\n"
     "        if (!mesh.is_surface_vertex(s.vertices[vi])) continue;\n",
     "3.3.2 vertex test: skipped at vertices that were inside the mesh (a bow-tie of tets sharing "
     "only such a vertex leaves its link an annulus)"),
    ("20-alive-data-reads-point-at-new-index", "core/tet_mesh.cc",
     "                d.points.push_back(points_[v]);",
     "                d.points.push_back(points_[remap[v]]);",
     "alive_data()/compacted(): the point of a renumbered vertex is read at its new index"),
    ("21-edge-solver-volume-orders-by-size", "core/edge_singularity.cc",
     ": set_volume(mesh, left) <= set_volume(mesh, right);",
     ": left.size() <= right.size();",
     "3.4.3 under the volume criterion: the fan sides are ordered by size, not volume"),
    ("22-exact-search-always-restricted", "core/exact_solver.cc",
     "    if (!options_.restrict_to_target_vertices) return true;\n", "",
     "exact search: searches the target's stars even when the restriction is off"),
    ("23-tetgen-reader-assumes-one-based", "io/tetgen_format.cc",
     "            const auto index = ids.find(node);",
     "            const auto index = node >= 1 && static_cast<std::uint64_t>(node) <= ids.size()\n"
     "                                   ? std::optional<std::uint32_t>(node - 1)\n"
     "                                   : std::nullopt;",
     "io: the TetGen .ele reader takes node numbers as 1-based positions (right for TetGen's "
     "default output and our writer, wrong for -z files and any other first index)"),
    ("24-node-ids-lose-the-first-when-not-consecutive", "io/node_id_map.h",
     "for (std::uint64_t i = 0; i < count_; ++i)",
     "for (std::uint64_t i = 1; i < count_; ++i)",
     "io: node ids that stop being consecutive move to the hash table without the first one "
     "(Gmsh and TetGen files with gaps in their numbering lose a node)"),
    ("25-set-volume-signed", "core/tet_set.h",
     "        v += std::abs(\n            signed_volume(",
     "        v += (\n            signed_volume(",
     "the volume criterion sums signed volumes: negatively oriented tets count negative"),
    ("26-restore-reads-the-adjacency-as-built", "core/tet_mesh.cc",
     "    for (int f = 0; f < 4; ++f) add_tet_surface(t, f, neighbor(t, f).valid() ? -1 : +1);\n"
     "    removed_at_[t.value()] = kAlive;",
     "    for (int f = 0; f < 4; ++f) add_tet_surface(t, f, raw_neighbor(t, f).valid() ? -1 : +1);\n"
     "    removed_at_[t.value()] = kAlive;",
     "restore(): a face towards a dead neighbour is taken as shared (the adjacency as built, not "
     "as alive): undoing a plan of two face neighbours, or restoring beside a cavity, miscounts"),
    ("27-restore-forgets-the-alive-count", "core/tet_mesh.cc",
     "    removed_at_[t.value()] = kAlive;\n    ++alive_count_;",
     "    removed_at_[t.value()] = kAlive;",
     "restore(): the count of alive tets is not raised again (a counter after undo)"),
    ("28-undo-plan-leaves-the-last-tet-dead", "core/plan.cc",
     "    for (TetId t : plan.tets) mesh.restore(t);",
     "    for (std::size_t i = 0; i + 1 < plan.tets.size(); ++i) mesh.restore(plan.tets[i]);",
     "undo_plan(): the plan's last tet stays removed (undo of a one-tet plan does nothing)"),
    ("29-exact-search-skips-every-other-bound", "core/exact_solver.cc",
     "    else\n        ++bound_;",
     "    else\n        bound_ += 2;",
     "exact search: the iterative deepening goes 1, 3, 5: a minimum of 2, 4 or 6 tets is missed "
     "and a larger set (or none) is returned as the minimum"),
    ("30-set-test-forgets-the-surface-cycle-it-misses", "core/set_removability.cc",
     "        if (!touches) components = 1;",
     "        if (!touches) components = 0;",
     "3.3.2 vertex test: at a surface vertex where no edge of the set is on the surface, the "
     "surface already there is not counted (a cavity opened under the surface, or a tunnel's "
     "second mouth, passes)"),
    ("31-set-test-inner-edge-fans-always-whole", "core/set_removability.cc",
     "        e.connected = e.rest_faces <= 2;  // a cycle: wholly in the set, or inside the mesh",
     "        e.connected = true;  // a cycle: wholly in the set, or inside the mesh",
     "3.3.2 edge test: the fan of an inner edge is taken as connected whatever the set takes of "
     "it (two tets sharing only that edge split it)"),
    # Mutants 32 on (2026-12-24): the code changed since 2026-12-15 (the fan walk, the marks,
    # the set test's walks and stubs, max_work, revalidate_plan, ExactSearch's resume, the 3.4.2
    # locality pre-check and star components); each kill is named in props/README.md.
    ("32-fan-walk-forgets-the-closed-cycle", "core/fan_walk.h",
     "        if (n == start) return {cur, w, true, false};\n", "",
     "fan walk: a walk that comes back to its start is not stopped there (the forgotten case): "
     "it goes round again until the guard and reports the fan lost"),
    ("33-fan-walk-surface-end-names-the-exit", "core/fan_walk.h",
     "if (!n.valid()) return {cur, w, false, false};",
     "if (!n.valid()) return {cur, exit, false, false};",
     "fan walk: at the surface the end's third vertex is the face it came in by, not the "
     "surface face's (the wrong corner of the last tet)"),
    ("34-set-test-chain-in-set-off-by-one", "core/set_removability.cc",
     "        e.end_in_set = {true, true};\n        e.connected = e.rest_faces <= 2;",
     "        e.end_in_set = {true, true};\n        e.connected = e.rest_faces < 2;",
     "3.3.2 edge test: a surface edge whose two surface faces go with the set, leaving one run "
     "of the fan behind, is taken as split (off by one)"),
    ("35-set-test-second-walk-keeps-the-last-run", "core/set_removability.cc",
     "        e.open = e.lost = e.connected = false;\n",
     "        e.lost = e.connected = false;\n",
     "3.3.2 stage 1: a new edge's `open` is not reset (a stale flag): an edge slot reused from an "
     "earlier set test keeps that test's chain and its ends for stage 3"),
    # 36 follows the walks of 2026-12-25 too: the line it had is now walked only for the detail
    # lists of a surface edge with the set at one end and a second run inside (s = 1, r >= 3),
    # which no judge reaches (there it survived); the same copy and paste in the walks of a
    # chain split by one run of the set, whose ends stage 3 follows in the detail lists.
    ("36-set-test-second-end-read-from-the-first", "core/set_removability.cc",
     "        e.end_vertex = {one.end.third, two.end.third};",
     "        e.end_vertex = {one.end.third, one.end.third};",
     "3.3.2 edge test: the second surface face's third vertex is read at the first walk's end "
     "(copy and paste)"),
    ("37-set-test-members-marked-as-met", "core/set_removability.cc",
     [("    for (const TetId t : s.set) s.members.mark(t);\n", ""),
      ("        t.id = s.set[k];\n", "        t.id = s.set[k];\n        s.members.mark(t.id);\n")],
     "3.3.2 stage 1: a tet is marked a member when it is reached, so a face towards a later tet "
     "of the set is read as a face towards the rest (a mark read before it is set)"),
    # 38 (the two stubs of one stretch marked paired, not joined) was dropped as equivalent: on
    # a manifold mesh the rest of that stretch's boundary cycle is all rims and edges between
    # link vertices of the set, which join its two ends anyway (props/README.md, 2026-12-24).
    ("39-solver-max-work-checked-before-the-cost", "core/solver.cc",
     "(options_.max_work > 0 && work_ + units > options_.max_work)",
     "(options_.max_work > 0 && work_ >= options_.max_work)",
     "solver: max_work is checked before the test's (or the walk's) cost is added: the last "
     "charge may take the plan's work past the cap"),
    ("40-revalidate-plan-forgets-the-target", "core/plan.cc",
     "    if (std::find(plan.tets.begin(), plan.tets.end(), plan.target) == plan.tets.end()) "
     "return false;\n", "",
     "revalidate_plan(): a plan that no longer holds its target (the forgotten case) passes"),
    ("41-exact-search-quota-one-over", "core/exact_solver.cc",
     "if (used == node_quota) return false;",
     "if (used > node_quota) return false;",
     "ExactSearch::advance(): one node more than the quota per call (off by one)"),
    ("42-exact-search-resume-trusts-the-mesh", "core/exact_solver.cc",
     "    if (!all_alive(s)) return;  // the mesh changed under the search: a dead end\n", "",
     "ExactSearch resumed after the mesh changed: a set with a tet that died since is tested "
     "and extended as if alive"),
    ("43-extension-locality-and-for-or", "core/vertex_singularity.cc",
     "(!path_local || !(u_at_target || is_local(mesh, target, comp)))",
     "(!path_local && !(u_at_target || is_local(mesh, target, comp)))",
     "3.4.2 locality pre-check: an extension is skipped only when both the path and the "
     "component are not local (and for or): non-local extensions are offered"),
    ("44-star-components-dead-seeds", "core/star_split.cc",
     "        if (mesh.alive(t)) st.alive |= std::uint64_t{1} << i;",
     "        st.alive |= std::uint64_t{1} << i;",
     "3.4.2 star components: a dead tet of the star is read as alive, so it seeds a component "
     "or joins one, and the alive tets it reaches through raw_neighbor join it"),
    # Mutants 45 on (2026-12-24, evening): where the suites had none: the independent conformal
    # judge, the simulator's budget (sim/budgeted_solver.cc and the solver's max_plan_tets), the
    # readers facing hostile files and the atomic writes (io/). Each names its judges (JUDGES
    # below); every kill is named in props/README.md.
    ("45-conformal-repeated-vertex-from-the-second-pair", "core/conformal_validator.cc",
     "        for (std::size_t i = 1; i < 4; ++i)\n            if (sorted[i] == sorted[i - 1]",
     "        for (std::size_t i = 2; i < 4; ++i)\n            if (sorted[i] == sorted[i - 1]",
     "conformal judge: the repeated-vertex scan starts at the second pair of sorted corners, so a "
     "tet repeating its smallest vertex (0 0 1 2) is neither reported nor matched: the mesh passes"),
    ("46-conformal-sort-never-moves-the-first-corner", "core/conformal_validator.cc",
     "for (std::size_t j = i; j > 0 && s[j - 1] > s[j]; --j) {",
     "for (std::size_t j = i; j > 1 && s[j - 1] > s[j]; --j) {",
     "conformal judge: the insertion sort of a tet's corners stops above the first (off by one), "
     "so faces of tets listed in different orders are not matched: duplicate tets and a face in "
     "three tets pass"),
    ("47-budget-unresolved-remembers-the-end-epoch", "sim/budgeted_solver.cc",
     "unresolved_.emplace(p.target, Unresolved{p.start_epoch, p.operation});",
     "unresolved_.emplace(p.target, Unresolved{epoch_, p.operation});",
     "budgeted solver: a target found unresolved after being deferred remembers the epoch its "
     "attempt ended at, not began at: a plan applied around it meanwhile never triggers its "
     "retry (dropped instead of retried)"),
    ("48-budget-unfinished-deferred-entry-dropped", "sim/budgeted_solver.cc",
     "        if (!mine || !room || !work_on(*p)) {\n            queue_.push_back(std::move(p));\n"
     "            continue;\n        }\n",
     "        if (!mine || !room) {\n            queue_.push_back(std::move(p));\n"
     "            continue;\n        }\n        if (!work_on(*p)) continue;\n",
     "budgeted solver: a deferred entry worked on but still unfinished at the end of the step is "
     "dropped from the queue instead of kept (and, still marked deferred, is never met again)"),
    ("49-budget-stale-plan-applied-unchecked", "sim/budgeted_solver.cc",
     "        if (!revalidate_plan(mesh_, p.plan)) {\n            ++log_.stale_plans;\n"
     "            p.heuristics_done = false;  // solved again, from the heuristics\n"
     "            p.plan = Plan{};\n            return work_on(p);\n        }\n", "",
     "budgeted solver: a plan found before other plans changed the mesh has its fresh set test "
     "paid for but not made: a stale plan is applied"),
    ("50-budget-entry-check-off-by-one", "sim/budgeted_solver.cc",
     "left() < std::max(kEntryWork, kSingleTestWork + kClassifyWork + 1)",
     "left() < std::max(kEntryWork, kSingleTestWork + kClassifyWork)",
     "budgeted solver: a new target is started with no unit left for its heuristics (off by "
     "one): their walk's first unit takes the step past its budget"),
    ("51-solver-max-plan-tets-ignored", "core/solver.cc",
     "        if (options_.max_plan_tets > 0 && s.size() > options_.max_plan_tets) return false;\n",
     "",
     "solver: max_plan_tets is not read: a plan larger than a whole step's budget can apply is "
     "returned (the simulator then goes over budget to apply it)"),
    ("52-tetgen-duplicate-point-index-accepted", "io/tetgen_format.cc",
     "            if (!ids.add(id)) s.fail(line, \"duplicate point index \" + std::to_string(id));",
     "            ids.add(id);",
     "io: the TetGen .node reader does not refuse a point index given twice: the second point is "
     "kept but unreachable, tets use the first (a hostile or merged file reads silently wrong)"),
    ("53-medit-vertex-index-zero-accepted", "io/medit.cc",
     "if (v < 1 || static_cast<std::uint64_t>(v) > nv)",
     "if (v < 0 || static_cast<std::uint64_t>(v) > nv)",
     "io: the MEDIT reader checks its 1-based vertex indices as if 0-based at the low end: index "
     "0 becomes vertex 4294967295 (a tet naming a point that does not exist)"),
    ("54-vtu-zlib-last-block-size-zero-read-as-empty", "io/vtk_blocks.cc",
     "(last == 0 ? block_size : last)", "last",
     "io: a vtkZLibDataCompressor header whose last-block size is 0 (the last block is full: "
     "data a multiple of the block size) is taken as an empty last block, and a valid file "
     "is refused"),
    ("55-write-files-renames-each-as-written", "io/file.cc",
     "        open.back()->finish();\n", "        open.back()->commit();\n",
     "io: write_files() renames each file into place as soon as it is written, not all after "
     "all are: a failure on a later file leaves the earlier ones replaced (not all or none)"),
    ("56-atomic-write-replaces-the-link", "io/file.cc",
     "::rename(temp_.c_str(), target_.c_str())", "::rename(temp_.c_str(), path_.c_str())",
     "io: the atomic write renames its temporary over the path as given, not the file the links "
     "lead to: a symbolic link is replaced by a regular file and its target left old"),
    ("57-gmsh-binary-element-block-overruns-the-count", "io/gmsh.cc",
     "if (n <= 0 || static_cast<std::uint64_t>(n) > count - got)", "if (n <= 0)",
     "io: a binary Gmsh 2.2 element block may hold more elements than the section declared "
     "are left: a hostile file's extra elements are read"),
    ("58-scanner-int32-range-unchecked", "io/text_scanner.cc",
     "    if (v < std::numeric_limits<std::int32_t>::min() ||\n"
     "        v > std::numeric_limits<std::int32_t>::max())\n"
     "        fail_here(std::string(what) + \" \" + quote(tok) + \" does not fit in 32 bits\");\n",
     "",
     "io: a 32-bit text field (Gmsh tags, MEDIT references, VTK labels) is not range checked: "
     "4294967297 is silently read as 1"),
    ("59-meet-work-rounds-down", "core/work_units.h",
     "return (hits + 3) / 4; }", "return hits / 4; }",
     "work units: meeting a step's hits is rounded down, not up: a step of 1-3 hits pays nothing "
     "for them, 5-7 one unit (the budget undercounts the step)"),
    ("60-walk-work-rounds-down", "core/work_units.h",
     "return (tets + kWalkTetsPerUnit - 1) / kWalkTetsPerUnit;", "return tets / kWalkTetsPerUnit;",
     "work units: a remedy's walk is rounded down, not up (a unit begun is not counted): walks of "
     "fewer than 24 tets are free, so max_work does not bound them"),
    # Mutants 61 on (2026-12-24, late): the io/ files no mutant had touched (base64, the XML
    # tokenizer, the scanner's line count, the legacy VTK reader, the cell checks, the dispatch
    # by extension). Each names its judges; every kill is named in props/README.md.
    ("61-base64-padding-after-one-character", "io/base64.cc",
     "            if (have_ < 2) {", "            if (have_ < 1) {",
     "io: the base64 decoder takes '=' after a single character of a quantum ('Q==='): the "
     "character's 6 bits make no byte and are dropped silently instead of refused"),
    ("62-xml-attribute-value-closes-at-double-quote", "io/xml_tokenizer.cc",
     "const std::size_t close = text_.find(q, pos_ + 1);",
     "const std::size_t close = text_.find('\"', pos_ + 1);",
     "io: an XML attribute value in single quotes is closed at the next double quote, not at "
     "its own quote (name='a' type=\"Int32\" reads as one value)"),
    ("63-xml-hex-entity-letters-off-by-ten", "io/xml_tokenizer.cc",
     "if (hex && c >= 'a' && c <= 'f') d = c - 'a' + 10;",
     "if (hex && c >= 'a' && c <= 'f') d = c - 'a';",
     "io: a hexadecimal character reference with lower-case letters (&#x6c;) is decoded with "
     "a..f worth 0..5 (the +10 forgotten): the wrong character, silently"),
    ("64-xml-attribute-newlines-not-counted", "io/xml_tokenizer.cc",
     "            advance(close + 1);\n            ev.attributes", 
     "            pos_ = close + 1;\n            ev.attributes",
     "io: the XML tokenizer steps over an attribute value without counting its line breaks: "
     "every error after a multi-line value names a line too early"),
    ("65-scanner-binary-bytes-lines-not-counted", "io/text_scanner.cc",
     "    line_ += static_cast<std::size_t>(std::count(out.begin(), out.end(), '\\n'));\n", "",
     "io: the scanner's bytes() does not count the line breaks inside a binary block: an error "
     "after binary data (legacy VTK, Gmsh) names a line too early"),
    ("66-mesh-io-extension-from-the-first-dot", "io/mesh_io.cc",
     "const std::size_t dot = path.find_last_of('.');",
     "const std::size_t dot = path.find_first_of('.');",
     "io: read_mesh/write_mesh take the extension from the first dot, not the last: run.1.vtk "
     "is refused, out.vtu.msh written as VTU, a path through a dotted directory loses its "
     "extension"),
    ("67-vtk-tetra-point-count-at-least-four", "io/mesh_fields.cc",
     "if (type == 10) return n == 4;", "if (type == 10) return n >= 4;",
     "io: a VTK cell of type 10 (tetra) with more than 4 points is accepted (its first four "
     "taken) instead of refused as a malformed cell"),
    ("68-vtk-cell-data-count-trusted", "io/vtk.cc",
     "                if (n != num_cells_)\n                    s_.fail_here(\"CELL_DATA count \"",
     "                if (false)\n                    s_.fail_here(\"CELL_DATA count \"",
     "io: the legacy VTK CELL_DATA count is not checked against the cells: a short removed_at "
     "array leaves the last tets alive (absent), silently"),
    ("69-vtk-binary-ints-little-endian", "io/vtk.cc",
     "if (!io_detail::load_int(block.data() + i * t.size, t, true, v))",
     "if (!io_detail::load_int(block.data() + i * t.size, t, false, v))",
     "io: binary legacy VTK integers (offsets, connectivity, cell types, fields) are read "
     "little-endian; the format is big-endian"),
    ("70-medit-prisms-one-value-short", "io/medit.cc",
     "{\"Prisms\", 7},", "{\"Prisms\", 6},",
     "io: the MEDIT reader takes a prism as 5 vertices and a reference (6 values, not 7): the "
     "rest of the file is read out of step"),
    ("71-vtk-unsigned-int-read-as-signed", "io/vtk_types.cc",
     "{\"unsigned_int\", {4, false, false}},", "{\"unsigned_int\", {4, false, true}},",
     "io: legacy VTK unsigned_int is read as signed: a binary removed_at (or label) of "
     "4294967295 becomes -1 (alive) instead of refused as past 32 bits"),
    # Mutants 72 on (2026-12-24, night): geom/ (the near-tip index, the exact orientation's
    # fallback, the geometric judge, the intersection search) and io/ readers' text paths no
    # mutant had touched (Gmsh text, MEDIT keywords, TetGen attributes, the TetGen pair's write).
    # Each names its judges; every kill is named in props/README.md.
    ("72-near-tip-radius-exclusive", "geom/near_tip.cc",
     "if (d2 <= r2 && alive(t))", "if (d2 < r2 && alive(t))",
     "near tip: within() leaves out a tet whose centroid is exactly at the radius (the radius "
     "is inclusive: d <= r)"),
    ("73-near-tip-nearest-tie-to-the-higher-id", "geom/near_tip.cc",
     "(d2_t == d2 && t > tet)", "(d2_t == d2 && t < tet)",
     "near tip: nearest() breaks a tie of distances by the higher id, not the lower (the "
     "answer then depends on the scan order, not only on the mesh)"),
    ("74-near-tip-within-ties-by-the-higher-id", "geom/near_tip.cc",
     "(u.distance == v.distance && u.tet < v.tet)", "(u.distance == v.distance && u.tet > v.tet)",
     "near tip: within() orders tets at the same distance by descending id"),
    ("75-orientation-exact-fallback-swaps-two-corners", "geom/orientation.cc",
     "return cgal_orientation(a_, b_, c_, d); }", "return cgal_orientation(b_, a_, c_, d); }",
     "orientation: the exact fallback (taken only when the floating-point filter cannot decide) "
     "is asked with two corners swapped: near-degenerate tets get the opposite sign"),
    ("76-geometry-repeated-vertex-read-unsorted", "geom/conformal_geometry.cc",
     "std::adjacent_find(sorted.begin(), sorted.end())", "std::adjacent_find(tet.begin(), tet.end())",
     "geometric judge: a repeated vertex is looked for among adjacent corners as given, not "
     "sorted: tet 0 1 0 2 is reported as coplanar points, not as a repeated vertex"),
    ("77-intersections-edge-sharing-pairs-skipped", "geom/intersections.cc",
     "if (n >= 3) return;", "if (n >= 2) return;",
     "intersection search: pairs of tets sharing an edge are taken as touching and never "
     "judged (only a shared face or a duplicate is left to the other checks)"),
    ("78-intersections-inverted-tets-not-reoriented", "geom/intersections.cc",
     "            if (j.sign < 0) std::swap(box.v[0], box.v[1]);\n", "",
     "intersection search: a negatively oriented tet is not reoriented before the tests that "
     "assume positive tets (its faces' inner sides read the wrong way round)"),
    ("79-gmsh-end-keyword-optional-at-end-of-file", "io/gmsh.cc",
     "        if (!tok) s_.fail_eof(end);\n        if (*tok != end)\n            "
     "s_.fail_here(\"expected \" + std::string(end) + \" after \"",
     "        if (!tok) return;\n        if (*tok != end)\n            "
     "s_.fail_here(\"expected \" + std::string(end) + \" after \"",
     "io: a Gmsh section's end keyword ($EndElements, $EndNodes, $EndMeshFormat) is not "
     "required at the end of the file: a file cut after its last element reads silently"),
    ("80-gmsh-fifth-order-tet-not-a-tet", "io/gmsh.cc",
     "(type >= 29 && type <= 31)", "(type >= 29 && type < 31)",
     "io: Gmsh element type 31 (the 56-node tetrahedron) is not taken as a tet (an off-by-one "
     "in the range): its tets are skipped as other elements, silently"),
    ("81-gmsh-node-id-zero-accepted", "io/gmsh.cc",
     "if (id <= 0) v.fail(\"node id \"", "if (id < 0) v.fail(\"node id \"",
     "io: a Gmsh node id 0 is accepted (ids are positive): a hostile file names a node Gmsh "
     "cannot write"),
    # 82 (a second $Elements section reported with fail_here, not at its header's line) was
    # dropped as equivalent: fail_here() reports the line of the last token read, which is the
    # header's (end_line() reads no token), so the message is the same (props/README.md).
    ("83-medit-end-keyword-optional", "io/medit.cc",
     "if (!tok) s.fail(s.last_line(), \"missing End keyword\");", "if (!tok) break;",
     "io: a MEDIT file without its End keyword is accepted: a file cut between two sections "
     "reads silently"),
    ("84-medit-hexahedra-one-value-short", "io/medit.cc",
     "{\"Hexahedra\", 9},", "{\"Hexahedra\", 8},",
     "io: the MEDIT reader takes a hexahedron as 8 values (its reference forgotten): the rest "
     "of the file is read out of step"),
    ("85-medit-dimension-two-accepted", "io/medit.cc",
     "            if (d != 3)\n", "            if (d > 3)\n",
     "io: the MEDIT reader accepts Dimension 2 (and below): a 2-D file's vertices (x y ref) "
     "are read as 3-D ones"),
    ("86-tetgen-region-from-the-last-attribute", "io/tetgen_format.cc",
     "if (k == 0) regions.push_back(a);", "if (k + 1 == nattr) regions.push_back(a);",
     "io: the TetGen .ele reader takes the region (label) from the last attribute, not the "
     "first (the same for files with one attribute)"),
    ("87-mesh-io-tetgen-pair-written-one-by-one", "io/mesh_io.cc",
     "        return write_files(pair);\n",
     "        write_file(pair[0].path, pair[0].bytes);\n"
     "        return write_file(pair[1].path, pair[1].bytes);\n",
     "io: write_mesh() writes the TetGen .node and .ele one after the other, each atomic but "
     "not the pair: a failure on the .ele leaves a new .node beside an old .ele"),
    ("88-admission-problem-list-cut-one-early", "geom/admission.cc",
     "    if (lines.size() > max_lines) {", "    if (lines.size() >= max_lines) {",
     "admission report: a list of exactly max_lines problems ends in \"... and 0 more\" (an "
     "off-by-one in the cut)"),
    # Mutants 89 on (2026-12-24, late night): app/, the `cautery` command (scripts/mutation-check
    # copies app/ now; app_tests and app_sim_tests are judges), then code no mutant had touched
    # (sim/report.cc's tables, the device's seed, the TetGen markers, the zlib block list, the
    # embedding proof's walk). Each names its judges; every kill is named in props/README.md.
    ("89-app-remove-unresolved-exits-one", "app/cmd_remove.cc",
     "if (unresolved) exit_with(kExitUnresolved);", "if (unresolved) exit_with(kExitInvalid);",
     "app: `remove` with an unresolved target exits 1 (not manifold) instead of 3 (unresolved)"),
    ("90-app-unreadable-exits-one", "app/mesh_files.cc",
     "    fail_with(command, kExitBadInput, message, doc, /*prefixed=*/false);",
     "    fail_with(command, kExitInvalid, message, doc, /*prefixed=*/false);",
     "app: an unreadable file exits 1 (not valid) instead of 2 (unreadable); the JSON error "
     "object still says 2"),
    ("91-app-no-verify-build-failure-is-internal", "app/cmd_remove.cc",
     'fail("remove", kExitInvalid, o.mesh + ": " + e.what(), {{"file", o.mesh}});',
     'fail("remove", kExitInternal, o.mesh + ": " + e.what(), {{"file", o.mesh}});',
     "app: `remove --no-verify` on a mesh TetMesh::build refuses (a face in three tets, a "
     "repeated vertex) exits 4 (internal error) instead of 1 (not conformal)"),
    ("92-app-remove-refusal-ignores-max-lines", "app/cmd_remove.cc",
     'validity.problems_text(o.max_lines, "  ", "(--json lists them all)")',
     'validity.problems_text(20, "  ", "(--json lists them all)")',
     "app: `remove` refusing a mesh lists 20 problems whatever --max-lines says (the default "
     "written in)"),
    ("93-app-max-depth-range-admits-zero", "app/main.cc",
     "->check(CLI::Range(1, 1000));", "->check(CLI::Range(0, 1000));",
     "app: `remove --max-depth 0` is accepted (the range starts at 1): a search of depth 0"),
    ("94-app-remove-default-solver-paper", "app/commands.h",
     'std::string solver = "full";', 'std::string solver = "paper";',
     "app: `remove`'s default solver is the paper's, not full (as --help and the README say)"),
    ("95-app-remove-id-check-off-by-one", "app/cmd_remove.cc",
     "static_cast<std::uint64_t>(id) >= data.tets.size())",
     "static_cast<std::uint64_t>(id) > data.tets.size())",
     "app: `remove --tet N` on a mesh of N tets passes the range check (off by one): the "
     "target is one past the last tet"),
    ("96-app-info-components-count-removed-tets", "app/mesh_stats.cc",
     "    for (std::uint32_t t : alive)\n",
     "    for (std::uint32_t t = 0; t < data.tets.size(); ++t)\n",
     "app: `info` counts components over every tet of the file: each removed (or malformed) "
     "tet is a component of its own"),
    ("97-app-sim-outputs-written-in-place", "app/cmd_sim.cc",
     [("#include <filesystem>\n", "#include <filesystem>\n#include <fstream>\n"),
      ("        write_file(path, bytes);\n",
       "        if (!(std::ofstream(path, std::ios::binary) << bytes))\n"
       "            throw WriteError(path, \"cannot write\");\n")],
     "app: `sim` writes --report and --record in place (truncate, then write), not atomically: "
     "a reader (or a hard link) sees the file half written, and an old one is destroyed first"),
    ("98-report-text-vertex-exact-and-unresolved-swapped", "sim/report.cc",
     "pct(r.vertex.exact),   pct(r.vertex.unresolved),  num(r.vertex.mean_cardinality)",
     "pct(r.vertex.unresolved), pct(r.vertex.exact),   num(r.vertex.mean_cardinality)",
     "report: the printed vertex table has its exact and non resolved columns swapped (the "
     "header stays): the paper's table 2 misread"),
    ("99-report-text-p999-prints-p99", "sim/report.cc",
     '<< num(t.p999) << " us, max "', '<< num(t.p99) << " us, max "',
     "report: the printed step time's p99.9 is the p99 (the wrong rank, copy and paste)"),
    ("100-report-json-edge-unresolved-from-the-vertex-table", "sim/report.cc",
     '{"unresolved", value(r.edge.unresolved)},', '{"unresolved", value(r.vertex.unresolved)},',
     "report: the JSON edge table's unresolved share is the vertex table's (copy and paste)"),
    ("101-report-json-p999-is-p99", "sim/report.cc",
     '{"p999", value(t.p999)},', '{"p999", value(t.p99)},',
     "report: the JSON tails' p999 is the p99 (the wrong rank)"),
    ("102-scenario-device-noise-ignores-the-seed", "sim/scenario.cc",
     "    device.seed = spec.seed;\n", "",
     "simulator: the device's encoder noise keeps its default seed whatever --seed says: two "
     "seeds of an unseeded gesture (sweep) give the same run"),
    ("103-tetgen-boundary-marker-read-as-a-real", "io/tetgen_format.cc",
     'if (nmark == 1) s.int_field("boundary marker");',
     'if (nmark == 1) s.double_field("boundary marker");',
     "io: a TetGen .node boundary marker is read as a real number: a marker 1.5 (or 1e3) is "
     "accepted instead of refused at its line"),
    ("104-vtu-zlib-full-last-block-refused", "io/vtk_blocks.cc",
     "if (blocks > 0 && (block_size == 0 || last > block_size)) {",
     "if (blocks > 0 && (block_size == 0 || last >= block_size)) {",
     "io: a zlib-compressed .vtu block list whose last block is a full one, its size given "
     "(last == block size, as our writer and VTK write data of a multiple of the block size), "
     "is refused (off by one)"),
    ("105-embedding-pinched-vertex-check-one-sided", "geom/embedding.cc",
     "            if (steps != degree[u])\n", "            if (steps > degree[u])\n",
     "embedding proof: the walk around a boundary vertex that comes back before it met every "
     "triangle there (a pinched surface: two cones at one vertex) is taken as a disk"),
    ("106-writers-accept-a-longer-field", "io/mesh_fields.cc",
     "        if (!field->empty() && field->size() != mesh.tets.size())",
     "        if (!field->empty() && field->size() < mesh.tets.size())",
     "io: the writers refuse a per-tet field shorter than the tets but take a longer one, cut "
     "to the tets silently (another mesh's removal steps or regions written)"),
    ("107-alive-part-keeps-the-tets-of-step-zero", "io/mesh_fields.cc",
     "        if (mesh.removed_at[t] >= 0) continue;",
     "        if (mesh.removed_at[t] > 0) continue;",
     "io: the alive-only writers (Gmsh, MEDIT, TetGen) keep the tets removed at step 0 (an "
     "off-by-one in removed_at's 'alive' test)"),
    ("108-report-mean-cardinality-over-the-unresolved-too", "sim/report.cc",
     "        return mean(tets, count - unresolved - taken);",
     "        return mean(tets, count - taken);",
     "report: a table's average cardinality is over every operation not taken, the unresolved "
     "ones (0 tets each) included: the paper's averages pulled down"),
    # Mutants 109-110 (2026-12-25): the validator's link edges and per-thread link numbers.
    ("109-validator-link-triangle-held-by-two-edges", "core/manifold_validator.cc",
     "        for (std::uint32_t which = 0; which < 3; ++which) {\n            LinkEdge& d",
     "        for (std::uint32_t which = 0; which < 2; ++which) {\n            LinkEdge& d",
     "validator: a link triangle is counted on its first two edges only, never on (t[1], t[2]) "
     "(an edge kind missing): boundary edges and fans come out wrong"),
    ("110-validator-link-numbers-cleared-from-the-second", "core/manifold_validator.cc",
     "        if (labels[w] < indexed) local_of[labels[w]] = kNone;\n    }\n    if (verdict",
     "        if (w > 0 && labels[w] < indexed) local_of[labels[w]] = kNone;\n    }\n    if (verdict",
     "validator: a link's numbers are cleared from its second vertex on (off by one): the first "
     "one keeps its number into the next link, which then takes it for one of its own"),
    ("111-validator-label-search-skips-the-last", "core/manifold_validator.cc",
     "            for (std::uint32_t k = 0; k < m; ++k)\n                if (labels[k] == u)",
     "            for (std::uint32_t k = 0; k + 1 < m; ++k)\n                if (labels[k] == u)",
     "validator: a label beyond the points is looked for among the link's vertices but the "
     "last one numbered (off by one): met again at once, it becomes a second link vertex"),
    ("112-validator-region-beyond-from-the-smallest", "core/manifold_validator.cc",
     "            const auto it = std::lower_bound(keys_.begin(), keys_.end(), u);",
     "            const auto it = std::lower_bound(keys_.begin() + 1, keys_.end(), u);",
     "validator (rewritten for the kept stars of 2026-12-25 morning): when labels are sparse "
     "(some far beyond the points) a label is looked for among them from the second smallest "
     "on: the tets at a region vertex with the smallest label are left out of the region"),
    # Mutants 120 on (2026-12-25, lead): core/star_split.cc, the star splits of 3.4.2's extended
    # paths read once per solve into bit masks (numbered apart from the night's other rounds).
    ("120-star-split-position-at-the-wrong-corner", "core/star_split.cc",
     "        position_[t.value()][static_cast<std::size_t>(iu)] = static_cast<std::uint8_t>(i);",
     "        position_[t.value()][0] = static_cast<std::uint8_t>(i);",
     "3.4.2 star components: a tet's local number is kept for its first corner whatever the "
     "star, so the path's tets are taken out of another star's numbering"),
    ("121-star-split-frontier-takes-what-is-not-left", "core/star_split.cc",
     "            frontier = reached & left & ~comp;",
     "            frontier = reached & ~comp;",
     "3.4.2 star components: a component grows into the path's tets, dead tets and the tets "
     "of components already made"),
    ("122-budget-retry-resolved-counted-unresolved-too", "sim/budgeted_solver.cc",
     "        if (!plan.resolved()) return;\n        ++log_.retries_resolved;",
     "        ++log_.retries_resolved;\n        if (!plan.resolved()) return;",
     "budget: a retried target counts as resolved on retry whether or not a plan was found (the "
     "report's retries line overstated)"),
    # Mutants 130 on (2026-12-25, core): the set test's counts, walks of what stays and lone-tet
    # vertices (numbered apart from the night's other rounds).
    # Mutants 140 on (2026-12-25 morning, validator): the tets around each vertex kept by
    # core/manifold_validator.cc from one call of check_manifold_after() to the next.
    ("140-validator-kept-stars-compared-by-count-of-bytes", "core/manifold_validator.cc",
     "std::memcmp(tets.data(), copy_.data(), tets.size_bytes()) == 0",
     "std::memcmp(tets.data(), copy_.data(), tets.size()) == 0",
     "validator: the kept tet list is compared with the given one over size() bytes, not "
     "size_bytes(): only its first sixteenth is compared, and tets changed after it are judged "
     "with the stars of the old ones"),
    ("141-validator-region-takes-tets-removed-at-step-0", "core/manifold_validator.cc",
     "            if (t < recorded && removed_at[t] >= 0) continue;",
     "            if (t < recorded && removed_at[t] > 0) continue;",
     "validator: the region counts a tet removed at step 0 as alive (removed_at >= 0 is dead)"),
    ("130-set-test-lone-tet-face-opposite-counted", "core/set_removability.cc",
     "            s.lone_on_surface[v] = (t.surface & ~(1u << i)) != 0 ? 1 : 0;",
     "            s.lone_on_surface[v] = t.surface != 0 ? 1 : 0;",
     "3.3.2 vertex test, one tet of the set at a vertex: its surface face opposite the vertex "
     "is counted as one at it (a tet under the surface at a surface vertex, whose removal opens "
     "a second cycle in the link, passes)"),
    ("131-set-test-walk-back-at-its-start-not-seen", "core/set_removability.cc",
     "    return {end, back || end.closed};",
     "    return {end, back};",
     "3.3.2 edge test: a walk out of the set across what stays that comes back to the tet it "
     "left (the set's run is that one tet) is not seen as back in the set: a cycle is taken "
     "for a chain"),
    # Mutants 142 on (2026-12-25, core): issue 12's rewrite of the 3.4.2 search's own cost.
    ("142-star-split-apart-first-piece-taken-for-all", "core/star_split.cc",
     "        if (apart_only && left == 0 && o == first) {",
     "        if (apart_only && o == first) {",
     "3.4.2 star components: split_apart() takes the first piece of a star for all of it (and "
     "remembers the set as one piece), so a star that falls apart is reported whole and the "
     "search offers no extension through it"),
    ("143-extension-locality-skipped-at-a-fifth-vertex", "core/vertex_singularity.cc",
     "        const bool u_at_target = k < 4;",
     "        const bool u_at_target = k <= 4;",
     "3.4.2 extended paths: the first vertex after the target's four is taken for one of them, "
     "so its components skip the locality check and non-local extensions are offered"),
    # Mutants 144 on (2026-12-25 morning, lead): what a solve remembers of its refusals
    # (core/split_fans.cc, core/cut_links.cc): a wrong memo refuses candidates the set test
    # would keep, so plans change while every removal stays manifold.
    ("144-split-fans-cycle-ends-not-joined", "core/split_fans.cc",
     "        if (fan.closed && (stays & 1) != 0 && (stays >> (fan.tets - 1) & 1) != 0) --runs;",
     "        if (fan.closed && (stays & 1) != 0 && (stays >> fan.tets & 1) != 0) --runs;",
     "split fans: around a cycle, the run of tets that stay through its last and first places "
     "is counted as two (a set that takes one arc of an inner edge's fan is refused)"),
    ("145-split-fans-second-way-in-walk-order", "core/split_fans.cc",
     "            order[--first] = t;",
     "            order[++last] = t;",
     "split fans: the second way round a chain is put after the first, not before the start, "
     "so the fan's order around the edge is wrong"),
    ("146-cut-links-surface-faces-of-the-set-kept", "core/cut_links.cc",
     "            if ((taken >> (boundary[b] / 3) & 1) == 0) join(faces[boundary[b]]);",
     "            join(faces[boundary[b]]);",
     "cut links: the surface faces at the vertex of the set's own tets are counted as staying "
     "surface after the removal"),
    ("147-cut-links-face-towards-the-set-not-seen", "core/cut_links.cc",
     "                if (f->across != kNone && (taken >> f->across & 1) == 0) join(*f);",
     "                if (f->across != kNone && (taken >> f->across & 1) != 0) join(*f);",
     "cut links: the faces between the set and the tets that stay are not seen as new surface "
     "(those between two tets of the set are instead)"),
]

# The judges a mutant names beyond the property suite (props_tests and props_exhaustive, which
# judge every mutant): written as the patch's "Judges:" line, which scripts/mutation-check reads.
# A judge is a test binary (core_tests, geom_tests, io_tests, sim_tests, fuzz_tests, app_tests,
# app_sim_tests, sim_e2e_tests: the whole of it, or NAME:GTEST_FILTER) or replay_TARGET (the fuzz
# target's replay over corpus/TARGET/).
# scripts/mutation-check builds them and runs them first, so a mutant its own unit tests kill
# is killed in seconds.
JUDGES = {
    # 32: since the set test's walks stop at the set (2026-12-25), only the detail lists' walk of
    # a whole fan can still come back to its start; 36: the detail lists' ends of a chain split
    # by one run of the set. SetTest.TwoCornerTetsSharingOnlyTheDiagonalBreakIt judges both.
    "32-fan-walk-forgets-the-closed-cycle": ["core_tests"],
    "36-set-test-second-end-read-from-the-first": ["core_tests"],
    "130-set-test-lone-tet-face-opposite-counted": ["core_tests"],
    "131-set-test-walk-back-at-its-start-not-seen": ["core_tests"],
    "45-conformal-repeated-vertex-from-the-second-pair": ["core_tests"],
    "46-conformal-sort-never-moves-the-first-corner": ["core_tests"],
    "47-budget-unresolved-remembers-the-end-epoch": ["sim_tests"],
    "48-budget-unfinished-deferred-entry-dropped": ["sim_tests"],
    "49-budget-stale-plan-applied-unchecked": ["sim_tests"],
    "50-budget-entry-check-off-by-one": ["sim_tests"],
    "51-solver-max-plan-tets-ignored": ["core_tests", "sim_tests"],
    "52-tetgen-duplicate-point-index-accepted": ["io_tests", "replay_read_tetgen"],
    "53-medit-vertex-index-zero-accepted": ["io_tests", "replay_read_medit"],
    "54-vtu-zlib-last-block-size-zero-read-as-empty": ["io_tests", "replay_read_vtu"],
    "55-write-files-renames-each-as-written": ["io_tests"],
    "56-atomic-write-replaces-the-link": ["io_tests"],
    "57-gmsh-binary-element-block-overruns-the-count": ["io_tests", "replay_read_gmsh"],
    "58-scanner-int32-range-unchecked": ["io_tests", "replay_read_gmsh", "replay_read_medit",
                                         "replay_read_vtk"],
    "59-meet-work-rounds-down": ["sim_tests", "core_tests"],
    "60-walk-work-rounds-down": ["core_tests", "sim_tests"],
    "61-base64-padding-after-one-character": ["io_tests", "replay_read_vtu"],
    "62-xml-attribute-value-closes-at-double-quote": ["io_tests", "replay_read_vtu"],
    "63-xml-hex-entity-letters-off-by-ten": ["io_tests", "replay_read_vtu"],
    "64-xml-attribute-newlines-not-counted": ["io_tests", "replay_read_vtu"],
    "65-scanner-binary-bytes-lines-not-counted": ["io_tests", "replay_read_vtk",
                                                  "replay_read_gmsh"],
    "66-mesh-io-extension-from-the-first-dot": ["io_tests"],
    "67-vtk-tetra-point-count-at-least-four": ["io_tests", "replay_read_vtk", "replay_read_vtu"],
    "68-vtk-cell-data-count-trusted": ["io_tests", "replay_read_vtk"],
    "69-vtk-binary-ints-little-endian": ["io_tests", "replay_read_vtk"],
    "70-medit-prisms-one-value-short": ["io_tests", "replay_read_medit"],
    "71-vtk-unsigned-int-read-as-signed": ["io_tests", "replay_read_vtk"],
    "72-near-tip-radius-exclusive": ["geom_tests", "sim_tests"],
    "73-near-tip-nearest-tie-to-the-higher-id": ["geom_tests", "sim_tests"],
    "74-near-tip-within-ties-by-the-higher-id": ["geom_tests", "sim_tests"],
    "75-orientation-exact-fallback-swaps-two-corners": ["geom_tests"],
    "76-geometry-repeated-vertex-read-unsorted": ["geom_tests"],
    "77-intersections-edge-sharing-pairs-skipped": ["geom_tests"],
    "78-intersections-inverted-tets-not-reoriented": ["geom_tests"],
    "79-gmsh-end-keyword-optional-at-end-of-file": ["io_tests", "replay_read_gmsh"],
    "80-gmsh-fifth-order-tet-not-a-tet": ["io_tests", "replay_read_gmsh"],
    "81-gmsh-node-id-zero-accepted": ["io_tests", "replay_read_gmsh"],
    "83-medit-end-keyword-optional": ["io_tests", "replay_read_medit"],
    "84-medit-hexahedra-one-value-short": ["io_tests", "replay_read_medit"],
    "85-medit-dimension-two-accepted": ["io_tests", "replay_read_medit"],
    "86-tetgen-region-from-the-last-attribute": ["io_tests", "replay_read_tetgen"],
    "87-mesh-io-tetgen-pair-written-one-by-one": ["io_tests"],
    "88-admission-problem-list-cut-one-early": ["geom_tests"],
    "89-app-remove-unresolved-exits-one": ["app_tests"],
    "90-app-unreadable-exits-one": ["app_tests"],
    "91-app-no-verify-build-failure-is-internal": ["app_tests"],
    "92-app-remove-refusal-ignores-max-lines": ["app_tests"],
    "93-app-max-depth-range-admits-zero": ["app_tests"],
    "94-app-remove-default-solver-paper": ["app_tests"],
    "95-app-remove-id-check-off-by-one": ["app_tests"],
    "96-app-info-components-count-removed-tets": ["app_tests"],
    "97-app-sim-outputs-written-in-place": ["app_sim_tests"],
    "98-report-text-vertex-exact-and-unresolved-swapped": ["sim_tests", "app_sim_tests"],
    "99-report-text-p999-prints-p99": ["sim_tests", "app_sim_tests"],
    "100-report-json-edge-unresolved-from-the-vertex-table": ["sim_tests", "app_sim_tests"],
    "101-report-json-p999-is-p99": ["sim_tests", "app_sim_tests"],
    "102-scenario-device-noise-ignores-the-seed": ["sim_e2e_tests:Replay.TheSeedAloneChangesTheEncoderNoise"],
    "103-tetgen-boundary-marker-read-as-a-real": ["io_tests", "replay_read_tetgen"],
    "104-vtu-zlib-full-last-block-refused": ["io_tests", "replay_read_vtu"],
    "105-embedding-pinched-vertex-check-one-sided": ["geom_tests"],
    "106-writers-accept-a-longer-field": ["io_tests"],
    "107-alive-part-keeps-the-tets-of-step-zero": ["io_tests", "app_tests"],
    "108-report-mean-cardinality-over-the-unresolved-too": ["sim_tests"],
    "109-validator-link-triangle-held-by-two-edges": ["core_tests"],
    "110-validator-link-numbers-cleared-from-the-second": ["core_tests"],
    "111-validator-label-search-skips-the-last": ["core_tests"],
    "112-validator-region-beyond-from-the-smallest": ["core_tests"],
    "120-star-split-position-at-the-wrong-corner": ["core_tests"],
    "122-budget-retry-resolved-counted-unresolved-too": ["sim_tests"],
    "142-star-split-apart-first-piece-taken-for-all": ["core_tests"],
    "143-extension-locality-skipped-at-a-fifth-vertex": ["core_tests"],
    "144-split-fans-cycle-ends-not-joined": ["core_tests"],
    "145-split-fans-second-way-in-walk-order": ["core_tests"],
    "146-cut-links-surface-faces-of-the-set-kept": ["core_tests"],
    "147-cut-links-face-towards-the-set-not-seen": ["core_tests"],
}


def apply_edit(text, old, new, name):
    if text.count(old) != 1:
        raise SystemExit(f"{name}: the text to mutate occurs {text.count(old)} times (want 1); "
                         "update MUTANTS in props/mutants/regenerate.py")
    return text.replace(old, new)


def main():
    check_only = "--check" in sys.argv[1:]
    unknown = set(JUDGES) - {entry[0] for entry in MUTANTS}
    if unknown:
        raise SystemExit(f"JUDGES names mutants that are not in MUTANTS: {sorted(unknown)}")
    with tempfile.TemporaryDirectory() as tmp:
        for entry in MUTANTS:
            name, path = entry[0], entry[1]
            edits = entry[2] if len(entry) == 4 else [(entry[2], entry[3])]
            why = entry[-1]
            src = os.path.join(REPO, path)
            with open(src) as f:
                text = f.read()
            mutated = text
            for old, new in edits:
                mutated = apply_edit(mutated, old, new, name)
            if check_only:
                continue
            a = os.path.join(tmp, "a", path)
            b = os.path.join(tmp, "b", path)
            os.makedirs(os.path.dirname(a), exist_ok=True)
            os.makedirs(os.path.dirname(b), exist_ok=True)
            with open(a, "w") as f:
                f.write(text)
            with open(b, "w") as f:
                f.write(mutated)
            diff = subprocess.run(["diff", "-u", "--label", f"a/{path}", "--label", f"b/{path}",
                                   f"a/{path}", f"b/{path}"], cwd=tmp,
                                  capture_output=True, text=True).stdout
            with open(os.path.join(HERE, name + ".patch"), "w") as f:
                f.write(f"Mutant {name}: {why}\n")
                if name in JUDGES:
                    f.write(f"Judges: {' '.join(JUDGES[name])}\n")
                f.write("\n")
                f.write(diff)
    print("all mutant edits apply" if check_only else f"wrote {len(MUTANTS)} patches to {HERE}")


if __name__ == "__main__":
    main()
