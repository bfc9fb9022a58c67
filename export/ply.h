#pragma once
/// \file ply.h
/// working_surfaces.ply: every working surface of a run in one binary little-endian PLY, with the
/// per-vertex boundary distance `bdm` and the per-face `surface` (index into the names listed in
/// the header's comments) and `region` (region id on that surface, 0 = no channel).

#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool {

struct PlySurface {
  std::string name;
  const Mesh* mesh = nullptr;
  const std::vector<double>* bdm = nullptr;       ///< per vertex
  const std::vector<int>* face_region = nullptr;  ///< per face
};

/// The file's bytes. Faces keep each surface's order, so face k of surface s in regions.csv is the
/// k-th face of that surface here.
std::string working_surfaces_ply(const std::vector<PlySurface>& surfaces);

/// A per-vertex map on the part (the Eq. 1 temperature difference): binary PLY with x, y, z, the
/// value under `property` (NaN where not judged) and viridis colours over the finite values'
/// range (grey where NaN), and the part's faces.
std::string part_map_ply(const Mesh& part, const std::vector<double>& values,
                         const std::string& property, const std::string& comment);

}  // namespace spiralcool
