#include "core/surface/axis_quality.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <tuple>

namespace spiralcool {

namespace {

struct Cloud {
  std::vector<Vec3> pts;
  size_t kdtree_get_point_count() const { return pts.size(); }
  double kdtree_get_pt(size_t i, size_t d) const { return pts[i][static_cast<int>(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud,
                                                 3, unsigned>;

double nearest_sq(const Tree& tree, const Vec3& q) {
  unsigned idx = 0;
  double d2 = std::numeric_limits<double>::infinity();
  nanoflann::KNNResultSet<double, unsigned> rs(1);
  rs.init(&idx, &d2);
  tree.findNeighbors(rs, q.data(), nanoflann::SearchParams(10));
  return d2;
}

/// Points every `step` mm along a polyline, with a scalar carried linearly.
void densify(const std::vector<Vec3>& axis, const std::vector<double>* value, double step,
             std::vector<Vec3>& out, std::vector<double>* out_value) {
  for (size_t i = 0; i + 1 < axis.size(); ++i) {
    const double len = (axis[i + 1] - axis[i]).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) / n;
      out.push_back((1 - t) * axis[i] + t * axis[i + 1]);
      if (value) out_value->push_back((1 - t) * (*value)[i] + t * (*value)[i + 1]);
    }
  }
  if (!axis.empty()) {
    out.push_back(axis.back());
    if (value) out_value->push_back(value->back());
  }
}

/// Closest points of segments p1q1 and p2q2 (Ericson, Real-Time Collision Detection §5.1.9).
double segment_distance(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= 0 && e <= 0) return r.norm();
  if (a <= 0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), den = a * e - b * b;
      s = den > 0 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

}  // namespace

std::vector<double> neighbour_spacing(const std::vector<Vec3>& axis, const std::vector<double>& bdm,
                                      double pitch_mm) {
  Cloud cloud;
  std::vector<double> value;
  densify(axis, &bdm, pitch_mm / 50.0, cloud.pts, &value);
  Tree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  std::vector<double> spacing(axis.size(), std::numeric_limits<double>::infinity());
  std::vector<std::pair<unsigned, double>> hits;
  const double radius = 1.5 * pitch_mm;
  // Across the channel: within about 6° of the normal plane of the axis at the point.
  const double max_along = 0.1;
  for (size_t i = 0; i < axis.size(); ++i) {
    const Vec3 t = (axis[std::min(i + 1, axis.size() - 1)] - axis[i > 0 ? i - 1 : 0]).normalized();
    hits.clear();
    tree.radiusSearch(axis[i].data(), radius * radius, hits, nanoflann::SearchParams(10, 0, false));
    for (const auto& [j, d2] : hits) {
      const double db = std::abs(value[j] - bdm[i]);
      if (db < 0.5 * pitch_mm || db > 1.5 * pitch_mm) continue;
      const double d = std::sqrt(d2);
      if (std::abs((cloud.pts[j] - axis[i]).dot(t)) > max_along * d) continue;
      spacing[i] = std::min(spacing[i], d);
    }
  }
  return spacing;
}

double spacing_share_within(const std::vector<Vec3>& axis, const std::vector<double>& spacing,
                            double pitch_mm, double tolerance) {
  // Only the length that has a neighbouring turn can be evenly or unevenly spaced; a single lane
  // (the outer half of a first turn with nothing beyond it, say) is neither, and gaps show in the
  // coverage instead.
  double total = 0, good = 0;
  auto has = [&](size_t i) { return std::isfinite(spacing[i]) ? 1.0 : 0.0; };
  auto ok = [&](size_t i) { return std::abs(spacing[i] - pitch_mm) <= tolerance * pitch_mm; };
  for (size_t i = 0; i + 1 < axis.size(); ++i) {
    const double len = (axis[i + 1] - axis[i]).norm();
    total += 0.5 * len * (has(i) + has(i + 1));
    good += 0.5 * len * (ok(i) + ok(i + 1));
  }
  return total > 0 ? good / total : 1.0;
}

double neighbour_share(const std::vector<Vec3>& axis, const std::vector<double>& spacing) {
  double total = 0, with = 0;
  for (size_t i = 0; i + 1 < axis.size(); ++i) {
    const double len = (axis[i + 1] - axis[i]).norm();
    total += len;
    with += 0.5 * len * (std::isfinite(spacing[i]) + std::isfinite(spacing[i + 1]));
  }
  return total > 0 ? with / total : 0.0;
}

double min_nonadjacent_distance(const std::vector<Vec3>& axis) {
  if (axis.size() < 4) return std::numeric_limits<double>::infinity();
  Cloud mids;
  double l_max = 0;
  for (size_t i = 0; i + 1 < axis.size(); ++i) {
    mids.pts.push_back(0.5 * (axis[i] + axis[i + 1]));
    l_max = std::max(l_max, (axis[i + 1] - axis[i]).norm());
  }
  Tree tree(3, mids, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  // Two segments closer than l_max have midpoints within 2·l_max of each other; beyond that the
  // exact value does not matter for a crossing test, and l_max itself is reported as a floor.
  double best = std::numeric_limits<double>::infinity();
  std::vector<std::pair<unsigned, double>> hits;
  const double radius = 2.0 * l_max;
  for (size_t i = 0; i < mids.pts.size(); ++i) {
    hits.clear();
    tree.radiusSearch(mids.pts[i].data(), radius * radius, hits,
                      nanoflann::SearchParams(10, 0, false));
    for (const auto& h : hits) {
      const size_t j = h.first;
      if (j <= i + 1) continue;
      best = std::min(best, segment_distance(axis[i], axis[i + 1], axis[j], axis[j + 1]));
    }
  }
  return std::isfinite(best) ? std::min(best, l_max) : l_max;
}

CoverageResult coverage(const Mesh& mesh, const std::vector<double>& bdm,
                        const std::vector<std::vector<Vec3>>& axes, const CoverageOptions& o) {
  Cloud cloud;
  for (const auto& axis : axes) densify(axis, nullptr, o.radius_mm / 20.0, cloud.pts, nullptr);
  CoverageResult r;
  std::unique_ptr<Tree> tree;
  if (!cloud.pts.empty()) {
    tree = std::make_unique<Tree>(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    tree->buildIndex();
  }
  const double r2 = o.radius_mm * o.radius_mm;
  for (auto f : mesh.faces()) {
    if (o.face_mask && !(*o.face_mask)[f.idx()]) continue;
    const auto p = face_points(mesh, f);
    std::array<double, 3> d;
    int k = 0;
    for (auto v : mesh.fv_range(f)) d[k++] = bdm[v.idx()];
    const double area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    const double longest =
        std::max({(p[1] - p[0]).norm(), (p[2] - p[1]).norm(), (p[0] - p[2]).norm()});
    const int s = std::max(1, static_cast<int>(std::ceil(longest / o.resolution_mm)));
    const double sub_area = area / (static_cast<double>(s) * s);
    auto visit = [&](double u, double v) {
      const double w = 1.0 - u - v;
      const double value = w * d[0] + u * d[1] + v * d[2];
      if (!(value > o.min_boundary_mm)) return;
      r.eligible_area_mm2 += sub_area;
      const Vec3 q = w * p[0] + u * p[1] + v * p[2];
      if (tree && nearest_sq(*tree, q) <= r2) r.covered_area_mm2 += sub_area;
    };
    for (int i = 0; i < s; ++i)
      for (int j = 0; i + j < s; ++j) {
        visit((i + 1.0 / 3) / s, (j + 1.0 / 3) / s);
        if (i + j < s - 1) visit((i + 2.0 / 3) / s, (j + 2.0 / 3) / s);
      }
  }
  return r;
}

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Ericson §5.1.5: the closest point by Voronoi regions of the triangle.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double den = 1.0 / (va + vb + vc);
  return a + ab * (vb * den) + ac * (vc * den);
}

double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  return (closest_point_on_triangle(p, a, b, c) - p).norm();
}

struct ClosestPointQuery::Impl {
  Cloud centroids;
  std::vector<std::array<Vec3, 3>> tri;
  double r_max = 0;
  std::unique_ptr<Tree> tree;
};

ClosestPointQuery::ClosestPointQuery(const Mesh& mesh) : impl_(std::make_unique<Impl>()) {
  for (auto f : mesh.faces()) {
    const auto p = face_points(mesh, f);
    const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
    impl_->centroids.pts.push_back(c);
    impl_->tri.push_back(p);
    for (const Vec3& q : p) impl_->r_max = std::max(impl_->r_max, (q - c).norm());
  }
  impl_->tree =
      std::make_unique<Tree>(3, impl_->centroids, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  impl_->tree->buildIndex();
}

ClosestPointQuery::~ClosestPointQuery() = default;

ClosestPointQuery::Hit ClosestPointQuery::closest(const Vec3& q) const {
  // The nearest centroid's own triangle is at most that far, so the search radius below holds
  // every triangle that can be closer.
  const double reach = std::sqrt(nearest_sq(*impl_->tree, q)) + impl_->r_max;
  std::vector<std::pair<unsigned, double>> hits;
  impl_->tree->radiusSearch(q.data(), reach * reach, hits, nanoflann::SearchParams(10, 0, false));
  Hit best;
  best.distance = std::numeric_limits<double>::infinity();
  for (const auto& h : hits) {
    const auto& t = impl_->tri[h.first];
    const Vec3 c = closest_point_on_triangle(q, t[0], t[1], t[2]);
    const double d = (c - q).norm();
    if (d < best.distance || (d == best.distance && static_cast<int>(h.first) < best.face)) {
      best.distance = d;
      best.point = c;
      best.face = static_cast<int>(h.first);
    }
  }
  return best;
}

std::vector<double> distance_to_mesh(const Mesh& mesh, const std::vector<Vec3>& queries) {
  const ClosestPointQuery query(mesh);
  std::vector<double> out;
  out.reserve(queries.size());
  for (const Vec3& q : queries) out.push_back(query.closest(q).distance);
  return out;
}

double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double min_turn_gap(const std::vector<Vec3>& axis, double separation_mm) {
  // Points on a grid of cells as large as the gap of interest is not known beforehand: cells of
  // separation / 4, searched ring by ring until the ring is farther than the best found.
  const size_t n = axis.size();
  double best = std::numeric_limits<double>::infinity();
  if (n < 2) return best;
  const std::vector<double> s = arc_lengths(axis);
  const double cell = std::max(1.0, 0.25 * separation_mm);
  std::map<std::tuple<int, int, int>, std::vector<size_t>> grid;
  auto key = [&](const Vec3& p) {
    return std::make_tuple(static_cast<int>(std::floor(p.x() / cell)),
                           static_cast<int>(std::floor(p.y() / cell)),
                           static_cast<int>(std::floor(p.z() / cell)));
  };
  for (size_t i = 0; i < n; ++i) grid[key(axis[i])].push_back(i);
  for (size_t i = 0; i < n; ++i) {
    const auto [x, y, z] = key(axis[i]);
    for (int ring = 0; ring <= 8 && (ring - 1) * cell < best; ++ring)
      for (int dx = -ring; dx <= ring; ++dx)
        for (int dy = -ring; dy <= ring; ++dy)
          for (int dz = -ring; dz <= ring; ++dz) {
            if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != ring) continue;
            auto it = grid.find({x + dx, y + dy, z + dz});
            if (it == grid.end()) continue;
            for (size_t j : it->second)
              if (std::abs(s[j] - s[i]) > separation_mm)
                best = std::min(best, (axis[j] - axis[i]).norm());
          }
  }
  return best;
}

double point_polyline_distance(const Vec3& p, const std::vector<Vec3>& line) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < line.size(); ++i)
    best = std::min(best, point_segment_distance(p, line[i], line[i + 1]));
  return best;
}

std::vector<double> arc_lengths(const std::vector<Vec3>& p) {
  std::vector<double> s(p.size(), 0.0);
  for (size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  return s;
}

double polyline_length(const std::vector<Vec3>& p) {
  return p.empty() ? 0.0 : arc_lengths(p).back();
}

}  // namespace spiralcool
