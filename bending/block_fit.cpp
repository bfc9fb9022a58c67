#include "bending/block_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bending/arc_fit.h"
#include "core/format.h"

namespace spiralcool {

namespace {

/// How far p lies outside the block (0 inside), and beyond which face.
double outside_by(const Vec3& p, const std::array<double, 6>& b, std::string* face = nullptr) {
  double worst = 0;
  const char* axes = "xyz";
  for (int k = 0; k < 3; ++k) {
    const double below = b[k] - p[k], above = p[k] - b[k + 3];
    if (below > worst) {
      worst = below;
      if (face) *face = std::string("-") + axes[k];
    }
    if (above > worst) {
      worst = above;
      if (face) *face = std::string("+") + axes[k];
    }
  }
  return worst;
}

TubePath reversed(const TubePath& p) {
  return {std::vector<Vec3>(p.points.rbegin(), p.points.rend()),
          std::vector<double>(p.clr.rbegin(), p.clr.rend())};
}

std::vector<double> lengths_along(const std::vector<Vec3>& s) {
  std::vector<double> u(s.size(), 0.0);
  for (size_t i = 1; i < s.size(); ++i) u[i] = u[i - 1] + (s[i] - s[i - 1]).norm();
  return u;
}

}  // namespace

std::array<double, 6> wall_box(const std::array<double, 6>& block, double od_mm) {
  std::array<double, 6> b = block;
  for (int k = 0; k < 3; ++k) {
    b[k] += 0.5 * od_mm;
    b[k + 3] -= 0.5 * od_mm;
  }
  return b;
}

TubeEndFit tube_end_fit(const TubePath& path, bool outlet, const BlockFitOptions& o) {
  // The end to measure is the path's end.
  const TubePath q = outlet ? path : reversed(path);
  const LraTable lra = lra_from_path(q);
  const std::vector<Vec3> s = sample_path(q, lra, o.sample_mm);
  const std::vector<double> u = lengths_along(s);
  TubeEndFit f;
  const size_t n = q.bends();
  const Vec3 end = q.points.back(), corner = q.points[n];
  const double tangent = n ? q.clr[n] * half_turn_tan(q.points[n - 1], corner, end) : 0.0;
  const double straight_from = u.back() - ((end - corner).norm() - tangent);
  if (outside_by(end, o.block) <= 0) {  // ends inside the block: no fitting outside
    f.exit = end;
    return f;
  }
  size_t k = s.size() - 1;
  while (k > 0 && outside_by(s[k - 1], o.block) > 0) --k;
  if (k == 0) {  // the whole tube outside
    f.face = "?";
    f.exit = s.front();
    f.bent_outside_mm = straight_from;
    return f;
  }
  // The crossing on the segment s[k−1] → s[k]: by bisection on its outside distance.
  double lo = 0, hi = 1;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (outside_by(s[k - 1] + mid * (s[k] - s[k - 1]), o.block) > 0 ? hi : lo) = mid;
  }
  f.exit = s[k - 1] + hi * (s[k] - s[k - 1]);
  outside_by(s[k], o.block, &f.face);
  Vec3 normal = Vec3::Zero();
  normal[f.face[1] - 'x'] = f.face[0] == '+' ? 1.0 : -1.0;
  const Vec3 heading = (s[k] - s[k - 1]).normalized();
  f.off_square_deg = std::acos(std::clamp(heading.dot(normal), -1.0, 1.0)) * 180.0 / M_PI;
  const double exit_at = u[k - 1] + hi * (u[k] - u[k - 1]);
  f.in_bend = exit_at < straight_from - 1e-6;
  // Bent outside: tube before the end straight but past the last place inside the block (the
  // other end's stretch outside is not this end's).
  size_t from = 0;
  for (size_t i = 0; i < s.size() && u[i] < straight_from; ++i)
    if (outside_by(s[i], o.block) <= 0) from = i;
  const std::array<double, 6> wall = wall_box(o.block, o.od_mm);
  for (size_t i = from + 1; i < s.size(); ++i)
    if (0.5 * (u[i - 1] + u[i]) < straight_from && outside_by(0.5 * (s[i - 1] + s[i]), wall) > 0)
      f.bent_outside_mm += u[i] - u[i - 1];
  f.straight_out_mm = f.in_bend ? 0.0 : (end - f.exit).norm();
  f.ok = !f.in_bend && f.off_square_deg <= o.square_deg && f.bent_outside_mm <= 1e-6 &&
         f.straight_out_mm >= o.fitting_length_mm - 1e-6;
  return f;
}

std::vector<Check> block_fit_checks(const std::string& channel, const TubePath& path,
                                    const BlockFitOptions& o) {
  std::vector<Check> out;
  for (int e = 0; e < 2; ++e) {
    const TubeEndFit f = tube_end_fit(path, e == 1, o);
    std::string what =
        f.face.empty() ? "no face: the end stays inside the block" : "the " + f.face + " face";
    if (!f.face.empty()) {
      if (f.off_square_deg > o.square_deg)
        what += ", " + short_number(f.off_square_deg, 3) + "° off square";
      if (f.in_bend) what += ", in a bend";
      if (f.bent_outside_mm > 1e-6)
        what += ", " + short_number(f.bent_outside_mm, 3) + " mm bent outside the block";
    }
    Check c = Check::at_least(e ? "outlet_fitting" : "inlet_fitting",
                              f.ok ? f.straight_out_mm : 0.0, o.fitting_length_mm, 1e-6);
    c.pass = f.ok;
    out.push_back(c.on(channel).near(f.exit, what));
  }
  // Between where the centre line enters the block and where it leaves it, the wall inside,
  // but for OD/2 at each crossing, where the wall crosses the face with it.
  const std::vector<Vec3> s = sample_path(path, lra_from_path(path), o.sample_mm);
  const std::vector<double> u = lengths_along(s);
  size_t first = 0, last = s.size();
  while (first < s.size() && outside_by(s[first], o.block) > 0) ++first;
  while (last > first && outside_by(s[last - 1], o.block) > 0) --last;
  const double from = first < s.size() ? u[first] + 0.5 * o.od_mm : u.back();
  const double to = last > first ? u[last - 1] - 0.5 * o.od_mm : 0.0;
  const std::array<double, 6> wall = wall_box(o.block, o.od_mm);
  double worst = 0;
  Vec3 at = s.front();
  std::string face;
  for (size_t i = 0; i < s.size(); ++i) {
    if (u[i] < from - 1e-9 || u[i] > to + 1e-9) continue;
    std::string f;
    const double d = outside_by(s[i], wall, &f);
    if (d > worst) worst = d, at = s[i], face = f;
  }
  if (first == s.size()) {  // never in the block: how near it comes
    worst = std::numeric_limits<double>::infinity();
    for (const Vec3& p : s) {
      std::string f;
      const double d = outside_by(p, o.block, &f);
      if (d < worst) worst = d, at = p, face = f;
    }
  }
  Check c = Check::at_most("tube_in_block", worst, 0.0, 1e-6);
  c.on(channel);
  // A place only where some of it lies outside.
  if (worst > 0)
    c.near(at, "beyond the " + face + " face");
  else
    c.to = "the block";
  out.push_back(c);
  return out;
}

}  // namespace spiralcool
