#include "bending/legs.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "bending/arc_fit.h"
#include "bending/block_fit.h"
#include "core/errors.h"
#include "core/geometry.h"
#include "core/mesh/closest_point.h"

namespace spiralcool {

namespace {

/// Distance along the ray from p (inside the box) to where it leaves, and the face.
double exit_distance(const Vec3& p, const Vec3& d, const std::array<double, 6>& b,
                     std::string& face) {
  double best = std::numeric_limits<double>::infinity();
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) continue;
    const double bound = d[k] > 0 ? b[k + 3] : b[k];
    const double t = (bound - p[k]) / d[k];
    if (t >= 0 && t < best) {
      best = t;
      face = std::string(d[k] > 0 ? "+" : "-") + names[k];
    }
  }
  return best;
}

bool inside(const Vec3& p, const std::array<double, 6>& b) {
  for (int k = 0; k < 3; ++k)
    if (p[k] < b[k] - 1e-9 || p[k] > b[k + 3] + 1e-9) return false;
  return true;
}

/// Unit heading away from the axis at its start: the one-sided second-order difference over the
/// points about `length` and 2·`length` mm in (exact to O(h²) on a curve, so the leg's arc meets
/// the axis without a kink), reversed.
Vec3 heading_out(const std::vector<Vec3>& axis, double length) {
  if (axis.size() < 3) return (axis[0] - axis[1]).normalized();
  double s = 0;
  size_t i = 1;
  while (i + 2 < axis.size() && s + (axis[i] - axis[i - 1]).norm() < length)
    s += (axis[i] - axis[i - 1]).norm(), ++i;
  size_t j = i + 1;
  double s2 = s + (axis[i] - axis[i - 1]).norm();
  while (j + 1 < axis.size() && s2 < 2.0 * s) s2 += (axis[j] - axis[j - 1]).norm(), ++j;
  // Unequal spacing: the derivative at 0 of the parabola through (0, p0), (a, pi), (b, pj).
  const double a = std::max((axis[i] - axis[0]).norm(), 1e-9), b = (axis[j] - axis[0]).norm();
  if (!(b > a)) return (axis[0] - axis[i]).normalized();
  const Vec3 d =
      (axis[i] - axis[0]) * (b / (a * (b - a))) - (axis[j] - axis[0]) * (a / (b * (b - a)));
  return (-d).normalized();
}

/// Unit direction the axis curves towards at its start (over `length` mm), across its heading;
/// zero on a straight start.
Vec3 curving_towards(const std::vector<Vec3>& axis, double length) {
  double s = 0;
  size_t i = 1;
  while (i + 1 < axis.size() && s < length) s += (axis[i] - axis[i - 1]).norm(), ++i;
  size_t j = i;
  while (j + 1 < axis.size() && s < 2 * length) s += (axis[j] - axis[j - 1]).norm(), ++j;
  if (j == i) return Vec3::Zero();
  const Vec3 t = (axis[j] - axis[0]).normalized();
  Vec3 bend = axis[0] - 2.0 * axis[i] + axis[j];
  bend = -(bend - bend.dot(t) * t);  // towards the inside of the curve
  return bend.norm() > 1e-9 ? Vec3(bend.normalized()) : Vec3::Zero();
}

}  // namespace

