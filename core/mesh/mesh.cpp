#include "core/mesh/mesh.h"

#include <algorithm>
#include <string>

#include "core/errors.h"
#include "core/format.h"

namespace spiralcool {

Mesh make_mesh(const std::vector<Vec3>& points, const std::vector<Face>& faces,
               const std::string& what) {
  Mesh mesh;
  mesh.reserve(points.size(), points.size() + faces.size(), faces.size());
  std::vector<Mesh::VertexHandle> vh;
  vh.reserve(points.size());
  for (const Vec3& p : points) vh.push_back(mesh.add_vertex(p));
  const int n = static_cast<int>(points.size());
  for (size_t i = 0; i < faces.size(); ++i) {
    const Face& f = faces[i];
    for (int c : f) {
      if (c < 0 || c >= n)
        throw InputError(what + ": face " + std::to_string(i) + " refers to vertex " +
                         std::to_string(c) + ", but there are " + std::to_string(n) + " vertices");
    }
    // OpenMesh refuses a face that would make an edge or vertex non-manifold and returns an
    // invalid handle; turn that into our error instead of silently losing the face.
    auto fh = mesh.add_face(vh[f[0]], vh[f[1]], vh[f[2]]);
    if (!fh.is_valid()) {
      const Vec3& p = points[f[0]];
      throw InputError(what + ": face " + std::to_string(i) + " (vertices " + std::to_string(f[0]) +
                       ", " + std::to_string(f[1]) + ", " + std::to_string(f[2]) + " near " +
                       short_number(p.x()) + ", " + short_number(p.y()) + ", " +
                       short_number(p.z()) + ") makes the mesh non-manifold");
    }
  }
  return mesh;
}

double average_edge_length(const Mesh& mesh) {
  if (mesh.n_edges() == 0) return 0.0;
  double sum = 0.0;
  for (auto e : mesh.edges()) sum += mesh.calc_edge_length(e);
  return sum / static_cast<double>(mesh.n_edges());
}

double bounding_box_diagonal(const Mesh& mesh) {
  if (mesh.n_vertices() == 0) return 0.0;
  Vec3 lo = mesh.point(mesh.vertex_handle(0)), hi = lo;
  for (auto v : mesh.vertices()) {
    lo = lo.cwiseMin(mesh.point(v));
    hi = hi.cwiseMax(mesh.point(v));
  }
  return (hi - lo).norm();
}

std::array<Vec3, 3> face_points(const Mesh& mesh, OpenMesh::FaceHandle f) {
  std::array<Vec3, 3> p;
  int i = 0;
  for (auto v : mesh.fv_range(f)) p[i++] = mesh.point(v);
  return p;
}

Vec3 face_normal(const Mesh& mesh, OpenMesh::FaceHandle f) {
  const auto p = face_points(mesh, f);
  Vec3 n = (p[1] - p[0]).cross(p[2] - p[0]);
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

double surface_area(const Mesh& mesh) {
  double a = 0.0;
  for (auto f : mesh.faces()) {
    const auto p = face_points(mesh, f);
    a += 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
  }
  return a;
}

BoundaryLoops boundary_loops(const Mesh& mesh) {
  BoundaryLoops loops;
  std::vector<char> seen(mesh.n_halfedges(), 0);
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(h) || seen[h.idx()]) continue;
    std::vector<int> loop;
    double length = 0;
    auto cur = h;
    do {
      seen[cur.idx()] = 1;
      loop.push_back(mesh.from_vertex_handle(cur).idx());
      length += mesh.calc_edge_length(cur);
      cur = mesh.next_halfedge_handle(cur);
    } while (cur != h && !seen[cur.idx()]);
    loops.vertices.push_back(std::move(loop));
    loops.length_mm.push_back(length);
  }
  return loops;
}

int BoundaryLoops::longest() const {
  if (length_mm.empty()) return -1;
  return static_cast<int>(std::max_element(length_mm.begin(), length_mm.end()) - length_mm.begin());
}

int boundary_loop_count(const Mesh& mesh) {
  return static_cast<int>(boundary_loops(mesh).vertices.size());
}

}  // namespace spiralcool
