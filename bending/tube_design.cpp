#include "bending/tube_design.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/errors.h"
#include "core/format.h"
#include "core/geometry.h"

namespace spiralcool {

double bend_radius_mm(const TubeOptions& o) {
  if (o.process == BendProcess::kFreeform || o.rotary.dies_mm.empty()) return o.fit.min_clr_mm;
  return *std::min_element(o.rotary.dies_mm.begin(), o.rotary.dies_mm.end());
}

const char* to_string(BendProcess p) {
  return p == BendProcess::kFreeform ? "freeform" : "rotary-draw";
}

TubePath split_large_bends(const TubePath& path, double max_angle_deg) {
  const size_t n = path.points.size();
  if (n < 3 || !(max_angle_deg > 0)) return path;
  const double max_angle = max_angle_deg * M_PI / 180.0;
  TubePath out;
  out.points.push_back(path.points[0]);
  out.clr.push_back(0);
  for (size_t i = 1; i + 1 < n; ++i) {
    const Vec3& p = path.points[i];
    const Vec3 u_in = (p - path.points[i - 1]).normalized();
    const Vec3 u_out = (path.points[i + 1] - p).normalized();
    const double a = std::acos(std::clamp(u_in.dot(u_out), -1.0, 1.0));
    const int k = static_cast<int>(std::ceil(a / max_angle - 1e-12));
    if (k <= 1) {
      out.points.push_back(p);
      out.clr.push_back(path.clr[i]);
      continue;
    }
    // The arc from the first tangent point, centre c, turning from u_in towards n: k equal bends,
    // each vertex where the tangents at its arc's ends meet (r / cos of half its angle from c).
    const double r = path.clr[i];
    const Vec3 n_dir = (u_out - u_out.dot(u_in) * u_in).normalized();
    const Vec3 c = p - r * std::tan(0.5 * a) * u_in + r * n_dir;
    const double part = a / k, reach = r / std::cos(0.5 * part);
    for (int j = 0; j < k; ++j) {
      const double phi = (j + 0.5) * part;
      out.points.push_back(c + reach * (-std::cos(phi) * n_dir + std::sin(phi) * u_in));
      out.clr.push_back(r);
    }
  }
  out.points.push_back(path.points.back());
  out.clr.push_back(0);
  return out;
}

namespace {

/// Numbers in the alternatives' one-line texts: four significant digits.
std::string mm(double v) {
  return short_number(v, 4);
}

}  // namespace

std::vector<Check> tube_checks(const TubeFit& fit, const TubeOptions& o) {
  std::vector<Check> out;
  const bool freeform = o.process == BendProcess::kFreeform;
  const auto& lra = fit.lra;
  const auto& path = fit.path;
  // The fits build radii and straights to the limit itself: rounding must not fail them.
  constexpr double kSlack = 1e-9;
  auto add = [&](std::string name, double value, double limit, bool at_least) {
    out.push_back(at_least ? Check::at_least(std::move(name), value, limit, kSlack)
                           : Check::at_most(std::move(name), value, limit, kSlack));
  };
  auto place = [&](std::string name, double value, double limit, const Vec3& at, size_t bend) {
    Check c = Check::at_least(std::move(name), value, limit);
    c.pass = false;  // only the places that break the limit are listed
    c.at = at;
    c.bend = static_cast<int>(bend);
    out.push_back(c);
  };
  double shortest = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i + 1 < lra.rows.size(); ++i) shortest = std::min(shortest, lra.rows[i].l);
  const double min_clr = freeform ? o.fit.min_clr_mm : 0.0;
  const double clamp = freeform ? o.fit.min_straight_mm : o.rotary.clamp_mm;
  if (freeform) add("tube_min_clr", path.bends() ? lra.min_clr_mm : min_clr, min_clr, true);
  add("tube_min_straight", std::isfinite(shortest) ? shortest : clamp, clamp, true);
  if (!freeform && lra.rows.size() > 1) {
    // In the machine's order: bent from the outlet, the grip is on the path's last straight.
    const bool from_start = o.machine.from_start;
    add("tube_grip", (from_start ? lra.rows.front() : lra.rows.back()).l, o.rotary.grip_mm, true);
    add("tube_tail", (from_start ? lra.rows.back() : lra.rows.front()).l, o.rotary.tail_mm, true);
  }
  add("tube_tolerance", fit.max_deviation_mm, o.tolerance(), false);
  // Every place that breaks a limit, so the shop sees where: a bend at its intersection point, a
  // straight at the middle of its segment. (Rotary-draw arcs are on a die by construction.)
  for (size_t i = 1; i <= path.bends(); ++i)
    if (path.clr[i] < min_clr - kSlack)
      place("tube_min_clr", path.clr[i], min_clr, path.points[i], i);
  for (size_t i = 1; i + 1 < lra.rows.size(); ++i)
    if (lra.rows[i].l < clamp - kSlack)
      place("tube_min_straight", lra.rows[i].l, clamp, 0.5 * (path.points[i] + path.points[i + 1]),
            i + 1);
  return out;
}

