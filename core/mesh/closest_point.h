#pragma once
/// \file closest_point.h
/// Closest points on a triangle mesh: exact per triangle, with a k-d tree over the face centroids
/// (built once) to find the candidate faces. Used wherever a point must be put back on a surface
/// or measured against a part: fairing, legs, clearances.

#include <memory>
#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool {

class ClosestPointQuery {
 public:
  explicit ClosestPointQuery(const Mesh& mesh);
  ~ClosestPointQuery();
  ClosestPointQuery(const ClosestPointQuery&) = delete;
  ClosestPointQuery& operator=(const ClosestPointQuery&) = delete;

  struct Hit {
    int face = -1;
    Vec3 point = Vec3::Zero();
    double distance = 0;
  };
  /// The closest point of the mesh to q; of equally close faces, the lowest index.
  Hit closest(const Vec3& q) const;
  /// The distance from q to the mesh where it is below `limit`, else +inf: only the faces that
  /// can be that near are examined, so a point far off costs one nearest-centroid search (a
  /// clearance check needs nothing more).
  double distance_below(const Vec3& q, double limit) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Distance (mm) from each query point to the mesh surface (ClosestPointQuery).
std::vector<double> distance_to_mesh(const Mesh& mesh, const std::vector<Vec3>& queries);

}  // namespace spiralcool