Leg leg_out(const Vec3& end, const Vec3& heading, const Vec3& direction, const LegOptions& o,
            const Vec3& via, double via_mm) {
  // Built as XYZR — each arc a vertex where its straights cross — so the tube is exact, then
  // sampled for the clearance checks.
  Leg leg;
  const Vec3 d = direction.normalized();
  Vec3 t = heading.normalized(), at = end;
  leg.path.points = {end};
  leg.path.clr = {0.0};
  auto turn = [&](const Vec3& to) {
    const double angle = std::acos(std::clamp(t.dot(to), -1.0, 1.0));
    if (angle <= 1e-6) return;
    leg.turn_deg += angle * 180.0 / M_PI;
    // A turn near 180° has no crossing point: two halves.
    Vec3 n = t.cross(to);
    if (n.norm() < 1e-6) n = t.unitOrthogonal();
    n.normalize();
    const int pieces = angle > 170.0 * M_PI / 180.0 ? 2 : 1;
    for (int k = 0; k < pieces; ++k) {
      const double a = angle / pieces;
      const Vec3 next = Eigen::AngleAxisd(a, n) * t;
      const double tl = o.bend_radius_mm * std::tan(0.5 * a);
      leg.path.points.push_back(at + tl * t);
      leg.path.clr.push_back(o.bend_radius_mm);
      at = leg.path.points.back() + tl * next;
      t = next;
    }
    t = to.normalized();
  };
  if (via.norm() > 1e-9) {
    turn(via.normalized());
    at += via_mm * t;
  }
  turn(d);
  const Vec3 straight_from = at;
  const double run = inside(at, o.block) ? exit_distance(at, d, o.block, leg.face) : 0.0;
  leg.path.points.push_back(at + (run + o.stub_mm) * d);
  leg.path.clr.push_back(0.0);
  const std::vector<Vec3> line = sample_path(leg.path, lra_from_path(leg.path), o.step_mm);
  leg.points.assign(line.begin() + 1, line.end());
  // Where it leaves the block: the first sample outside (through the face it crosses).
  leg.in_block = inside(end, o.block);
  leg.exit = leg.points.back();
  Vec3 prev = end;
  for (const Vec3& p : leg.points) {
    if (!inside(p, o.block)) {
      const Vec3 step = p - prev;
      const double cross = exit_distance(prev, step.normalized(), o.block, leg.face);
      leg.exit = prev + step.normalized() * std::min(cross, step.norm());
      break;
    }
    leg.length_mm += (p - prev).norm();
    prev = p;
  }
  leg.length_mm += (leg.exit - prev).norm();
  // Square: along a face's normal, the last straight starting inside the block, and no sample of
  // the turns before it outside.
  const std::array<double, 6> wall = wall_box(o.block, o.od_mm);
  leg.square = d.cwiseAbs().maxCoeff() > 1.0 - 1e-9 && inside(straight_from, o.block);
  for (const Vec3& q : leg.points) {
    const Vec3 off = q - straight_from;
    const bool on_straight = off.dot(d) >= -1e-6 && (off - off.dot(d) * d).norm() < 1e-6;
    if (!on_straight && !inside(q, wall)) leg.square = false;
  }
  return leg;
}

TubePath with_legs(const TubePath& tube, const Leg& inlet, const Leg& outlet) {
  TubePath p;
  for (size_t i = inlet.path.points.size(); i-- > 1;) {  // from the tip in, without the root
    p.points.push_back(inlet.path.points[i]);
    p.clr.push_back(inlet.path.clr[i]);
  }
  for (size_t i = 1; i + 1 < tube.points.size(); ++i) {  // the tube's bends
    p.points.push_back(tube.points[i]);
    p.clr.push_back(tube.clr[i]);
  }
  for (size_t i = 1; i < outlet.path.points.size(); ++i) {
    p.points.push_back(outlet.path.points[i]);
    p.clr.push_back(outlet.path.clr[i]);
  }
  p.clr.front() = p.clr.back() = 0.0;
  return p;
}

std::vector<Vec3> side_faces_by_distance(const Vec3& p, const std::array<double, 6>& b,
                                         const Vec3& draw) {
  const Vec3 back = block_face_normal(draw);
  std::vector<std::pair<double, Vec3>> faces;
  for (int k = 0; k < 3; ++k)
    for (int side = 0; side < 2; ++side) {
      Vec3 n = Vec3::Zero();
      n[k] = side ? 1.0 : -1.0;
      if (std::abs(n.dot(back)) > 0.5) continue;  // a back face, not a side
      faces.emplace_back(side ? b[k + 3] - p[k] : p[k] - b[k], n);
    }
  // Stable: equal distances keep the order x, y.
  std::stable_sort(faces.begin(), faces.end(),
                   [](const auto& a, const auto& c) { return a.first < c.first; });
  std::vector<Vec3> out;
  for (const auto& f : faces) out.push_back(f.second);
  return out;
}

Vec3 nearest_side_face(const Vec3& p, const std::array<double, 6>& b, const Vec3& draw) {
  return side_faces_by_distance(p, b, draw).front();
}

Vec3 block_face_normal(const Vec3& d) {
  int k = 0;
  d.cwiseAbs().maxCoeff(&k);
  Vec3 n = Vec3::Zero();
  n[k] = d[k] >= 0 ? 1.0 : -1.0;
  return n;
}

