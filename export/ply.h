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

}  // namespace spiralcool
