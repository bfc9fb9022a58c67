#pragma once
/// \file mesh.h
/// The one triangle-mesh type of SpiralCool: an OpenMesh half-edge mesh whose points and normals
/// are Eigen vectors, plus the few queries every stage needs. Conversions live here and nowhere
/// else.

// GCC 12 reports Eigen's move constructor as maybe-uninitialized where OpenMesh's property arrays
// push_back a default vector: a false positive inside the libraries' headers, silenced there only.
// (clang, in the fuzz build, has no such warning.)
#pragma GCC diagnostic push
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
// OpenMesh's vector_traits must be declared before its Eigen adapter specialises them.
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
// clang-format off
#include <OpenMesh/Core/Geometry/EigenVectorT.hh>
// clang-format on
#pragma GCC diagnostic pop

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace spiralcool {

struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = Eigen::Vector3d;
  using Normal = Eigen::Vector3d;
  using TexCoord2D = Eigen::Vector2d;
  using TexCoord3D = Eigen::Vector3d;
};

/// Triangle mesh with Eigen::Vector3d points (millimetres). Faces are never deleted after
/// construction, so handles are dense indices 0..n-1 and may be used to index plain arrays.
using Mesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

using Face = std::array<int, 3>;

/// Builds a mesh from indexed triangles. Vertex order is kept (vertex i of the result is
/// points[i]). \throw InputError when a face is refused by the half-edge structure (non-manifold
/// edge or vertex,
///        or a face whose orientation contradicts its neighbours); `what` names the source.
Mesh make_mesh(const std::vector<Vec3>& points, const std::vector<Face>& faces,
               const std::string& what = "mesh");

/// Mean length of all edges (mm); 0 for a mesh without edges.
double average_edge_length(const Mesh& mesh);

/// Length of the diagonal of the axis-aligned bounding box (mm): the "model size" that relative
/// tolerances are taken against.
double bounding_box_diagonal(const Mesh& mesh);

/// Total area of the mesh (mm²).
double surface_area(const Mesh& mesh);

/// The closed boundary loops (chains of boundary half-edges), in the order of their first
/// half-edge: each loop's vertices (the half-edges' start vertices, in walking order) and length.
struct BoundaryLoops {
  std::vector<std::vector<int>> vertices;
  std::vector<double> length_mm;
  /// The longest loop's index (a region's outside); −1 without loops.
  int longest() const;
};
BoundaryLoops boundary_loops(const Mesh& mesh);

/// Number of closed boundary loops (chains of boundary half-edges).
int boundary_loop_count(const Mesh& mesh);

/// Unit normal of a face from its corner points (zero vector for a degenerate face).
Vec3 face_normal(const Mesh& mesh, OpenMesh::FaceHandle f);

/// The three corner points of a face, in the face's order.
std::array<Vec3, 3> face_points(const Mesh& mesh, OpenMesh::FaceHandle f);

}  // namespace spiralcool
