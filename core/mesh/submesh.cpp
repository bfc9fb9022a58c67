#include "core/mesh/submesh.h"

#include <algorithm>
#include <map>
#include <numeric>

#include "core/union_find.h"

namespace spiralcool {

Submesh extract_submesh(const Mesh& mesh, const std::vector<int>& faces,
                        const std::vector<int>& cut_edges) {
  const int nf = static_cast<int>(faces.size());
  std::vector<int> local(mesh.n_faces(), -1);
  for (int i = 0; i < nf; ++i) local[faces[i]] = i;
  std::vector<char> cut(mesh.n_edges(), 0);
  for (int e : cut_edges) cut[e] = 1;

  // Corner c = 3·i + k is corner k of region face i; corners of one vertex that are joined across
  // an uncut interior edge become one submesh vertex.
  std::vector<std::array<int, 3>> corner_vertex(nf);
  for (int i = 0; i < nf; ++i) {
    int k = 0;
    for (auto v : mesh.fv_range(mesh.face_handle(faces[i]))) corner_vertex[i][k++] = v.idx();
  }
  auto corner_of = [&](int i, int v) {
    const auto& c = corner_vertex[i];
    return 3 * i + (c[0] == v ? 0 : (c[1] == v ? 1 : 2));
  };
  UnionFind uf(3 * nf);
  for (int i = 0; i < nf; ++i) {
    for (auto h : mesh.fh_range(mesh.face_handle(faces[i]))) {
      auto g = mesh.face_handle(mesh.opposite_halfedge_handle(h));
      if (!g.is_valid() || local[g.idx()] < 0 || cut[mesh.edge_handle(h).idx()]) continue;
      const int j = local[g.idx()];
      if (j < i) continue;  // each interior edge once
      for (auto v : {mesh.from_vertex_handle(h), mesh.to_vertex_handle(h)})
        uf.unite(corner_of(i, v.idx()), corner_of(j, v.idx()));
    }
  }
  // Number the classes by (parent vertex, lowest corner).
  std::vector<std::pair<int, int>> keys;  // (parent vertex, class root) for every root
  for (int c = 0; c < 3 * nf; ++c)
    if (uf.find(c) == c) keys.emplace_back(corner_vertex[c / 3][c % 3], c);
  std::sort(keys.begin(), keys.end());
  std::vector<int> id(3 * nf, -1);
  Submesh s;
  std::vector<Vec3> points;
  for (const auto& [v, root] : keys) {
    id[root] = static_cast<int>(points.size());
    points.push_back(mesh.point(mesh.vertex_handle(v)));
    s.parent_vertex.push_back(v);
  }
  std::vector<Face> tris(nf);
  for (int i = 0; i < nf; ++i)
    for (int k = 0; k < 3; ++k) tris[i][k] = id[uf.find(3 * i + k)];
  s.mesh = make_mesh(points, tris, "region");
  s.parent_face = faces;
  return s;
}

int euler_characteristic(const Mesh& mesh) {
  return static_cast<int>(mesh.n_vertices()) - static_cast<int>(mesh.n_edges()) +
         static_cast<int>(mesh.n_faces());
}

std::vector<Mesh> connected_pieces(const Mesh& m, const std::vector<char>* cut_edge) {
  UnionFind uf(m.n_faces());
  for (auto e : m.edges()) {
    if (m.is_boundary(e) || (cut_edge && (*cut_edge)[e.idx()])) continue;
    uf.unite(m.face_handle(m.halfedge_handle(e, 0)).idx(),
             m.face_handle(m.halfedge_handle(e, 1)).idx());
  }
  std::map<int, std::vector<int>> by_root;
  for (auto f : m.faces()) by_root[uf.find(f.idx())].push_back(f.idx());
  std::vector<Mesh> out;
  for (auto& [root, faces] : by_root) out.push_back(extract_submesh(m, faces).mesh);
  std::stable_sort(out.begin(), out.end(),
                   [](const Mesh& a, const Mesh& b) { return surface_area(a) > surface_area(b); });
  return out;
}

}  // namespace spiralcool
