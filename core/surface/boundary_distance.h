#pragma once
/// \file boundary_distance.h
/// The boundary-distance map (BDM) of paper §2.2: approximate geodesic distance from every vertex
/// to the surface boundary, by Dijkstra on the k-refined graph of the mesh (Fig. 3), and its
/// piecewise-linear extension over the faces (Definition 4).

#include <cstddef>
#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool {

struct BoundaryDistanceOptions {
  int refine = 3;  ///< k: virtual nodes inserted on every edge (paper: 3); 0 = the mesh edges only
  /// Optional face subset (one flag per face, non-zero = inside). The boundary is then the boundary
  /// of the subset: edges with exactly one face inside. Vertices outside the subset get +inf.
  const std::vector<char>* face_mask = nullptr;
  /// Optional vertex flags (one per vertex): only boundary edges whose two ends are flagged are
  /// sources, so the map measures the distance to part of the boundary (one loop of several).
  const std::vector<char>* source_vertex = nullptr;
};

struct BoundaryDistanceResult {
  std::vector<double> distance;  ///< per vertex, mm, in vertex order (+inf where unreachable)
  double max_distance = 0;       ///< largest finite value (mm)
  std::size_t graph_nodes = 0;   ///< nodes of the k-refined graph (vertices + k per edge)
  std::size_t relaxations = 0;   ///< graph edges examined by Dijkstra
  bool has_boundary = false;     ///< false for a closed surface (then every value is +inf)
};

/// Boundary-distance map by multi-source Dijkstra on the k-refined graph.
///
/// The graph is implicit: node positions are interpolated on the edges once, and a node's
/// neighbours are enumerated from the half-edge structure when it is settled. Inside every
/// triangle each pair of nodes on different edges (corner vertices included) is joined by a
/// straight path, so with k = 3 a triangle holds 36 virtual paths besides its edges. Every node on
/// a boundary edge is a source at distance 0.
///
/// \pre options.refine >= 0.
/// \throw InputError when refine is negative or above 64.
BoundaryDistanceResult boundary_distance(const Mesh& mesh,
                                         const BoundaryDistanceOptions& options = {});

/// Value of a per-vertex field at barycentric coordinates (b0, b1, b2) of face f, whose corners are
/// taken in the order of mesh.fv_range(f) (Definition 4).
double interpolate(const Mesh& mesh, const std::vector<double>& field, OpenMesh::FaceHandle f,
                   const Vec3& barycentric);

}  // namespace spiralcool
