#pragma once
/// \file arc_fit.h
/// A channel axis as a bendable centre line: straights and circular arcs, G1 (tangent-continuous),
/// for a free-form (variable-radius) bender. Two placements of the bend vertices are tried — an arc
/// spline through evenly spaced tangent points, and Douglas–Peucker vertices on the axis filleted
/// with the circle through their neighbours — each tightened until the exact deviation of the
/// result from the axis is within the tolerance; the one with fewer bends is kept. What the bender
/// cannot make — an arc below its smallest radius, a straight below its shortest — is never hidden:
/// each is reported with where and by how much.

#include <string>
#include <vector>

#include "bending/tube_path.h"

namespace spiralcool {

struct FreeformOptions {
  double min_clr_mm = 36.0;    ///< smallest centre-line radius (default 3 × OD of a 12 mm tube)
  double min_straight_mm = 0;  ///< shortest straight between bends
  double tolerance_mm = 0.5;   ///< centre line within this of the axis
};

/// A constraint the fitted tube breaks, at a place on it.
struct FitIssue {
  std::string name;  ///< "min_clr", "min_straight", "tolerance"
  int bend = 0;      ///< bend (from 1) or straight (row of the LRA table) it concerns; 0 = none
  Vec3 at = Vec3::Zero();
  double value = 0, limit = 0;
};

struct FreeformFit {
  TubePath path;
  LraTable lra;
  double max_deviation_mm = 0;  ///< exact, both ways between the centre line and the axis
  double axis_length_mm = 0;
  size_t worst_axis_point = 0;  ///< the axis point farthest from the centre line (or 0)
  double bends_per_m = 0;
  double chord_tolerance_mm = 0;  ///< the setting used: tangent-point spacing or chord tolerance
  std::vector<FitIssue> issues;   ///< empty when the bender can make the tube as fitted
};

/// Fits the axis (inlet first). \throw InputError for fewer than two points, a non-finite
/// coordinate, two consecutive points closer than 1e-6 mm, or a reversal (two consecutive segments
/// at more than 179°), naming the point; or for non-positive options.
FreeformFit fit_freeform(const std::vector<Vec3>& axis, const FreeformOptions& options);

/// Points every `step_mm` along the straights and arcs of a path (for drawing and measuring).
std::vector<Vec3> sample_path(const TubePath& path, const LraTable& lra, double step_mm);

}  // namespace spiralcool
