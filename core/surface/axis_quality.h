#pragma once
/// \file axis_quality.h
/// Measures of a channel axis on its working surface: spacing between neighbouring turns,
/// self-intersection, and coverage of the surface (the share within 0.6·W of an axis). Used by
/// the report and by the tests alike.

#include <memory>
#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool {

/// For every axis point, the distance (mm) across the channel to the neighbouring turn: the nearest
/// axis point in the point's normal plane (within about 6°) whose BDM differs from its own by
/// W/2 to 3W/2 — on an evenly spaced spiral, the next turn inwards or outwards, at distance ≈ W.
/// +inf where no such point exists. `bdm` holds the BDM value of each axis point. The axis is
/// densified to pitch/50 so the result errs by at most pitch/100.
std::vector<double> neighbour_spacing(const std::vector<Vec3>& axis, const std::vector<double>& bdm,
                                      double pitch_mm);

/// Share (0–1) of the axis length that has a neighbouring turn whose spacing lies within
/// pitch·(1 ± tolerance); 1 when no part of the axis has a neighbouring turn.
double spacing_share_within(const std::vector<Vec3>& axis, const std::vector<double>& spacing,
                            double pitch_mm, double tolerance);

/// Share (0–1) of the axis length that has a neighbouring turn at all.
double neighbour_share(const std::vector<Vec3>& axis, const std::vector<double>& spacing);

/// Smallest distance (mm) between two segments of the polyline that do not share a point, exact
/// while below the longest segment's length and that length otherwise (+inf for fewer than three
/// segments). Zero means the axis crosses itself.
double min_nonadjacent_distance(const std::vector<Vec3>& axis);

/// Smallest distance (mm) between two points of the axis more than `separation_mm` apart along it:
/// how close neighbouring turns come (tubes need OD + gap). Exact up to 2 × separation_mm; larger
/// gaps may be reported as +inf.
double min_turn_gap(const std::vector<Vec3>& axis, double separation_mm);

struct CoverageOptions {
  double radius_mm = 12.0;  ///< a surface point is covered within this distance of an axis (0.6·W)
  double min_boundary_mm = 10.0;  ///< only points with BDM above this count (W/2)
  double resolution_mm = 1.0;     ///< faces are subdivided into sub-triangles of about this size
  const std::vector<char>* face_mask = nullptr;  ///< restrict to faces with a non-zero flag
};

struct CoverageResult {
  double eligible_area_mm2 = 0;  ///< area with BDM > min_boundary_mm
  double covered_area_mm2 = 0;   ///< of that, the area within radius_mm of an axis
  double share() const {
    return eligible_area_mm2 > 0 ? covered_area_mm2 / eligible_area_mm2 : 1.0;
  }
};

/// Area-weighted coverage of the surface by a set of axes, sampled at sub-triangle centroids.
CoverageResult coverage(const Mesh& mesh, const std::vector<double>& bdm,
                        const std::vector<std::vector<Vec3>>& axes, const CoverageOptions& options);

/// Arc length from the first point to each point of a polyline (0 for the first).
std::vector<double> arc_lengths(const std::vector<Vec3>& p);

/// Length (mm) of a polyline: arc_lengths(p).back(), 0 for fewer than two points.
double polyline_length(const std::vector<Vec3>& p);

/// Distance (mm) from p to the segment ab (to a when a = b).
double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b);

/// Distance (mm) from p to a polyline (+inf for fewer than two points), by every segment.
double point_polyline_distance(const Vec3& p, const std::vector<Vec3>& line);

/// The point of triangle abc closest to p.
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Distance (mm) from a point to the closest point of a triangle.
double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Closest points on a mesh, exact per triangle, with a k-d tree over face centroids (built once)
/// to find the candidate faces.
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
  Hit closest(const Vec3& q) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Distance (mm) from each query point to the mesh surface (ClosestPointQuery).
std::vector<double> distance_to_mesh(const Mesh& mesh, const std::vector<Vec3>& queries);

}  // namespace spiralcool
