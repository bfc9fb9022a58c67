#pragma once
/// \file axis_quality.h
/// Measures of a channel axis on its working surface: spacing between neighbouring turns,
/// self-intersection, and coverage of the surface (the share within 0.6·W of an axis). Used by
/// the report and by the tests alike. (General geometry — lengths, distances, the cell grid — is
/// core/geometry.h; closest points on a mesh, core/mesh/closest_point.h.)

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
  /// Per axis, the covered area nearest to it (a channel's share of the heat).
  std::vector<double> covered_by_axis_mm2;
  double share() const {
    return eligible_area_mm2 > 0 ? covered_area_mm2 / eligible_area_mm2 : 1.0;
  }
};

/// Area-weighted coverage of the surface by a set of axes, sampled at sub-triangle centroids.
CoverageResult coverage(const Mesh& mesh, const std::vector<double>& bdm,
                        const std::vector<std::vector<Vec3>>& axes, const CoverageOptions& options);

}  // namespace spiralcool
