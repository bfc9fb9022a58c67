#pragma once
/// \file face_front.h
/// Fronts across a mesh's faces: a multi-source Dijkstra on the dual graph (faces joined across
/// their edges, each step the distance between the two faces' centroids). Used where a per-face
/// answer is wanted: the decomposition's regions grown from their clusters, the width of the band
/// between a working surface's top and its walls.

#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool {

struct FaceFront {
  std::vector<double> distance;  ///< per face, to the nearest seed (+inf where none reaches)
  std::vector<int> label;        ///< per face, the label of that seed (−1 where none reaches)
};

/// Seeds are the faces whose `seed_label` is ≥ 0; every face reached takes the label of the
/// nearest seed (on a tie, the one whose front arrived first, seeds queued in face order).
FaceFront face_front(const Mesh& mesh, const std::vector<int>& seed_label);

}  // namespace spiralcool
