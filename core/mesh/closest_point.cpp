#include "core/mesh/closest_point.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/point_tree.h"

namespace spiralcool {

struct ClosestPointQuery::Impl {
  PointCloud centroids;
  std::vector<std::array<Vec3, 3>> tri;
  double r_max = 0;
  std::unique_ptr<PointTree> tree;
};

ClosestPointQuery::ClosestPointQuery(const Mesh& mesh) : impl_(std::make_unique<Impl>()) {
  for (auto f : mesh.faces()) {
    const auto p = face_points(mesh, f);
    const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
    impl_->centroids.pts.push_back(c);
    impl_->tri.push_back(p);
    for (const Vec3& q : p) impl_->r_max = std::max(impl_->r_max, (q - c).norm());
  }
  impl_->tree = std::make_unique<PointTree>(3, impl_->centroids,
                                            nanoflann::KDTreeSingleIndexAdaptorParams(10));
  impl_->tree->buildIndex();
}

ClosestPointQuery::~ClosestPointQuery() = default;

ClosestPointQuery::Hit ClosestPointQuery::closest(const Vec3& q) const {
  // The nearest centroid's own triangle is at most that far, so the search radius below holds
  // every triangle that can be closer.
  const double reach = std::sqrt(nearest_squared(*impl_->tree, q)) + impl_->r_max;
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

double ClosestPointQuery::distance_below(const Vec3& q, double limit) const {
  const double inf = std::numeric_limits<double>::infinity();
  // Every point of a face lies within r_max of its centroid: a face nearer q than `limit` has
  // its centroid within limit + r_max.
  const double reach = limit + impl_->r_max;
  if (!(limit > 0) || std::sqrt(nearest_squared(*impl_->tree, q)) > reach) return inf;
  std::vector<std::pair<unsigned, double>> hits;
  impl_->tree->radiusSearch(q.data(), reach * reach, hits, nanoflann::SearchParams(10, 0, false));
  double best = inf;
  for (const auto& h : hits) {
    const auto& t = impl_->tri[h.first];
    best = std::min(best, (closest_point_on_triangle(q, t[0], t[1], t[2]) - q).norm());
  }
  return best < limit ? best : inf;
}

std::vector<double> distance_to_mesh(const Mesh& mesh, const std::vector<Vec3>& queries) {
  const ClosestPointQuery query(mesh);
  std::vector<double> out;
  out.reserve(queries.size());
  for (const Vec3& q : queries) out.push_back(query.closest(q).distance);
  return out;
}

}  // namespace spiralcool
