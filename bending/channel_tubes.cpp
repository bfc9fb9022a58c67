#include "bending/channel_tubes.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <memory>
#include <optional>

#include "core/errors.h"
#include "core/geometry.h"
#include "core/mesh/closest_point.h"

namespace spiralcool {

namespace {

/// The axis without `inlet_mm` of its length at the inlet and `outlet_mm` at the outlet.
std::vector<Vec3> trimmed(const std::vector<Vec3>& axis, double inlet_mm, double outlet_mm) {
  const std::vector<double> s = arc_lengths(axis);
  std::vector<Vec3> out;
  for (size_t i = 0; i < axis.size(); ++i)
    if (s[i] >= inlet_mm && s[i] <= s.back() - outlet_mm) out.push_back(axis[i]);
  return out.size() >= 2 ? out : axis;
}

RouteInput route_input(const ChannelTubeInput& c, const std::vector<Vec3>& axis,
                       const TubePath& fitted, const ChannelTubesOptions& o) {
  const auto& p = fitted.points;
  RouteInput in{
      c.id, axis, (p[0] - p[1]).normalized(), (p[p.size() - 1] - p[p.size() - 2]).normalized(),
      {},   {}};
  // Out of the back (a spiral's middle) or the nearest side (a Fermat channel's ends on its
  // boundary) first, then the other of the two, then the farther sides: every leg square to a face.
  const Vec3 back = block_face_normal(c.back);
  for (int e = 0; e < 2; ++e) {
    const std::vector<Vec3> sides =
        side_faces_by_distance(e ? axis.back() : axis.front(), o.legs.block, o.draw);
    std::vector<Vec3>& dirs = e ? in.outlet_directions : in.inlet_directions;
    dirs =
        c.ends_on_boundary ? std::vector<Vec3>{sides[0], back} : std::vector<Vec3>{back, sides[0]};
    dirs.insert(dirs.end(), sides.begin() + 1, sides.end());
  }
  return in;
}

/// Ends shortened for a hooked last bend at most this many times.
constexpr int kMaxHookTrims = 3;

TubeDesign fitted(const ChannelTubeInput& c, const std::vector<Vec3>& axis, const TubeOptions& o) {
  try {
    return design_tube(axis, o);
  } catch (const InputError& e) {
    throw InputError("channel " + c.id + ": " + e.what());
  }
}

}  // namespace

std::vector<ChannelTube> design_channel_tubes(const std::vector<ChannelTubeInput>& channels,
                                              const ChannelTubesOptions& o) {
  LegObstacles ob;
  ob.part = o.part;
  // One query on the part for every leg of every channel (its k-d tree is the costly part).
  std::unique_ptr<ClosestPointQuery> on_part;
  if (o.part && o.part->n_faces() > 0) on_part = std::make_unique<ClosestPointQuery>(*o.part);
  ob.part_query = on_part.get();
  ob.zones = o.zones;
  ob.clearance = o.clearance;
  for (const auto& c : channels) {
    ob.axes.push_back(c.axis);
    ob.names.push_back(c.id);
  }
  const double spacing = o.clearance.tube_od_mm + o.clearance.min_tube_gap_mm;
  const double min_clr = bend_radius_mm(o.tube);
  // One channel fitted and routed against `base` (every axis, the part, the zones, and on a second
  // round the other channels' legs): an end whose leg clashes is shortened and the axis fitted
  // again, until clear or out of tries. `clash` says which ends stayed unclear.
  auto design_one = [&](size_t i, const LegObstacles& base, std::array<bool, 2>& clash) {
    const ChannelTubeInput& c = channels[i];
    auto route = [&](ChannelTube& t) {
      LegObstacles own = base;
      own.axes[i] = t.axis;
      RouteInput in = route_input(c, t.axis, t.tube.fit.path, o);
      in.own_axis = static_cast<int>(i);
      t.route = route_legs({in}, o.legs, own, o.via_mm)[0];
      // Clashes of this channel's legs: leg_clashes() over a set where the others have no legs.
      std::vector<ChannelRoute> all(channels.size());
      for (size_t j = 0; j < channels.size(); ++j) all[j].id = channels[j].id;
      all[i] = t.route;
      std::array<bool, 2> clash = {false, false};
      for (int e = 0; e < 2; ++e)
        for (const Check& k : leg_clashes(all, own, e ? LegEnds::kOutlet : LegEnds::kInlet))
          if (k.channel == c.id) clash[e] = true;
      return clash;
    };
    // The channel shortened by these lengths at its ends, fitted and routed; none if it was to
    // keep passing its tube checks and does not.
    auto attempt = [&](double in_mm, double out_mm, bool keep_passing,
                       std::array<bool, 2>& clash) -> std::optional<ChannelTube> {
      ChannelTube t;
      t.axis = trimmed(c.axis, in_mm, out_mm);
      t.tube = fitted(c, t.axis, o.tube);
      if (keep_passing && !t.tube.pass()) return std::nullopt;
      t.trimmed_inlet_mm = in_mm;
      t.trimmed_outlet_mm = out_mm;
      clash = route(t);
      return t;
    };
    ChannelTube t = *attempt(0.0, 0.0, false, clash);
    // An end whose axis hooks tighter than the bender within its first bend (the place a fairing's
    // cut leaves it) cannot be bent there, nor moved, since the leg starts from it: the stretch
    // up to that bend's far tangent point is dropped, and the legs start behind it.
    for (int k = 0; k < kMaxHookTrims; ++k) {
      const TubePath& p = t.tube.fit.path;
      const size_t bends = p.bends();
      if (bends < 2) break;
      auto hook = [&](size_t b, size_t end) {
        return (p.points[b] - p.points[end]).norm() +
               p.clr[b] * half_turn_tan(p.points[b - 1], p.points[b], p.points[b + 1]);
      };
      const bool at_inlet = p.clr[1] < min_clr, at_outlet = p.clr[bends] < min_clr;
      if (!at_inlet && !at_outlet) break;
      std::array<bool, 2> now;
      const double in_mm = t.trimmed_inlet_mm + (at_inlet ? hook(1, 0) : 0.0);
      const double out_mm = t.trimmed_outlet_mm + (at_outlet ? hook(bends, bends + 1) : 0.0);
      std::optional<ChannelTube> shorter = attempt(in_mm, out_mm, false, now);
      if (!shorter ||
          shorter->tube.fit.path.bends_tighter_than(min_clr) >= p.bends_tighter_than(min_clr))
        break;
      t = std::move(*shorter);
      clash = now;
    }
    const double hook_in = t.trimmed_inlet_mm, hook_out = t.trimmed_outlet_mm;
    for (int k = 1; k <= o.max_trims && (clash[0] || clash[1]); ++k) {
      std::array<bool, 2> now;
      // Shortening must not cost the tube its own checks (a rotary-draw spiral that fails them
      // anyway may still be shortened for its legs).
      std::optional<ChannelTube> shorter =
          attempt(clash[0] ? hook_in + k * spacing : t.trimmed_inlet_mm,
                  clash[1] ? hook_out + k * spacing : t.trimmed_outlet_mm, t.tube.pass(), now);
      if (!shorter) continue;
      t = std::move(*shorter);
      clash = now;
    }
    // An end still not clear kept its shortening for nothing: give it its length back.
    if ((clash[0] && t.trimmed_inlet_mm > hook_in) || (clash[1] && t.trimmed_outlet_mm > hook_out))
      t = *attempt(clash[0] ? hook_in : t.trimmed_inlet_mm,
                   clash[1] ? hook_out : t.trimmed_outlet_mm, false, clash);
    return t;
  };
  // Each channel is fitted and routed against the others' axes alone first, so all side by side,
  // each into its own slot.
  std::vector<ChannelTube> out(channels.size());
  std::vector<std::array<bool, 2>> alone(channels.size());
  std::atomic<size_t> done{0};
  tbb::parallel_for(size_t(0), channels.size(), [&](size_t i) {
    out[i] = design_one(i, ob, alone[i]);
    if (o.progress)
      o.progress("tube " + channels[i].id + " bent (" + std::to_string(++done) + " of " +
                 std::to_string(channels.size()) + ")");
  });
  auto final_routes = [&] {
    std::vector<ChannelRoute> routes;
    for (size_t i = 0; i < out.size(); ++i) {
      routes.push_back(out[i].route);
      ob.axes[i] = out[i].axis;
    }
    return routes;
  };
  // Two channels' ends can lie side by side (a pocket's pass beside the spiral round it), and
  // legs routed alone then run into each other: each channel whose leg clashes only with another
  // one's legs is routed again with the others' legs as obstacles too — the shortest first (a
  // short tube is quick to fit again, and a long one often clears once it has moved), each only
  // while it still clashes.
  {
    std::vector<size_t> order(out.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      return polyline_length(channels[a].axis) < polyline_length(channels[b].axis);
    });
    for (size_t i : order) {
      if (alone[i][0] || alone[i][1]) continue;
      bool clashes_now = false;
      for (const Check& k : leg_clashes(final_routes(), ob))
        clashes_now = clashes_now || k.channel == channels[i].id;
      if (!clashes_now) continue;
      LegObstacles with_legs = ob;
      for (size_t j = 0; j < out.size(); ++j) {
        if (j == i) continue;
        for (const Leg* leg : {&out[j].route.inlet, &out[j].route.outlet}) {
          with_legs.axes.push_back(leg->points);
          with_legs.names.push_back(
              channels[j].id + (leg == &out[j].route.inlet ? " (inlet leg)" : " (outlet leg)"));
        }
      }
      std::array<bool, 2> clash;
      ChannelTube again = design_one(i, with_legs, clash);
      if (!clash[0] && !clash[1]) out[i] = std::move(again);
    }
  }
  // The final legs against each other too, and the checks.
  const std::vector<ChannelRoute> routes = final_routes();
  const std::vector<Check> clashes = leg_clashes(routes, ob);
  for (ChannelTube& t : out) {
    try {
      replace_path(t.tube, with_legs(t.tube.fit.path, t.route.inlet, t.route.outlet), o.tube);
    } catch (const InputError& e) {
      throw InputError("channel " + t.route.id + ": legs: " + e.what());
    }
    int n = 0;
    for (const Check& k : clashes) n += k.channel == t.route.id;
    t.tube.checks.push_back(Check::at_most("leg_clashes", n, 0));
    for (const Check& k : clashes)
      if (k.channel == t.route.id) t.tube.checks.push_back(k);
  }
  return out;
}

}  // namespace spiralcool
