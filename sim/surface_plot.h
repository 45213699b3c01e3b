// A picture of the carved organ without ParaView: the surface of the alive tets drawn with
// gnuplot (pngcairo), the original surface in grey and the faces the cut exposed in red.
#pragma once

#include <string>

#include "core/tet_mesh.h"

namespace cautery::sim {

//! \brief Writes a PNG of the surface of `mesh` to `png_path`, seen from above at an angle.
//! The triangles go to a temporary data file for gnuplot's `splot ... with polygons`.
//! \throws std::runtime_error when gnuplot is missing or fails, or nothing is left to draw.
void plot_surface_png(const TetMesh& mesh, const std::string& png_path, const std::string& title);

}  // namespace cautery::sim
