#pragma once
/// \file rotary_fit.h
/// A channel axis as a rotary-draw bender makes it: a polyline whose every corner is bent on one of
/// the machine's dies (each arc exactly a die's radius), with the clamp die's length of straight
/// between bends and the grip and tail allowances at the ends (tube-bending.md). Spiral turns
/// rarely allow that within a tight tolerance — a curve of radius ρ kept within ε allows chords of
/// about √(8ρε) — so the fit holds the tolerance and reports every straight the clamp cannot hold,
/// with where and by how much, rather than bending the rules.

#include <vector>

#include "bending/arc_fit.h"

namespace spiralcool {

struct RotaryOptions {
  std::vector<double> dies_mm = {36.0};  ///< centre-line radii of the dies on the machine
  double clamp_mm = 36.0;                ///< shortest straight between bends (default 3 × OD)
  double grip_mm = 0, tail_mm = 0;       ///< shortest first and last straights
  double tolerance_mm = 0.5;             ///< centre line within this of the axis
};

/// Fits the axis: vertices where the longest chords within a share of the tolerance meet, each
/// bent on the smallest die (the shortest tangents leave the longest straights); bends whose
/// tangents would overlap are merged. The share is tightened until the exact deviation is within
/// the tolerance. What the machine cannot hold — a straight below the clamp, a first straight
/// below the grip, a last below the tail, a deviation over the tolerance — is for tube_checks()
/// (tube_design.h) to list, place by place.
/// \throw InputError as check_axis(), or for no die, a non-positive die or tolerance.
TubeFit fit_rotary(const std::vector<Vec3>& axis, const RotaryOptions& options);

}  // namespace spiralcool