namespace {

/// The fit and its checks, without alternatives.
TubeDesign designed(const std::vector<Vec3>& axis, const TubeOptions& o) {
  TubeDesign t;
  t.process = o.process;
  t.fit =
      o.process == BendProcess::kFreeform ? fit_freeform(axis, o.fit) : fit_rotary(axis, o.rotary);
  if (o.max_angle_deg < 180) {
    t.fit.path = split_large_bends(t.fit.path, o.max_angle_deg);
    t.fit.lra = lra_from_path(t.fit.path);
  }
  t.machine = machine_table(t.fit.lra, o.machine);
  t.checks = tube_checks(t.fit, o);
  return t;
}

bool passes(const std::vector<Vec3>& axis, const TubeOptions& o, TubeAlternative& alt) {
  try {
    const TubeDesign d = designed(axis, o);
    alt.bends = d.fit.path.bends();
    alt.max_deviation_mm = d.fit.max_deviation_mm;
    return d.pass();
  } catch (const InputError&) {
    return false;
  }
}

/// Arc length from the inlet of the axis point nearest to q.
double position_along(const std::vector<Vec3>& axis, const std::vector<double>& s, const Vec3& q) {
  size_t best = 0;
  for (size_t i = 1; i < axis.size(); ++i)
    if ((axis[i] - q).squaredNorm() < (axis[best] - q).squaredNorm()) best = i;
  return s[best];
}

/// The nearest changes that make the tube, each verified by its own fit: the smallest tolerance
/// on a ladder; for rotary-draw, dies that would do and the free-form process; and the longest
/// channel from the inlet that the bender can make as configured (its innermost turns dropped).
std::vector<TubeAlternative> alternatives(const std::vector<Vec3>& axis, const TubeDesign& t,
                                          const TubeOptions& o) {
  std::vector<TubeAlternative> out;
  const bool rotary = o.process == BendProcess::kRotaryDraw;
  for (double tol : {1.0, 2.0, 3.0, 5.0, 8.0, 12.0, 20.0}) {
    if (tol <= o.tolerance()) continue;
    TubeOptions q = o;
    q.fit.tolerance_mm = q.rotary.tolerance_mm = tol;
    TubeAlternative a{"tolerance", tol, "tolerance " + mm(tol) + " mm", 0, 0};
    if (passes(axis, q, a)) {
      out.push_back(a);
      break;
    }
  }
  if (rotary) {
    for (double k : {2.0, 2.5, 3.0, 4.0, 5.0}) {
      const double die = k * o.od_mm;
      if (std::find(o.rotary.dies_mm.begin(), o.rotary.dies_mm.end(), die) !=
          o.rotary.dies_mm.end())
        continue;
      TubeOptions q = o;
      q.rotary.dies_mm = {die};
      TubeAlternative a{"die", die, "a die of " + mm(die) + " mm (" + mm(k) + " x OD)", 0, 0};
      if (passes(axis, q, a)) out.push_back(a);
    }
    TubeOptions q = o;
    q.process = BendProcess::kFreeform;
    q.fit.tolerance_mm = o.rotary.tolerance_mm;
    q.fit.min_clr_mm = bend_radius_mm(o);
    TubeAlternative a{"process", 0,
                      "the freeform process, radii from " + mm(q.fit.min_clr_mm) + " mm", 0, 0};
    if (passes(axis, q, a)) out.push_back(a);
  }
  // The first place along the axis that breaks a limit; the channel ended before it.
  const std::vector<double> s = arc_lengths(axis);
  double first = t.fit.max_deviation_mm > o.tolerance() ? s[t.fit.worst_axis_point] : s.back();
  for (const Check& c : t.checks)
    if (!c.pass && c.at) first = std::min(first, position_along(axis, s, *c.at));
  // Bisect for the longest bendable prefix below the first failing place.
  double lo = 0, hi = first;
  TubeAlternative found{"drop_outlet_end", 0, "", 0, 0};
  for (int step = 0; step < 6 && hi > 0.05 * s.back(); ++step) {
    const double keep = step == 0 ? hi : 0.5 * (lo + hi);
    std::vector<Vec3> prefix;
    for (size_t i = 0; i < axis.size() && s[i] <= keep; ++i) prefix.push_back(axis[i]);
    TubeAlternative a = found;
    if (prefix.size() >= 2 && passes(prefix, o, a)) {
      a.value = keep;
      found = a;
      lo = keep;
      if (step == 0) break;
    } else {
      hi = keep;
    }
  }
  if (found.value > 0) {
    found.text = "end the channel " + mm(found.value) + " mm from its inlet (" +
                 mm(100.0 * found.value / s.back()) + " % of the axis): drop the innermost turns";
    out.push_back(found);
  }
  return out;
}

}  // namespace

void replace_path(TubeDesign& t, TubePath path, const TubeOptions& o) {
  const size_t before = t.fit.path.bends();
  t.fit.path = o.max_angle_deg < 180 ? split_large_bends(path, o.max_angle_deg) : std::move(path);
  // The alternatives were fitted to the axis alone: they get the bends the new path added (the
  // legs', the same arcs whichever way the axis is bent), so that each promises the tube made.
  const size_t after = t.fit.path.bends();
  for (TubeAlternative& a : t.alternatives)
    a.bends =
        after >= before ? a.bends + (after - before) : a.bends - std::min(a.bends, before - after);
  t.fit.lra = lra_from_path(t.fit.path);
  t.machine = machine_table(t.fit.lra, o.machine);
  t.checks = tube_checks(t.fit, o);
}

TubeDesign design_tube(const std::vector<Vec3>& axis, const TubeOptions& o) {
  TubeDesign t = designed(axis, o);
  if (!t.pass() && o.alternatives) t.alternatives = alternatives(axis, t, o);
  return t;
}

}  // namespace spiralcool
