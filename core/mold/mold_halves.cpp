#include "core/mold/mold_halves.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/mesh/submesh.h"
#include "core/union_find.h"

namespace spiralcool {

namespace {

/// The part's triangles binned on the plane square to the draw direction: every visibility ray is
/// parallel to draw, so a ray meets only the triangles whose shadow holds its foot.
class DrawShadow {
 public:
  DrawShadow(const Mesh& part, const Vec3& draw) : draw_(draw) {
    e1_ = draw.unitOrthogonal();
    e2_ = draw.cross(e1_);
    for (auto f : part.faces()) {
      const auto c = face_points(part, f);
      Tri t;
      for (int i = 0; i < 3; ++i) {
        t.uv[i] = {c[i].dot(e1_), c[i].dot(e2_)};
        t.h[i] = c[i].dot(draw);
      }
      tris_.push_back(t);
    }
    lo_ = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    hi_ = -lo_;
    for (const Tri& t : tris_)
      for (const auto& p : t.uv) {
        lo_ = lo_.cwiseMin(p);
        hi_ = hi_.cwiseMax(p);
      }
    const double cells = std::max(1.0, std::sqrt(static_cast<double>(tris_.size()) / 2.0));
    cell_ = std::max((hi_ - lo_).maxCoeff() / cells, 1e-9);
    nx_ = static_cast<int>((hi_.x() - lo_.x()) / cell_) + 1;
    ny_ = static_cast<int>((hi_.y() - lo_.y()) / cell_) + 1;
    bins_.assign(static_cast<size_t>(nx_) * ny_, {});
    for (int k = 0; k < static_cast<int>(tris_.size()); ++k) {
      const Tri& t = tris_[k];
      Eigen::Vector2d a = t.uv[0].cwiseMin(t.uv[1]).cwiseMin(t.uv[2]);
      Eigen::Vector2d b = t.uv[0].cwiseMax(t.uv[1]).cwiseMax(t.uv[2]);
      for (int i = cx(a.x()); i <= cx(b.x()); ++i)
        for (int j = cy(a.y()); j <= cy(b.y()); ++j)
          bins_[static_cast<size_t>(j) * nx_ + i].push_back(k);
    }
  }

  /// Whether the ray from p along +draw (up) or −draw (down) meets the part beyond `gap`.
  bool blocked(const Vec3& p, bool up, double gap) const {
    const Eigen::Vector2d q(p.dot(e1_), p.dot(e2_));
    const double h = p.dot(draw_);
    if (q.x() < lo_.x() || q.y() < lo_.y() || q.x() > hi_.x() || q.y() > hi_.y()) return false;
    for (int k : bins_[static_cast<size_t>(cy(q.y())) * nx_ + cx(q.x())]) {
      const Tri& t = tris_[k];
      // Barycentric coordinates of q in the shadow triangle.
      const Eigen::Vector2d v0 = t.uv[1] - t.uv[0], v1 = t.uv[2] - t.uv[0], v2 = q - t.uv[0];
      const double den = v0.x() * v1.y() - v1.x() * v0.y();
      if (std::abs(den) < 1e-18) continue;  // seen edge-on: the neighbours cover it
      const double b1 = (v2.x() * v1.y() - v1.x() * v2.y()) / den;
      const double b2 = (v0.x() * v2.y() - v2.x() * v0.y()) / den;
      if (b1 < 0 || b2 < 0 || b1 + b2 > 1) continue;
      const double ht = (1 - b1 - b2) * t.h[0] + b1 * t.h[1] + b2 * t.h[2];
      if (up ? ht > h + gap : ht < h - gap) return true;
    }
    return false;
  }

