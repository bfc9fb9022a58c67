#pragma once
/// \file ring_path.h
/// A contour-parallel channel with lane changes: the axis runs round each loop of the
/// boundary-distance map at m + i·W in turn and changes to the next loop inwards over a short
/// stretch just before it would close. Neighbouring turns are then contours a pitch apart whatever
/// their shapes — which §3's arc-length fractions keep only on contours that are scaled copies of
/// each other — and on a region with one hole, left uncut, the loops run round the hole: from the
/// outer boundary in, over the ridge between the two fronts, and back out to the hole.

#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/surface/spiral.h"

namespace spiralcool {

struct RingPathOptions {
  /// Length of a lane change, in pitches (at most a third of the loop it leaves). Over it the axis
  /// moves a pitch sideways, at most 1.25·W/length across (2·W: 32°). Shorter lane changes lose
  /// less of the length that has a neighbour a pitch away (a lane change has one only where the
  /// next one inwards runs beside it, 0.85·W away at 2·W, 0.92·W at 3·W); on the plate with three
  /// holes 2·W keeps 92 % of each channel within W ± 10 %, 3·W 90 %.
  double lane_change_pitches = 2.0;
  /// A loop is laid along the middle (the ridge, or round the peak) when the map rises more than
  /// this many pitches above the last level: the coverage radius, 0.6·W.
  double cap_pitches = 0.6;
  /// Where the middle is too short for a loop, a spur from the innermost loop into the peak
  /// (covers the peak, but its neighbours are not a pitch away); false: end on the innermost loop.
  bool spur = true;
};

/// Whether the levels m + i·W of a region's map are rings a ring path can run round: at every
/// level one piece of {bdm > level} rising at least W/4 above it, bounded by one loop (a region
/// with one boundary loop) or by two loops round its hole (a region with two). Regions with more
/// boundary loops are never ring-simple.
bool ring_simple(const Mesh& mesh, const std::vector<double>& bdm, const SpiralOptions& options);

/// The ring path of a ring-simple region: inlet on the outermost loop, each loop followed once
/// round and left over a lane change for the next one inwards (on a region with one hole: the
/// outer front's loops inwards, a loop along the ridge where the map rises more than cap_pitches·W
/// above the last level, then the hole front's loops outwards). On a region with one boundary loop
/// the path ends along the middle: a loop just below the peak where the map rises far enough, a
/// lane change into the peak where that loop is short. A loop that is thin (its two sides closer
/// than 0.75·W, a ridge) is followed along one side only, from one tip to the other, and the
/// inlet is placed outwards of that tip, so that the lane changes line up with it. The path stops
/// where it would come within 0.75·W of itself more than 3·W back along it. Every point lies on a
/// mesh face (lane changes are put back onto the surface by closest points).
///
/// Returns an empty result (no turns) for a region that is not ring-simple. Options as spiral();
/// bend_radius_mm, align_turns, opposite_of and face_mask do not apply; start_near chooses the
/// inlet unless a thin loop fixes it. turn_start holds the first point of each loop's stretch.
/// \throw InputError for a non-positive pitch or a field of the wrong size.
SpiralResult ring_path(const Mesh& mesh, const std::vector<double>& bdm,
                       const SpiralOptions& options, const RingPathOptions& ring_options = {});

}  // namespace spiralcool
