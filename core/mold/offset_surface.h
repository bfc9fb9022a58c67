#pragma once
/// \file offset_surface.h
/// The working surface: the part's offset at the channel depth l_m, through a narrow-band level
/// set (OpenVDB) — signed distance for a closed part, unsigned for an open shell — and its
/// iso-surface at l_m extracted as a triangle mesh of near-regular triangles about one voxel
/// across.

#include <cstddef>

#include "core/mesh/mesh.h"

namespace spiralcool {

struct OffsetOptions {
  double distance_mm = 12.7;  ///< l_m: offset distance from the part (outside a closed part)
  double voxel_mm = 2.5;      ///< voxel size, ≈ the edge length of the result (default W/8)
};

struct OffsetResult {
  Mesh mesh;                    ///< the offset surface, closed for a closed part
  bool signed_distance = true;  ///< the part was closed (signed field) or open (unsigned)
  double voxel_mm = 0;
  size_t active_voxels = 0;  ///< of the narrow band
  int split_quads = 0;       ///< quads of the extraction, each split along its shorter diagonal
  int collapsed_edges = 0;   ///< edges shorter than a quarter voxel, collapsed (slivers)
};

/// Offsets the part by distance_mm. \throw InputError for a non-positive distance or voxel, a
/// voxel larger than the distance / 2, or an empty part; DesignError when the iso-surface is
/// empty (the part is thinner than one voxel everywhere) or not a 2-manifold mesh.
OffsetResult offset_surface(const Mesh& part, const OffsetOptions& options);

}  // namespace spiralcool
