#pragma once
/// \file channel_tubes.h
/// The bending stage of `spiralcool run`, for all channels of a part at once: each axis fitted,
/// its legs routed out of the mould block along the fitted tube's end straights, spliced on, and
/// checked against every tube, the part and the keep-outs. Where an end's legs cannot keep clear —
/// a winding spiral's lane change leaves its own next turn close to its inlet — the axis is
/// shortened at that end, a tube spacing at a time, and fitted again.

#include <functional>
#include <string>
#include <vector>

#include "bending/legs.h"
#include "bending/tube_design.h"

namespace spiralcool {

struct ChannelTubeInput {
  std::string id;
  std::vector<Vec3> axis;         ///< inlet first
  Vec3 back = Vec3::UnitZ();      ///< out of the back face: +draw (cavity) or −draw (core)
  bool ends_on_boundary = false;  ///< a Fermat channel: out of the nearest side face first
};

struct ChannelTubesOptions {
  TubeOptions tube;
  LegOptions legs;
  double via_mm = 0;  ///< straight between a two-turn leg's turns
  Vec3 draw = Vec3::UnitZ();
  const Mesh* part = nullptr;
  std::vector<KeepOut> zones;
  LegClearanceOptions clearance;
  int max_trims = 3;  ///< shortenings tried per end, each OD + min_tube_gap
  /// Told as each channel's tube is done, for a person watching; called from several threads.
  std::function<void(const std::string&)> progress;
};

struct ChannelTube {
  TubeDesign tube;  ///< legs spliced on; its checks include leg_clashes and leg_clearance
  ChannelRoute route;
  std::vector<Vec3> axis;  ///< the axis the tube follows (shortened where it had to be)
  double trimmed_inlet_mm = 0, trimmed_outlet_mm = 0;
};

/// \throw InputError as design_tube(), naming the channel.
std::vector<ChannelTube> design_channel_tubes(const std::vector<ChannelTubeInput>& channels,
                                              const ChannelTubesOptions& options);

}  // namespace spiralcool