namespace {

/// A leg's clashes with the axes (the own one beyond the leg's root), the part and the zones, or
/// with other legs; `first_only` stops at the first (for choosing among candidates).
void clashes_of(const Leg& leg, size_t own, bool outlet, const LegObstacles& ob,
                const ClosestPointQuery* on_part, const std::string& channel,
                const std::vector<ChannelRoute>* other_legs, const std::vector<std::string>& names,
                std::vector<Check>& out, bool first_only) {
  const LegClearanceOptions& o = ob.clearance;
  const double tube_limit = o.tube_od_mm + o.min_tube_gap_mm;
  const char* end = outlet ? "outlet" : "inlet";
  Eigen::AlignedBox3d leg_box;
  for (const Vec3& p : leg.points) leg_box.extend(p);
  auto report = [&](const std::string& what, const Vec3& at, double d, double limit) {
    if (d < limit - 1e-9) {
      Check c = Check::at_least("leg_clearance", d, limit);
      c.pass = false;  // only what comes too close is listed
      out.push_back(c.on(channel).near(at, what + " (" + end + " leg)"));
    }
    return first_only && !out.empty();
  };
  for (size_t cj = 0; cj < ob.axes.size(); ++cj) {
    const std::vector<Vec3>& axis = ob.axes[cj];
    const std::vector<double> s = arc_lengths(axis);
    const double root = outlet ? s.back() : 0.0;
    double worst = std::numeric_limits<double>::infinity();
    Vec3 at = Vec3::Zero();
    // Only distances below the limit matter: runs of the axis whose box stays that far from the
    // leg's box are skipped whole (the legs are short, the axes long).
    constexpr size_t kRun = 32;
    for (size_t r0 = 0; r0 + 1 < axis.size(); r0 += kRun) {
      const size_t r1 = std::min(axis.size() - 1, r0 + kRun);
      Eigen::AlignedBox3d box;
      for (size_t i = r0; i <= r1; ++i) box.extend(axis[i]);
      if (!leg_box.isEmpty() && box.exteriorDistance(leg_box) >= tube_limit) continue;
      for (const Vec3& p : leg.points) {
        if (box.exteriorDistance(p) >= tube_limit) continue;
        for (size_t i = r0; i < r1; ++i) {
          // Near the root the axis is the tube the leg continues, not an obstacle.
          if (cj == own &&
              std::min(std::abs(s[i] - root), std::abs(s[i + 1] - root)) < 2.0 * tube_limit)
            continue;
          const double d = point_segment_distance(p, axis[i], axis[i + 1]);
          if (d < worst) worst = d, at = p;
        }
      }
    }
    // Obstacles past the routes' own axes (other legs given as axes) have no legs of their own.
    if (other_legs && cj < other_legs->size()) {
      for (int f = 0; f < 2; ++f) {
        if (cj == own && f == static_cast<int>(outlet)) continue;
        const Leg& other = f == 0 ? (*other_legs)[cj].inlet : (*other_legs)[cj].outlet;
        for (const Vec3& p : leg.points)
          for (size_t i = 0; i + 1 < other.points.size(); ++i) {
            const double d = point_segment_distance(p, other.points[i], other.points[i + 1]);
            if (d < worst) worst = d, at = p;
          }
      }
    }
    if (report("channel " + names[cj], at, worst, tube_limit)) return;
  }
  if (on_part) {
    // Only what comes nearer than the limit is reported: the query looks no farther.
    const double limit = 0.5 * o.tube_od_mm + o.min_steel_mm;
    double worst = std::numeric_limits<double>::infinity();
    Vec3 at = Vec3::Zero();
    for (const Vec3& p : leg.points) {
      const double d = on_part->distance_below(p, limit);
      if (d < worst) worst = d, at = p;
    }
    if (report("part", at, worst, limit)) return;
  }
  for (const KeepOut& z : ob.zones) {
    double worst = std::numeric_limits<double>::infinity();
    Vec3 at = Vec3::Zero();
    for (const Vec3& p : leg.points) {
      const double d = distance_to_keep_out(z, p);
      if (d < worst) worst = d, at = p;
    }
    if (report(z.name, at, worst, 0.5 * o.tube_od_mm + z.clearance_mm)) return;
  }
}

/// The obstacles' closest-point query on the part: theirs, or one built here.
const ClosestPointQuery* part_query(const LegObstacles& ob,
                                    std::unique_ptr<ClosestPointQuery>& built) {
  if (ob.part_query) return ob.part_query;
  if (ob.part && ob.part->n_faces() > 0) built = std::make_unique<ClosestPointQuery>(*ob.part);
  return built.get();
}

}  // namespace

