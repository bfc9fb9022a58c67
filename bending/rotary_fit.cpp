#include "bending/rotary_fit.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/geometry.h"

namespace spiralcool {

namespace {

/// Indices of the vertices: from each, the farthest point whose chord keeps every point between
/// within `within` (Imai–Iri's greedy: not proven minimal, but within a bend or two of it on
/// convex stretches).
std::vector<size_t> greedy_chords(const std::vector<Vec3>& p, double within) {
  std::vector<size_t> v = {0};
  size_t i = 0;
  while (i + 1 < p.size()) {
    size_t j = i + 1;
    while (j + 1 < p.size()) {
      bool ok = true;
      for (size_t k = i + 1; k <= j && ok; ++k)
        ok = point_segment_distance(p[k], p[i], p[j + 1]) <= within;
      if (!ok) break;
      ++j;
    }
    v.push_back(j);
    i = j;
  }
  return v;
}

/// The polyline filleted at radius r. Of two bends whose tangents overlap on the straight between
/// them, the gentler vertex is dropped; the measured deviation then decides whether that will do.
TubePath filleted_at(std::vector<Vec3> v, double r) {
  for (bool merged = true; merged && v.size() > 2;) {
    merged = false;
    for (size_t k = 0; k + 1 < v.size(); ++k) {
      const double t0 = k > 0 ? r * half_turn_tan(v[k - 1], v[k], v[k + 1]) : 0.0;
      const double t1 = k + 2 < v.size() ? r * half_turn_tan(v[k], v[k + 1], v[k + 2]) : 0.0;
      if (t0 + t1 <= (v[k + 1] - v[k]).norm() - 1e-9) continue;
      size_t drop;
      if (k == 0)
        drop = 1;
      else if (k + 2 == v.size())
        drop = k;
      else
        drop = t0 <= t1 ? k : k + 1;
      v.erase(v.begin() + static_cast<std::ptrdiff_t>(drop));
      merged = true;
      break;
    }
  }
  const std::vector<Vec3> kept = without_straight_vertices(v);
  TubePath p;
  p.points = kept;
  p.clr.assign(kept.size(), 0.0);
  for (size_t i = 1; i + 1 < kept.size(); ++i) p.clr[i] = r;
  return p;
}

/// Points along v[k−1] → tangent point → arc of radius r at x → tangent point → v[k+2]: the tube
/// near a bend, for a local deviation test.
std::vector<Vec3> bend_polyline(const Vec3& a, const Vec3& x, const Vec3& d, double r) {
  const Vec3 u0 = (x - a).normalized(), u1 = (d - x).normalized();
  const double ang = std::acos(std::clamp(u0.dot(u1), -1.0, 1.0));
  const double t = r * std::tan(0.5 * ang);
  std::vector<Vec3> out = {a, x - t * u0};
  const Vec3 n = u0.cross(u1);
  if (n.norm() > 1e-12) {
    const Vec3 centre = out.back() + r * n.normalized().cross(u0);
    const Vec3 from = out.back() - centre;
    const int k = std::max(4, static_cast<int>(std::ceil(r * ang / 1.0)));
    for (int j = 1; j <= k; ++j)
      out.push_back(centre + Eigen::AngleAxisd(ang * j / k, n.normalized()) * from);
  }
  out.push_back(d);
  return out;
}

/// Bends whose straight between them is shorter than the clamp are merged into one at the crossing
/// of the straights outside them, where the die arc there stays within the tolerance of the axis
/// (both ways, locally): on a die-bent axis the spline cuts each die arc into pieces, which the
/// bender makes in one stroke.
std::vector<Vec3> merged_bends(std::vector<Vec3> v, const std::vector<Vec3>& axis, double die,
                               double clamp, double tolerance) {
  auto nearest = [&](const Vec3& q, size_t from) {
    size_t best = from;
    for (size_t i = from; i < axis.size(); ++i)
      if ((axis[i] - q).squaredNorm() < (axis[best] - q).squaredNorm())
        best = i;
      else if ((axis[i] - q).norm() > (axis[best] - q).norm() + 4 * clamp + 100)
        break;  // walked well past it
    return best;
  };
  size_t lo_hint = 0;
  for (size_t k = 1; k + 2 < v.size();) {
    const Vec3 a = v[k - 1], b = v[k], c = v[k + 1], d = v[k + 2];
    const double t0 = die * half_turn_tan(a, b, c), t1 = die * half_turn_tan(b, c, d);
    const Vec3 u0 = (b - a).normalized(), u2 = (d - c).normalized();
    Vec3 x = Vec3::Zero();
    bool merge = (c - b).norm() - t0 - t1 < clamp && crossing_ahead(b, u0, c, u2, x) &&
                 (x - a).norm() > 1e-6 && (d - x).norm() > 1e-6;
    if (merge) {
      // From where the arc before ends to where the arc after begins: those arcs cut their own
      // corners, and the axis follows them there.
      const double ta = k >= 2 ? die * half_turn_tan(v[k - 2], a, x) : 0.0;
      const double td = k + 3 < v.size() ? die * half_turn_tan(x, d, v[k + 3]) : 0.0;
      const Vec3 from = a + std::min(ta, 0.5 * (x - a).norm()) * u0;
      const Vec3 to = d - std::min(td, 0.5 * (d - x).norm()) * u2;
      const std::vector<Vec3> local = bend_polyline(from, x, to, die);
      const size_t i0 = nearest(from, lo_hint), i1 = nearest(to, i0);
      double worst = 0;
      for (size_t i = i0; i <= i1 && worst <= tolerance; ++i)
        worst = std::max(worst, point_polyline_distance(axis[i], local));
      for (size_t j = 0; j < local.size() && worst <= tolerance; ++j) {
        double best = 1e300;
        for (size_t i = i0; i < i1; ++i)
          best = std::min(best, point_segment_distance(local[j], axis[i], axis[i + 1]));
        worst = std::max(worst, best);
      }
      merge = i1 > i0 && worst <= tolerance;
      lo_hint = i0;
    }
    if (!merge) {
      ++k;
      continue;
    }
    v[k] = x;
    v.erase(v.begin() + static_cast<std::ptrdiff_t>(k + 1));
    if (k > 1) --k;  // the merged bend may now merge with the one before
  }
  return v;
}

}  // namespace

TubeFit fit_rotary(const std::vector<Vec3>& axis, const RotaryOptions& o) {
  if (o.dies_mm.empty()) throw InputError("bender: rotary-draw needs at least one die radius");
  for (double d : o.dies_mm)
    if (!(d > 0)) throw InputError("bender: every die radius must be > 0");
  if (!(o.tolerance_mm > 0) || !(o.clamp_mm >= 0) || !(o.grip_mm >= 0) || !(o.tail_mm >= 0))
    throw InputError("bender: tolerance must be > 0, clamp, grip and tail ≥ 0");
  check_axis(axis);
  const double die = *std::min_element(o.dies_mm.begin(), o.dies_mm.end());
  const std::vector<Vec3> smooth = smoothed_axis(axis, o.tolerance_mm);
  // Two sources of vertices, each tightened until the centre line is within the tolerance: the
  // crossings of the free-form arc spline's tangents, bends too close for the clamp merged where
  // the tolerance allows (an axis made of straights and die arcs comes back as itself), and the
  // longest chords of the axis (a curve without straights). Within the tolerance first, then the
  // fewer straights below the clamp.
  auto short_straights = [&](const TubeFit& f) {
    int n = 0;
    for (size_t i = 1; i + 1 < f.lra.rows.size(); ++i) n += f.lra.rows[i].l < o.clamp_mm - 1e-9;
    return n;
  };
  auto better = [&](const TubeFit& a, const TubeFit& b) {
    const bool ia = a.max_deviation_mm <= o.tolerance_mm, ib = b.max_deviation_mm <= o.tolerance_mm;
    if (ia != ib) return ia;
    if (!ia) return a.max_deviation_mm < b.max_deviation_mm;
    const int sa = short_straights(a), sb = short_straights(b);
    if (sa != sb) return sa < sb;
    return a.path.bends() < b.path.bends();
  };
  TubeFit best;
  bool have = false;
  auto consider = [&](TubeFit&& fit) {
    const bool within = fit.max_deviation_mm <= o.tolerance_mm;
    if (!have || better(fit, best)) best = std::move(fit);
    have = true;
    return within;
  };
  const double max_spacing = 2.0 * std::sqrt(8.0 * die * o.tolerance_mm);
  const AxisGauge gauge(axis, o.tolerance_mm);
  for (double share = 0.8; share > 0.1; share *= 0.7) {
    std::vector<Vec3> v =
        merged_bends(arc_spline(smooth, max_spacing, share * o.tolerance_mm, 0).vertices, axis, die,
                     o.clamp_mm, o.tolerance_mm);
    if (consider(gauge.measure(filleted_at(std::move(v), die), share))) break;
  }
  for (double share = 0.8; share > 0.1; share *= 0.7) {
    std::vector<Vec3> v;
    for (size_t i : greedy_chords(smooth, share * o.tolerance_mm)) v.push_back(smooth[i]);
    if (consider(gauge.measure(filleted_at(std::move(v), die), share))) break;
  }
  return best;
}

}  // namespace spiralcool