 private:
  struct Tri {
    std::array<Eigen::Vector2d, 3> uv;
    std::array<double, 3> h;
  };
  int cx(double x) const { return std::clamp(static_cast<int>((x - lo_.x()) / cell_), 0, nx_ - 1); }
  int cy(double y) const { return std::clamp(static_cast<int>((y - lo_.y()) / cell_), 0, ny_ - 1); }
  Vec3 draw_, e1_, e2_;
  std::vector<Tri> tris_;
  Eigen::Vector2d lo_, hi_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> bins_;
};

double face_area(const Mesh& m, OpenMesh::FaceHandle f) {
  const auto c = face_points(m, f);
  return 0.5 * (c[1] - c[0]).cross(c[2] - c[0]).norm();
}

}  // namespace

MoldHalvesResult split_mold_halves(const Mesh& offset, const Mesh& part,
                                   const MoldHalvesOptions& o) {
  const double len = o.draw.norm();
  if (!(len > 0) || !std::isfinite(len))
    throw InputError("draw_direction: must be a non-zero vector of finite numbers");
  const Vec3 draw = o.draw / len;
  MoldHalvesResult r;
  if (o.parting_height_mm) {
    r.parting_height_mm = *o.parting_height_mm;
  } else {
    r.parting_height_mm = std::numeric_limits<double>::infinity();
    for (auto v : part.vertices())
      r.parting_height_mm = std::min(r.parting_height_mm, part.point(v).dot(draw));
  }
  const DrawShadow shadow(part, draw);
  const double gap = 1e-6 * bounding_box_diagonal(part);
  // 1 cavity, 2 core, 0 left out.
  std::vector<int> side(offset.n_faces(), 0);
  for (auto f : offset.faces()) {
    const auto c = face_points(offset, f);
    const Vec3 centre = (c[0] + c[1] + c[2]) / 3.0;
    const double a = face_area(offset, f);
    const double h = centre.dot(draw) - r.parting_height_mm;
    if (o.block) {
      const auto& b = *o.block;
      bool inside = true;
      for (int i = 0; i < 3; ++i) inside = inside && centre[i] >= b[i] && centre[i] <= b[i + 3];
      if (!inside) {
        r.trimmed_area_mm2 += a;
        continue;
      }
    }
    if (std::abs(h) < o.parting_clearance_mm) {
      r.trimmed_area_mm2 += a;
      continue;
    }
    const bool up = !shadow.blocked(centre, true, gap), down = !shadow.blocked(centre, false, gap);
    if (up && !down)
      side[f.idx()] = 1;
    else if (down && !up)
      side[f.idx()] = 2;
    else if (up && down)
      side[f.idx()] = h > 0 ? 1 : 2;
    else {
      ++r.undercut_faces;
      r.undercut_area_mm2 += a;
    }
  }
  // Main pieces of each half: faces joined across edges, pieces below min_piece_share dropped.
  for (int s : {1, 2}) {
    MoldHalf& half = s == 1 ? r.cavity : r.core;
    half.name = s == 1 ? "cavity" : "core";
    UnionFind uf(static_cast<int>(offset.n_faces()));
    for (auto e : offset.edges()) {
      if (offset.is_boundary(e)) continue;
      const int f0 = offset.face_handle(offset.halfedge_handle(e, 0)).idx();
      const int f1 = offset.face_handle(offset.halfedge_handle(e, 1)).idx();
      if (side[f0] == s && side[f1] == s) uf.unite(f0, f1);
    }
    std::vector<double> piece_area(offset.n_faces(), 0.0);
    for (auto f : offset.faces())
      if (side[f.idx()] == s) piece_area[uf.find(f.idx())] += face_area(offset, f);
    const double largest = *std::max_element(piece_area.begin(), piece_area.end());
    std::vector<int> faces;
    for (auto f : offset.faces()) {
      if (side[f.idx()] != s) continue;
      const int root = uf.find(f.idx());
      if (piece_area[root] >= o.min_piece_share * largest && largest > 0) faces.push_back(f.idx());
    }
    for (size_t i = 0; i < piece_area.size(); ++i) {
      if (piece_area[i] <= 0) continue;
      if (piece_area[i] >= o.min_piece_share * largest) {
        ++half.pieces;
      } else {
        ++r.dropped_pieces;
        r.dropped_piece_area_mm2 += piece_area[i];
      }
    }
    Submesh sub = extract_submesh(offset, faces);
    half.mesh = std::move(sub.mesh);
    half.source_face = std::move(sub.parent_face);
    half.area_mm2 = surface_area(half.mesh);
  }
  return r;
}

}  // namespace spiralcool
