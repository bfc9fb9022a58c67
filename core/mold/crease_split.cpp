#include "core/mold/crease_split.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/mesh/face_front.h"
#include "core/mesh/submesh.h"
#include "core/union_find.h"

namespace spiralcool {

CreaseSplit split_at_creases(const Mesh& mesh, const CreaseSplitOptions& o) {
  CreaseSplit out;
  const size_t nf = mesh.n_faces();
  const Vec3 draw = o.draw.normalized();
  const double deg = M_PI / 180.0;
  std::vector<double> facing(nf);  // |n · draw|: 1 on a top, 0 on a wall
  std::vector<char> top(nf);
  std::vector<int> flat_top(nf, -1), flat_wall(nf, -1);  // seeds of the fronts below
  for (auto f : mesh.faces()) {
    facing[f.idx()] = std::abs(face_normal(mesh, f).dot(draw));
    top[f.idx()] = facing[f.idx()] >= std::cos(o.angle_deg * deg);
    if (facing[f.idx()] >= std::cos(o.flat_deg * deg)) flat_top[f.idx()] = 0;
    if (facing[f.idx()] <= std::sin(o.flat_deg * deg)) flat_wall[f.idx()] = 0;
  }
  // The turn's radius at the line: the band between clearly top and clearly wall is this wide,
  // and the normal turns (90° − 2 · flat) across it.
  const std::vector<double> to_top = face_front(mesh, flat_top).distance;
  const std::vector<double> to_wall = face_front(mesh, flat_wall).distance;
  const double turned = (90.0 - 2.0 * o.flat_deg) * deg;
  // The line: edges between a top face and a wall face, grouped into connected stretches.
  std::vector<int> line;
  std::vector<char> tight;
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    const int a = mesh.face_handle(mesh.halfedge_handle(e, 0)).idx();
    const int b = mesh.face_handle(mesh.halfedge_handle(e, 1)).idx();
    if (top[a] == top[b]) continue;
    line.push_back(e.idx());
    const double width = std::min(to_top[a] + to_wall[a], to_top[b] + to_wall[b]);
    tight.push_back(o.bend_radius_mm > 0 && width < turned * o.bend_radius_mm);
  }
  UnionFind stretch(mesh.n_vertices());
  for (int e : line) {
    const auto h = mesh.halfedge_handle(mesh.edge_handle(e), 0);
    stretch.unite(mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx());
  }
  std::map<int, std::pair<double, double>> length;  // per stretch: (tight, all)
  for (size_t i = 0; i < line.size(); ++i) {
    const auto eh = mesh.edge_handle(line[i]);
    const auto h = mesh.halfedge_handle(eh, 0);
    const double l = mesh.calc_edge_length(eh);
    auto& [t, all] = length[stretch.find(mesh.from_vertex_handle(h).idx())];
    all += l;
    if (tight[i]) t += l;
    out.line_length_mm += l;
    if (tight[i]) out.tight_line_mm += l;
  }
  std::vector<int> cut;
  for (size_t i = 0; i < line.size(); ++i) {
    const auto eh = mesh.edge_handle(line[i]);
    const auto h = mesh.halfedge_handle(eh, 0);
    const auto& [t, all] = length[stretch.find(mesh.from_vertex_handle(h).idx())];
    if (t < o.min_tight_share * all) continue;
    cut.push_back(line[i]);
    out.cut_length_mm += mesh.calc_edge_length(eh);
  }
  // The pieces: faces joined across every edge that is not cut.
  std::vector<char> is_cut(mesh.n_edges(), 0);
  for (int e : cut) is_cut[e] = 1;
  out.pieces = connected_pieces(mesh, &is_cut);
  return out;
}

}  // namespace spiralcool
