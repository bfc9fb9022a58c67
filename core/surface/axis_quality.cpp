#include "core/surface/axis_quality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "core/point_tree.h"

namespace spiralcool {

namespace {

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

}  // namespace

std::vector<double> neighbour_spacing(const std::vector<Vec3>& axis, const std::vector<double>& bdm,
                                      double pitch_mm) {
  PointCloud cloud;
  std::vector<double> value;
  densify(axis, &bdm, pitch_mm / 50.0, cloud.pts, &value);
  PointTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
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
  PointCloud mids;
  double l_max = 0;
  for (size_t i = 0; i + 1 < axis.size(); ++i) {
    mids.pts.push_back(0.5 * (axis[i] + axis[i + 1]));
    l_max = std::max(l_max, (axis[i + 1] - axis[i]).norm());
  }
  PointTree tree(3, mids, nanoflann::KDTreeSingleIndexAdaptorParams(10));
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
  PointCloud cloud;
  std::vector<size_t> axis_end;  // cloud points [axis_end[k−1], axis_end[k]) are axis k's
  for (const auto& axis : axes) {
    densify(axis, nullptr, o.radius_mm / 20.0, cloud.pts, nullptr);
    axis_end.push_back(cloud.pts.size());
  }
  CoverageResult r;
  r.covered_by_axis_mm2.assign(axes.size(), 0.0);
  std::unique_ptr<PointTree> tree;
  if (!cloud.pts.empty()) {
    tree = std::make_unique<PointTree>(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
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
      unsigned nearest = 0;
      if (tree && nearest_squared(*tree, q, &nearest) <= r2) {
        r.covered_area_mm2 += sub_area;
        const size_t k = static_cast<size_t>(
            std::upper_bound(axis_end.begin(), axis_end.end(), size_t{nearest}) - axis_end.begin());
        r.covered_by_axis_mm2[k] += sub_area;
      }
    };
    for (int i = 0; i < s; ++i)
      for (int j = 0; i + j < s; ++j) {
        visit((i + 1.0 / 3) / s, (j + 1.0 / 3) / s);
        if (i + j < s - 1) visit((i + 2.0 / 3) / s, (j + 2.0 / 3) / s);
      }
  }
  return r;
}

double min_turn_gap(const std::vector<Vec3>& axis, double separation_mm) {
  // Points on a grid of cells as large as the gap of interest is not known beforehand: cells of
  // separation / 4, searched ring by ring until the ring is farther than the best found.
  const size_t n = axis.size();
  double best = std::numeric_limits<double>::infinity();
  if (n < 2) return best;
  const std::vector<double> s = arc_lengths(axis);
  CellGrid grid(std::max(1.0, 0.25 * separation_mm));
  for (size_t i = 0; i < n; ++i) grid.insert(axis[i], i);
  for (size_t i = 0; i < n; ++i)
    for (int ring = 0; ring <= 8 && (ring - 1) * grid.cell_mm() < best; ++ring)
      grid.visit_ring(axis[i], ring, [&](const std::vector<size_t>& cell) {
        for (size_t j : cell)
          if (std::abs(s[j] - s[i]) > separation_mm)
            best = std::min(best, (axis[j] - axis[i]).norm());
        return false;
      });
  return best;
}

}  // namespace spiralcool
