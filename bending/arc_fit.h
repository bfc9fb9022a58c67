#pragma once
/// \file arc_fit.h
/// A channel axis as a bendable centre line: straights and circular arcs, G1 (tangent-continuous),
/// for a free-form (variable-radius) bender. Two placements of the bend vertices are tried — an arc
/// spline through evenly spaced tangent points, and Douglas–Peucker vertices on the axis filleted
/// with the circle through their neighbours — each tightened until the exact deviation of the
/// result from the axis is within the tolerance; the one with fewer bends is kept. What the bender
/// cannot make — an arc below its smallest radius, a straight below its shortest — is never hidden:
/// tube_checks() (tube_design.h) reports each with where and by how much.

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "bending/tube_path.h"

namespace spiralcool {

struct FreeformOptions {
  double min_clr_mm = 36.0;    ///< smallest centre-line radius (default 3 × OD of a 12 mm tube)
  double min_straight_mm = 0;  ///< shortest straight between bends
  double tolerance_mm = 0.5;   ///< centre line within this of the axis
};

struct TubeFit {
  TubePath path;
  LraTable lra;
  double max_deviation_mm = 0;  ///< exact, both ways between the centre line and the axis
  double axis_length_mm = 0;
  size_t worst_axis_point = 0;    ///< the axis point farthest from the centre line (or 0)
  double chord_tolerance_mm = 0;  ///< the setting used: tangent-point spacing or chord tolerance
  double bends_per_m() const {
    return 1000.0 * static_cast<double>(path.bends()) / std::max(lra.cut_length_mm, 1e-9);
  }
};

/// \throw InputError for fewer than two points, a non-finite coordinate, two consecutive points
/// closer than 1e-6 mm, or a reversal (two consecutive segments at more than 179°), naming the
/// point.
void check_axis(const std::vector<Vec3>& axis);

/// The axis averaged over ±6 mm of its length, no point moved more than a third of the tolerance:
/// what the fits follow (the mesh leaves kinks an edge long that no bender should).
std::vector<Vec3> smoothed_axis(const std::vector<Vec3>& axis, double tolerance_mm);

/// An axis made ready to measure fitted paths against — its segments put in a grid once, since a
/// fit measures many candidates.
class AxisGauge {
 public:
  AxisGauge(const std::vector<Vec3>& axis, double tolerance_mm);
  ~AxisGauge();
  AxisGauge(const AxisGauge&) = delete;
  AxisGauge& operator=(const AxisGauge&) = delete;

  /// The path measured against the axis: LRA table and exact two-way deviation; `setting` is
  /// recorded as chord_tolerance_mm.
  TubeFit measure(TubePath path, double setting) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Where the lines q0 + α·t0 and q1 + β·t1 (unit directions) come closest — the midpoint of their
/// two closest points — when α > 0 and β < 0: q0's line runs on to it and q1's comes from it, as
/// for a bend vertex between two tangent points. False for parallel lines or a crossing behind.
bool crossing_ahead(const Vec3& q0, const Vec3& t0, const Vec3& q1, const Vec3& t1, Vec3& x);

/// The polyline without the vertices where it runs straight on (they make no bend).
std::vector<Vec3> without_straight_vertices(const std::vector<Vec3>& v);

/// A G1 arc spline: bend vertices (ends first and last) and each vertex's tangent length.
struct ArcSpline {
  std::vector<Vec3> vertices;
  std::vector<double> tangent_lengths;
};

/// The arc spline fit_freeform() lays on a smoothed axis: tangent points placed greedily, each as
/// far as max_spacing allows with its arc within `within` of the axis and no tighter than
/// min_clr (0: any radius).
ArcSpline arc_spline(const std::vector<Vec3>& smooth, double max_spacing, double within,
                     double min_clr);

/// Fits the axis (inlet first). \throw InputError for fewer than two points, a non-finite
/// coordinate, two consecutive points closer than 1e-6 mm, or a reversal (two consecutive segments
/// at more than 179°), naming the point; or for non-positive options.
TubeFit fit_freeform(const std::vector<Vec3>& axis, const FreeformOptions& options);

/// Points every `step_mm` along the straights and arcs of a path (for drawing and measuring).
std::vector<Vec3> sample_path(const TubePath& path, const LraTable& lra, double step_mm);

}  // namespace spiralcool
