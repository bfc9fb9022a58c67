#include "bending/tube_design.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/errors.h"
#include "core/geometry.h"

namespace spiralcool {

double bend_radius_mm(const TubeOptions& o) {
  if (o.process == BendProcess::kFreeform || o.rotary.dies_mm.empty()) return o.fit.min_clr_mm;
  return *std::min_element(o.rotary.dies_mm.begin(), o.rotary.dies_mm.end());
}

const char* to_string(BendProcess p) {
  return p == BendProcess::kFreeform ? "freeform" : "rotary-draw";
}

namespace {

std::string mm(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

/// The checks of a fitted tube, from its path and LRA table (and the fit's measured deviation):
/// the limits as a whole, then every place that breaks one.
std::vector<TubeCheck> checks_of(const TubeFit& fit, const TubeOptions& o) {
  std::vector<TubeCheck> out;
  const bool freeform = o.process == BendProcess::kFreeform;
  const auto& lra = fit.lra;
  const auto& path = fit.path;
  auto add = [&](std::string name, double value, double limit, bool at_least) {
    out.push_back({std::move(name), value, limit, at_least ? ">=" : "<=",
                   at_least ? value >= limit - 1e-9 : value <= limit + 1e-9});
  };
  auto place = [&](std::string name, double value, double limit, const Vec3& at, size_t bend) {
    TubeCheck c{std::move(name), value, limit, ">=", false, true, at, static_cast<int>(bend)};
    out.push_back(c);
  };
  double shortest = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i + 1 < lra.rows.size(); ++i) shortest = std::min(shortest, lra.rows[i].l);
  const double min_clr = freeform ? o.fit.min_clr_mm : 0.0;
  const double clamp = freeform ? o.fit.min_straight_mm : o.rotary.clamp_mm;
  if (freeform) add("tube_min_clr", path.bends() ? lra.min_clr_mm : min_clr, min_clr, true);
  add("tube_min_straight", std::isfinite(shortest) ? shortest : clamp, clamp, true);
  if (!freeform && lra.rows.size() > 1) {
    add("tube_grip", lra.rows.front().l, o.rotary.grip_mm, true);
    add("tube_tail", lra.rows.back().l, o.rotary.tail_mm, true);
  }
  add("tube_tolerance", fit.max_deviation_mm, o.tolerance(), false);
  // Every place that breaks a limit, so the shop sees where: a bend at its intersection point, a
  // straight at the middle of its segment. (Rotary-draw arcs are on a die by construction.)
  for (size_t i = 1; i <= path.bends(); ++i)
    if (path.clr[i] < min_clr - 1e-9)
      place("tube_min_clr", path.clr[i], min_clr, path.points[i], i);
  for (size_t i = 1; i + 1 < lra.rows.size(); ++i)
    if (lra.rows[i].l < clamp - 1e-9)
      place("tube_min_straight", lra.rows[i].l, clamp, 0.5 * (path.points[i] + path.points[i + 1]),
            i + 1);
  return out;
}

/// The fit and its checks, without alternatives.
TubeDesign designed(const std::vector<Vec3>& axis, const TubeOptions& o) {
  TubeDesign t;
  t.process = o.process;
  t.fit =
      o.process == BendProcess::kFreeform ? fit_freeform(axis, o.fit) : fit_rotary(axis, o.rotary);
  t.machine = machine_table(t.fit.lra, o.machine);
  t.checks = checks_of(t.fit, o);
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
    q.fit.min_clr_mm = *std::min_element(o.rotary.dies_mm.begin(), o.rotary.dies_mm.end());
    TubeAlternative a{"process", 0,
                      "the freeform process, radii from " + mm(q.fit.min_clr_mm) + " mm", 0, 0};
    if (passes(axis, q, a)) out.push_back(a);
  }
  // The first place along the axis that breaks a limit; the channel ended before it.
  const std::vector<double> s = arc_lengths(axis);
  double first = t.fit.max_deviation_mm > o.tolerance() ? s[t.fit.worst_axis_point] : s.back();
  for (const TubeCheck& c : t.checks)
    if (!c.pass && c.has_at) first = std::min(first, position_along(axis, s, c.at));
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
  t.fit.path = std::move(path);
  t.fit.lra = lra_from_path(t.fit.path);
  t.machine = machine_table(t.fit.lra, o.machine);
  t.checks = checks_of(t.fit, o);
}

TubeDesign design_tube(const std::vector<Vec3>& axis, const TubeOptions& o) {
  TubeDesign t = designed(axis, o);
  if (!t.pass() && o.alternatives) t.alternatives = alternatives(axis, t, o);
  return t;
}

}  // namespace spiralcool
