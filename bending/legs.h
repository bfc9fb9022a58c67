#pragma once
/// \file legs.h
/// Inlet and outlet legs: each channel's ends carried out of the mould block, so the tube can be
/// connected. A leg leaves the channel's end along the axis' own heading, turns in one arc (no
/// tighter than the bender's radius) towards its exit direction, and runs straight to the block's
/// face: out of the back along ±draw (+draw for the cavity half, −draw for the core) for a
/// spiral, whose outlet sits at the middle of its region; out of the nearest side face for a
/// Fermat channel, whose two ends sit on its region's boundary. Legs are then checked against
/// every other tube, the part and the keep-out zones; a clash is reported with its place, never
/// hidden.

#include <array>
#include <string>
#include <vector>

#include "bending/tube_path.h"
#include "core/check.h"
#include "core/geometry.h"
#include "core/mesh/closest_point.h"
#include "core/mesh/mesh.h"
#include "core/mold/keep_outs.h"

namespace spiralcool {

struct LegOptions {
  double bend_radius_mm = 40;     ///< the legs' bend radius: bend_radius_mm() of the tube options
  std::array<double, 6> block{};  ///< the mould block [xmin, ymin, zmin, xmax, ymax, zmax]
  double step_mm = 1.0;           ///< sampling of the leg's centre line
  double heading_mm = 2.0;        ///< the end's heading: differences over this much axis
  double stub_mm =
      20.0;          ///< straight beyond the block's face, for the fitting ([mold] fitting_length)
  double od_mm = 0;  ///< the tube's outer diameter: a square leg's turns keep their wall inside
};

struct Leg {
  TubePath path;             ///< XYZR from the channel's end (points[0]) out to the tube's tip
  std::vector<Vec3> points;  ///< path sampled every step_mm, the channel's end not repeated
  Vec3 exit = Vec3::Zero();  ///< on the block's face (the tube runs stub_mm on, straight)
  std::string face;          ///< "+x", "-z", …: the face it leaves through
  double turn_deg = 0;       ///< the arc's angle
  double length_mm = 0;
  bool in_block = true;  ///< false: the channel's end itself lies outside the block
  /// Leaves through its last straight, square to a face of the block (the exit direction is the
  /// face's normal), with every turn inside the block: the leg a fitting can take.
  bool square = true;
};

/// Where the tube of one channel runs: its legs around its axis.
struct ChannelRoute {
  std::string id;
  Leg inlet, outlet;
  double trimmed_inlet_mm = 0, trimmed_outlet_mm = 0;  ///< axis dropped at each end for the legs
  std::vector<Vec3> path;  ///< inlet leg (from the block face in), the axis, the outlet leg
};

/// One channel to route: its axis (inlet first), the tube's heading out of each end (zero: from
/// the axis; give the fitted tube's own, so the legs splice on without a kink) and each end's exit
/// directions, in order of preference.
struct RouteInput {
  std::string id;
  std::vector<Vec3> axis;
  Vec3 inlet_heading = Vec3::Zero(), outlet_heading = Vec3::Zero();
  std::vector<Vec3> inlet_directions = {Vec3::UnitZ()}, outlet_directions = {Vec3::UnitZ()};
  int own_axis = -1;  ///< which of the obstacles' axes is its own; −1: its place in the list
};

/// The leg from `end`, heading `heading` (unit, away from the axis), towards `direction` (unit):
/// one arc, then straight to the block's face. With `via` (unit, not zero), it first turns to
/// `via`, runs `via_mm` along it, and only then turns to `direction`.
Leg leg_out(const Vec3& end, const Vec3& heading, const Vec3& direction, const LegOptions& options,
            const Vec3& via = Vec3::Zero(), double via_mm = 0);

/// The fitted tube of an axis with its legs spliced on: the inlet leg's XYZR reversed, the tube's
/// bend vertices, the outlet leg's XYZR. The legs must leave along the tube's first and last
/// straights (RouteInput headings), so that each joins its straight collinearly.
TubePath with_legs(const TubePath& tube, const Leg& inlet, const Leg& outlet);

/// The outward normal of the block's side face (one whose normal is not along draw) nearest p.
Vec3 nearest_side_face(const Vec3& p, const std::array<double, 6>& block, const Vec3& draw);

/// The outward normals of the block's side faces, the nearest to p first.
std::vector<Vec3> side_faces_by_distance(const Vec3& p, const std::array<double, 6>& block,
                                         const Vec3& draw);

/// The outward normal of the block's face most nearly along d: a leg's exit direction, so that it
/// leaves square to a face whatever the draw direction.
Vec3 block_face_normal(const Vec3& d);

struct LegClearanceOptions {
  double tube_od_mm = 12;
  double min_tube_gap_mm = 3;  ///< wall to wall between tubes
  double min_steel_mm = 3;     ///< wall to part
};

/// What legs must keep clear of, besides each other.
struct LegObstacles {
  std::vector<std::vector<Vec3>> axes;  ///< every channel's axis, in the order of the channels
  std::vector<std::string> names;       ///< their channel ids (empty: the routed channels' ids)
  const Mesh* part = nullptr;
  /// A closest-point query built on `part`, shared by the calls (none: each call builds its own).
  const ClosestPointQuery* part_query = nullptr;
  std::vector<KeepOut> zones;
  LegClearanceOptions clearance;
};

/// Legs for every channel. For each end and each of its directions in turn, the one-arc leg, then
/// a leg that first leaves the part along the line from its nearest point (straight `via_mm`,
/// then turns to the direction); the first that keeps clear of every axis, the part and the zones
/// is kept, else the one that comes least close (leg_clashes() then reports it).
/// \throw InputError for an axis of fewer than two points or an end without directions.
std::vector<ChannelRoute> route_legs(const std::vector<RouteInput>& channels,
                                     const LegOptions& options, const LegObstacles& obstacles,
                                     double via_mm = 0);

/// Which legs leg_clashes() measures.
enum class LegEnds { kBoth, kInlet, kOutlet };

/// Every leg's closest approach to the other tubes (centre lines: OD + gap), the part (OD/2 +
/// steel) and each zone (OD/2 + its clearance), where it is below the limit: one failed
/// `leg_clearance` check per leg and obstacle, at its worst place — value the centre line's
/// distance, limit the least allowed, `channel` the leg's, `to` what it comes near and which leg
/// ("channel core-1 (inlet leg)", "part (outlet leg)", "ejector pin 1 (inlet leg)"). The own axis
/// near the leg's root is not an obstacle.
std::vector<Check> leg_clashes(const std::vector<ChannelRoute>& routes,
                               const LegObstacles& obstacles, LegEnds ends = LegEnds::kBoth);

}  // namespace spiralcool
