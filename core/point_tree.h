#pragma once
/// \file point_tree.h
/// The k-d tree over 3-D points that core's nearest-point queries share (nanoflann). Included by
/// core's sources only: nanoflann is a private dependency of the core target.

#include <nanoflann.hpp>

#include <limits>
#include <vector>

#include "core/geometry.h"

namespace spiralcool {

/// A point set as nanoflann's dataset adaptor wants it.
struct PointCloud {
  std::vector<Vec3> pts;
  size_t kdtree_get_point_count() const { return pts.size(); }
  double kdtree_get_pt(size_t i, size_t d) const { return pts[i][static_cast<int>(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using PointTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud>,
                                        PointCloud, 3, unsigned>;

/// Squared distance from q to the nearest point of the tree (+inf for an empty tree); that
/// point's index in `index` when given.
inline double nearest_squared(const PointTree& tree, const Vec3& q, unsigned* index = nullptr) {
  unsigned idx = 0;
  double d2 = std::numeric_limits<double>::infinity();
  nanoflann::KNNResultSet<double, unsigned> rs(1);
  rs.init(&idx, &d2);
  tree.findNeighbors(rs, q.data(), nanoflann::SearchParams(10));
  if (index) *index = idx;
  return d2;
}

}  // namespace spiralcool