std::vector<ChannelRoute> route_legs(const std::vector<RouteInput>& channels, const LegOptions& o,
                                     const LegObstacles& ob, double via_mm) {
  std::unique_ptr<ClosestPointQuery> own_query;
  const ClosestPointQuery* on_part = part_query(ob, own_query);
  std::vector<std::string> names = ob.names;
  if (names.empty())
    for (const RouteInput& c : channels) names.push_back(c.id);
  if (names.size() < ob.axes.size()) names.resize(ob.axes.size(), "?");
  std::vector<ChannelRoute> out;
  for (size_t ci = 0; ci < channels.size(); ++ci) {
    const RouteInput& c = channels[ci];
    if (c.axis.size() < 2) throw InputError("channel " + c.id + ": an axis needs two points");
    if (c.inlet_directions.empty() || c.outlet_directions.empty())
      throw InputError("channel " + c.id + ": no exit direction for a leg");
    ChannelRoute r;
    r.id = c.id;
    const std::vector<Vec3> reversed(c.axis.rbegin(), c.axis.rend());
    for (int e = 0; e < 2; ++e) {
      const bool outlet = e == 1;
      const Vec3 end = outlet ? c.axis.back() : c.axis.front();
      const Vec3 given = outlet ? c.outlet_heading : c.inlet_heading;
      const Vec3 heading = given.norm() > 1e-9
                               ? Vec3(given.normalized())
                               : heading_out(outlet ? reversed : c.axis, o.heading_mm);
      // Away from the part: from its nearest point through the channel's end.
      Vec3 away = Vec3::Zero();
      if (on_part) {
        const auto hit = on_part->closest(end);
        if (hit.distance > 1e-9) away = (end - hit.point) / hit.distance;
      }
      // Ways to leave: straight into the exit direction; first away from the part; first on
      // round with the axis' own curl (into the middle of a spiral's last turn); first against it
      // (out over the boundary of its first).
      const Vec3 curl = curving_towards(outlet ? reversed : c.axis, 10.0);
      const Vec3 vias[4] = {Vec3::Zero(), away, curl, -curl};
      // Legs ranked by: starting inside the block; keeping clear of the tubes, the part and the
      // zones (else the one that comes least close); then leaving square to a face for its
      // fitting. A clash is a tube that cannot be built; a leg off square still can, with an
      // elbow at the face, so a clear one off square beats a square one that clashes.
      Leg chosen;
      bool have = false, clear = false;
      std::array<double, 3> best{};
      for (const Vec3& dir : outlet ? c.outlet_directions : c.inlet_directions) {
        // Each way out with the shortest straight between its turns, then one a radius longer
        // (farther from the turns it rises over).
        for (int variant = 0; variant < 7 && !clear; ++variant) {
          const int via = (variant + 1) / 2;
          if (via > 0 && vias[via].norm() == 0) continue;
          const double run = via_mm + (variant > 0 && variant % 2 == 0 ? o.bend_radius_mm : 0.0);
          const Leg leg = leg_out(end, heading, dir, o, vias[via], run);
          std::vector<Check> found;
          const size_t own = c.own_axis >= 0 ? static_cast<size_t>(c.own_axis) : ci;
          clashes_of(leg, own, outlet, ob, on_part, c.id, nullptr, names, found, false);
          double margin = 0.0;
          for (const Check& k : found) margin = std::min(margin, k.value - k.limit);
          const std::array<double, 3> rank = {leg.in_block ? 0.0 : -1.0, margin,
                                              leg.square ? 0.0 : -1.0};
          clear = leg.in_block && margin >= 0 && leg.square;
          if (!have || rank > best) chosen = leg, best = rank;
          have = true;
        }
        if (clear) break;
      }
      (outlet ? r.outlet : r.inlet) = chosen;
    }
    r.path.assign(r.inlet.points.rbegin(), r.inlet.points.rend());
    r.path.insert(r.path.end(), c.axis.begin(), c.axis.end());
    r.path.insert(r.path.end(), r.outlet.points.begin(), r.outlet.points.end());
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<Check> leg_clashes(const std::vector<ChannelRoute>& routes, const LegObstacles& ob,
                               LegEnds ends) {
  std::unique_ptr<ClosestPointQuery> own_query;
  const ClosestPointQuery* on_part = part_query(ob, own_query);
  std::vector<std::string> names;
  for (const ChannelRoute& r : routes) names.push_back(r.id);
  // Obstacles past the routes (other legs given as axes) are named by the obstacles.
  for (size_t j = names.size(); j < ob.axes.size(); ++j)
    names.push_back(j < ob.names.size() ? ob.names[j] : "?");
  std::vector<Check> out;
  for (size_t ci = 0; ci < routes.size(); ++ci)
    for (int e = 0; e < 2; ++e)
      if (ends == LegEnds::kBoth || (e == 1) == (ends == LegEnds::kOutlet))
        clashes_of(e == 0 ? routes[ci].inlet : routes[ci].outlet, ci, e == 1, ob, on_part,
                   routes[ci].id, &routes, names, out, false);
  return out;
}

}  // namespace spiralcool
