#pragma once
/// \file bare_pockets.h
/// The ground a region's channel leaves bare, as surfaces of their own: a spiral that ends where
/// no rounded turn is left (a helmet's elongated crown, a blob's waist) or whose end the fairing
/// drops leaves a pocket inside its last turn that is often still wider than two pitches. A
/// region that wide is never left without a channel; each pocket is decomposed and laid like a
/// region of its own, its channel at least the pitch from the one around it.

#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool {

struct BarePocketOptions {
  /// A face is bare when its centre is at least this far (mm) from every axis point.
  double clearance_mm = 10;
  /// A pocket is kept only when one of its faces is at least this far (mm) from the axes: room
  /// for a channel the margin inside the pocket's own boundary.
  double min_depth_mm = 20;
  /// …and when it covers at least this area (mm²).
  double min_area_mm2 = 0;
};

/// The connected pieces of bare faces of `mesh` (joined across edges), deep and large enough,
/// largest area first (ties: lowest face), each as a mesh of its own.
/// \pre axes hold at least one point.
std::vector<Mesh> bare_pockets(const Mesh& mesh, const std::vector<std::vector<Vec3>>& axes,
                               const BarePocketOptions& options);

}  // namespace spiralcool
