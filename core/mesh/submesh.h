#pragma once
/// \file submesh.h
/// A region of a mesh as a mesh of its own, optionally cut open along interior edges (the cut edges
/// become boundary, their vertices doubled), with the maps back to the parent. Regions found by the
/// decomposition, and regions with holes cut into topological disks, are processed this way: each
/// gets its own boundary-distance map, measured from its own boundary.

#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool {

struct Submesh {
  Mesh mesh;
  std::vector<int> parent_vertex;  ///< parent vertex of each submesh vertex
  std::vector<int> parent_face;    ///< parent face of each submesh face (in the order given)
};

/// Builds the submesh of `faces` (parent face indices, each once). Parent edges listed in
/// `cut_edges` that lie between two faces of the region are cut: the faces on either side no longer
/// share them, so they become boundary. A vertex gets one copy per fan of region faces that is
/// joined across uncut edges (corners are grouped by union–find), so a region whose pieces touch at
/// a single vertex is split there too. Copies are ordered by parent vertex, then by their first
/// face, which keeps the parent's order.
Submesh extract_submesh(const Mesh& mesh, const std::vector<int>& faces,
                        const std::vector<int>& cut_edges = {});

/// The connected pieces of a mesh (faces joined across edges, but not across the edges flagged in
/// `cut_edge`, one flag per edge), largest area first, each as a mesh of its own.
std::vector<Mesh> connected_pieces(const Mesh& mesh, const std::vector<char>* cut_edge = nullptr);

/// Euler characteristic V − E + F (1 for a topological disk, 0 for an annulus).
int euler_characteristic(const Mesh& mesh);

}  // namespace spiralcool
