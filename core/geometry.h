#pragma once
/// \file geometry.h
/// The few general helpers every floor uses: the point type, polyline lengths, point–segment,
/// point–polyline, segment–segment and point–triangle distances, the circumradius that every radius
/// gauge is built on, and the one uniform cell grid for neighbour queries below a bound. Nothing
/// here knows meshes, surfaces or tubes.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace spiralcool {

using Vec3 = Eigen::Vector3d;

/// Arc length from the first point to each point of a polyline (0 for the first).
std::vector<double> arc_lengths(const std::vector<Vec3>& p);

/// Length (mm) of a polyline: arc_lengths(p).back(), 0 for fewer than two points.
double polyline_length(const std::vector<Vec3>& p);

/// Distance (mm) from p to the segment ab (to a when a = b).
double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b);

/// Distance (mm) from p to a polyline (+inf for fewer than two points), by every segment.
double point_polyline_distance(const Vec3& p, const std::vector<Vec3>& line);

/// Distance (mm) between the closest points of segments p1q1 and p2q2 (either may be a point).
double segment_distance(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2);

/// The point of triangle abc closest to p.
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Distance (mm) from a point to the closest point of a triangle.
double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Radius (mm) of the circle through a, b and c; +inf when they are (nearly) collinear. Every
/// radius gauge of SpiralCool — the spirals' stop rule, the fairing, the fits — is this circle
/// through points some distance apart along a curve.
double circumradius(const Vec3& a, const Vec3& b, const Vec3& c);

/// Indices in cubic cells of one size: for neighbour queries below a bound (points within a weld
/// tolerance, axis points within a turn gap, segments within a fit's tolerance). Lookups only, so
/// results never depend on the order of the cells in memory.
class CellGrid {
 public:
  using Key = std::array<int64_t, 3>;

  /// Cells of `cell_mm` (> 0), counted from `origin`.
  explicit CellGrid(double cell_mm, const Vec3& origin = Vec3::Zero())
      : cell_(cell_mm), origin_(origin) {}

  double cell_mm() const { return cell_; }
  Key key(const Vec3& p) const {
    Key k;
    for (int i = 0; i < 3; ++i)
      k[i] = static_cast<int64_t>(std::floor((p[i] - origin_[i]) / cell_));
    return k;
  }

  /// Adds `index` to the cell of p.
  void insert(const Vec3& p, size_t index) { cells_[key(p)].push_back(index); }

  /// Adds `index` to every cell the box [lo, hi] touches (a segment's bounding box).
  void insert_box(const Vec3& lo, const Vec3& hi, size_t index);

  /// Calls visit(indices) for each non-empty cell at Chebyshev distance exactly `ring` from p's
  /// cell (ring 0: p's own cell), in a fixed order (x, then y, then z, each ascending); stops
  /// early, and returns true, once visit returns true.
  template <class Visit>
  bool visit_ring(const Vec3& p, int ring, Visit&& visit) const {
    const Key c = key(p);
    for (int dx = -ring; dx <= ring; ++dx)
      for (int dy = -ring; dy <= ring; ++dy)
        for (int dz = -ring; dz <= ring; ++dz) {
          if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != ring) continue;
          auto it = cells_.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it != cells_.end() && visit(it->second)) return true;
        }
    return false;
  }

  /// Calls visit(indices) for each non-empty cell of the 27 around p's cell (p's included), in the
  /// fixed order of visit_ring with every offset in −1 … 1; stops early as visit_ring does.
  template <class Visit>
  bool visit_near(const Vec3& p, Visit&& visit) const {
    const Key c = key(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it != cells_.end() && visit(it->second)) return true;
        }
    return false;
  }

 private:
  struct KeyHash {
    size_t operator()(const Key& k) const {
      return std::hash<uint64_t>()(static_cast<uint64_t>(k[0]) * 0x9E3779B97F4A7C15ull ^
                                   static_cast<uint64_t>(k[1]) * 0xC2B2AE3D27D4EB4Full ^
                                   static_cast<uint64_t>(k[2]) * 0x165667B19E3779F9ull);
    }
  };
  double cell_;
  Vec3 origin_;
  std::unordered_map<Key, std::vector<size_t>, KeyHash> cells_;
};

}  // namespace spiralcool
