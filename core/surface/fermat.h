#pragma once
/// \file fermat.h
/// Fermat (in–out) double spiral on an ω-simple region: two arms at pitch 2·W, the second half a
/// turn behind the first, so that going in and coming out they alternate at spacing W; joined at
/// the centre by an S-turn. Inlet and outlet both lie on the outermost contour, so both tube ends
/// can leave the region at its side — which a plain spiral, ending in the middle, cannot.

#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/surface/spiral.h"
#include "core/surface/winding_spiral.h"

namespace spiralcool {

struct FermatResult {
  std::vector<SurfacePoint> points;  ///< inlet → in-going arm → S-turn → out-going arm → outlet
  std::vector<double> bdm;           ///< BDM at each point (mm)
  int turns = 0;                     ///< full turns of each arm
  size_t s_turn_begin = 0, s_turn_end = 0;  ///< the S-turn is points[s_turn_begin, s_turn_end]
  double s_turn_radius_mm = 0;              ///< tightest radius of the S-turn
  double min_turn_radius_mm = 0;            ///< tightest radius of the arms' turns
  double length_mm = 0;
  double end_value_mm = 0;     ///< BDM of the innermost contour the arms reach
  double area_inside_mm2 = 0;  ///< area inside that contour, crossed only by the S-turn
  int drag_failures = 0;
  bool made() const { return !points.empty(); }
};

/// Fermat double spiral: the in-going arm is the spiral of pitch 2·W from the outermost contour
/// (margin m, default W/2); the out-going arm is the same spiral started, on every contour, half
/// the contour's length away from the first arm's start. Both stop on the same innermost contour,
/// at opposite points, which a Hermite S-curve projected onto the surface joins; while the S-turn
/// is tighter than bend_radius_mm both arms give up their innermost turn. Options are the spiral's;
/// `pitch_mm` is the spacing W between neighbouring arms. \throw as spiral().
FermatResult fermat(const Mesh& mesh, const std::vector<double>& bdm, const SpiralOptions& options);

/// Fermat double spiral from a winding field (winding_spiral.h): the arms are the level sets
/// u − 2W·θ ≡ c and c + W (mod 2W), so they interleave at spacing W by construction and never
/// cross; both start on u = m half a turn apart, end on one contour u = m + 2W·k at opposite
/// points, and are joined by the same S-turn as fermat()'s. Empty when the region holds no full
/// double-pitch turn.
FermatResult winding_fermat(const Mesh& mesh, const std::vector<double>& bdm,
                            const SpiralOptions& options, const WindingFieldOptions& field = {});

}  // namespace spiralcool
