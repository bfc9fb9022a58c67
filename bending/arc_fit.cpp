#include "bending/arc_fit.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/geometry.h"

namespace spiralcool {

namespace {

// The fit's own numbers.
/// An arc of the spline is accepted only this much above min_clr: the room fillet_lengths() needs
/// to shrink neighbouring arcs whose tangents overlap without going below min_clr.
constexpr double kArcRadiusMargin = 1.04;
/// A spline interval that misses is shortened by this factor and tried again.
constexpr double kIntervalShrink = 0.75;
/// The shortest interval between tangent points (mm): below it the axis' own kinks would set arcs.
constexpr double kMinTangentSpacingMm = 2.0;
/// Tangents at the spline's points are chords over ± this much axis (mm).
constexpr double kTangentChordMm = 4.0;
/// The fits follow the axis averaged over ± this much of its length (mm)…
constexpr double kSmoothingWindowMm = 6.0;
/// …no point moved by more than the tolerance over this.
constexpr double kSmoothingShiftDivisor = 3.0;
/// The deviation is measured on the centre line sampled at this share of the tolerance (a chord
/// of 0.1·tolerance sags by far less than the tolerance).
constexpr double kDeviationSampleShare = 0.1;
/// Cells of the segment grids, in tolerances: distances up to this are exact.
constexpr double kGridCellTolerances = 4.0;
/// The share of the tolerance each spline interval may use, from the first try down to the last,
/// tightened by this factor each time.
constexpr double kFirstShare = 0.8, kLastShare = 0.15, kShareStep = 0.7;
/// Douglas–Peucker chord tolerances tried, each this factor tighter.
constexpr int kChordAttempts = 8;
constexpr double kChordStep = 0.7;
/// Consecutive axis points closer than this (mm) are duplicates.
constexpr double kDuplicateMm = 1e-6;
/// Consecutive axis segments turning by more than this (degrees) reverse the axis.
constexpr double kReversalDeg = 179.0;

}  // namespace

bool crossing_ahead(const Vec3& q0, const Vec3& t0, const Vec3& q1, const Vec3& t1, Vec3& x) {
  const Vec3 w = q0 - q1;
  const double b = t0.dot(t1), d = t0.dot(w), e = t1.dot(w);
  const double den = 1.0 - b * b;
  if (den < 1e-10) return false;
  const double alpha = (b * e - d) / den, beta = (e - b * d) / den;
  if (alpha <= 0 || beta >= 0) return false;
  x = 0.5 * (q0 + alpha * t0 + q1 + beta * t1);
  return true;
}

namespace {

/// Douglas–Peucker: indices of the vertices kept so that every dropped point lies within tol of the
/// chord that replaces it.
std::vector<size_t> simplify(const std::vector<Vec3>& p, double tol) {
  std::vector<char> keep(p.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<size_t, size_t>> stack = {{0, p.size() - 1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    double worst = 0;
    size_t at = a;
    for (size_t i = a + 1; i < b; ++i) {
      const double d = point_segment_distance(p[i], p[a], p[b]);
      if (d > worst) {
        worst = d;
        at = i;
      }
    }
    if (worst > tol) {
      keep[at] = 1;
      stack.push_back({a, at});
      stack.push_back({at, b});
    }
  }
  std::vector<size_t> out;
  for (size_t i = 0; i < p.size(); ++i)
    if (keep[i]) out.push_back(i);
  return out;
}

/// The polyline averaged over ±window mm of arc length (ends fixed), each point moved at most
/// max_shift from where it was.
std::vector<Vec3> smoothed_within(const std::vector<Vec3>& p, double window, double max_shift) {
  const size_t n = p.size();
  const std::vector<double> s = arc_lengths(p);
  std::vector<Vec3> out = p;
  size_t lo = 0, hi = 0;
  Vec3 sum = Vec3::Zero();
  double weight = 0;
  // Length-weighted mean of the points within the window (each point stands for its half segments).
  std::vector<double> w(n, 0.0);
  for (size_t i = 0; i < n; ++i)
    w[i] = 0.5 * ((i > 0 ? s[i] - s[i - 1] : 0.0) + (i + 1 < n ? s[i + 1] - s[i] : 0.0));
  for (size_t i = 1; i + 1 < n; ++i) {
    const double half = std::min({window, s[i], s.back() - s[i]});  // symmetric near the ends
    while (hi < n && s[hi] <= s[i] + half) {
      sum += w[hi] * p[hi];
      weight += w[hi];
      ++hi;
    }
    while (lo < hi && s[lo] < s[i] - half) {
      sum -= w[lo] * p[lo];
      weight -= w[lo];
      ++lo;
    }
    if (!(weight > 0)) continue;
    Vec3 q = sum / weight;
    const Vec3 d = q - p[i];
    if (d.norm() > max_shift) q = p[i] + d * (max_shift / d.norm());
    out[i] = q;
  }
  return out;
}

/// Segments of a polyline in a uniform grid, for distances below a bound.
class SegmentGrid {
 public:
  SegmentGrid(const std::vector<Vec3>& p, double cell) : p_(p), grid_(cell) {
    for (size_t i = 0; i + 1 < p.size(); ++i)
      grid_.insert_box(p[i].cwiseMin(p[i + 1]), p[i].cwiseMax(p[i + 1]), i);
  }
  /// Distance to the polyline, exact when below one cell, else at least one cell.
  double distance(const Vec3& q) const {
    double best = std::numeric_limits<double>::infinity();
    grid_.visit_near(q, [&](const std::vector<size_t>& segments) {
      for (size_t i : segments) best = std::min(best, point_segment_distance(q, p_[i], p_[i + 1]));
      return false;
    });
    return std::min(best, grid_.cell_mm());
  }

 private:
  const std::vector<Vec3>& p_;
  CellGrid grid_;
};

/// Fillets vertices with given tangent lengths. Where two neighbouring arcs would leave less than
/// min_straight of the straight between them, their tangent lengths are cut — first from what each
/// has above the length of a min_clr arc, so that no radius falls below min_clr while there is
/// another way, and only then proportionally.
TubePath fillet_lengths(const std::vector<Vec3>& v, std::vector<double> t, double min_straight,
                        double min_clr) {
  TubePath p;
  p.points = v;
  p.clr.assign(v.size(), 0.0);
  const size_t n = v.size();
  std::vector<double> half_tan(n, 0.0), floor(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    half_tan[i] = half_turn_tan(v[i - 1], v[i], v[i + 1]);
    floor[i] = std::min(t[i], min_clr * half_tan[i]);
  }
  // One pass from the inlet: cutting t[k + 1] for segment k only helps segment k + 1.
  for (size_t k = 0; k + 1 < n; ++k) {
    const double room = std::max(0.0, (v[k + 1] - v[k]).norm() - min_straight);
    const double excess = t[k] + t[k + 1] - room;
    if (excess <= 0) continue;
    const double s0 = std::max(0.0, t[k] - floor[k]), s1 = std::max(0.0, t[k + 1] - floor[k + 1]);
    if (s0 + s1 >= excess) {
      t[k] -= excess * s0 / (s0 + s1);
      t[k + 1] -= excess * s1 / (s0 + s1);
      continue;
    }
    t[k] = std::min(t[k], floor[k]);
    t[k + 1] = std::min(t[k + 1], floor[k + 1]);
    const double f = t[k] + t[k + 1] > 0 ? room / (t[k] + t[k + 1]) : 0.0;
    t[k] *= f;
    t[k + 1] *= f;
  }
  for (size_t i = 1; i + 1 < n; ++i)
    p.clr[i] = std::max(1e-3, half_tan[i] > 1e-12 ? t[i] / half_tan[i] : 0.0);
  return p;
}

/// Fillets every interior vertex with the arc of the circle through it and its two neighbours —
/// the curve's own radius there, when the vertices lie on a smooth curve — cut as
/// fillet_lengths() cuts them.
TubePath fillet(const std::vector<Vec3>& v, double min_straight, double min_clr) {
  std::vector<double> t(v.size(), 0.0);
  for (size_t i = 1; i + 1 < v.size(); ++i) {
    const Vec3 e0 = v[i] - v[i - 1], e1 = v[i + 1] - v[i];
    const double a = std::acos(std::clamp(e0.normalized().dot(e1.normalized()), -1.0, 1.0));
    t[i] = circumradius(v[i - 1], v[i], v[i + 1]) * std::tan(0.5 * a);
  }
  return fillet_lengths(v, std::move(t), min_straight, min_clr);
}

/// A path with its bend `bend` made bendable at min_clr where arcs crowd each other: the arc is
/// widened to min_clr, and where two neighbours then leave no room between them (less than
/// min_straight), the two become one vertex where their outer tangent lines cross — one wider arc
/// turning through both angles instead of two arcs cut below the radius. Pairs that turn opposite
/// ways (an S-bend, whose outer lines cross behind) and the path's ends stay; a bend crowding an
/// end is dropped.
TubePath widened_to_min_clr(const TubePath& path, size_t bend, double min_straight,
                            double min_clr) {
  std::vector<Vec3> v = path.points;
  auto half_tan = [&](size_t i) { return half_turn_tan(v[i - 1], v[i], v[i + 1]); };
  // Each vertex's radius (the ends have none); its tangent length follows from its angle, which
  // changes when a neighbour moves.
  std::vector<double> radius(v.size(), 0.0);
  for (size_t i = 1; i + 1 < v.size(); ++i) radius[i] = path.clr[i];
  radius[bend] = std::max(radius[bend], min_clr);
  auto tangent = [&](size_t i) { return radius[i] > 0 ? radius[i] * half_tan(i) : 0.0; };
  // A bend crowding an end of the path (whose place the legs start from) cannot move it: it goes,
  // and the straight before it runs on to the end.
  const size_t last = v.size() - 1;
  if (last >= 2 && (bend == 1 || bend + 1 == last)) {
    const size_t end = bend == 1 ? 0 : last;
    const double room = (v[bend] - v[end]).norm() - min_straight + 1e-9;
    if (tangent(bend) > room) {
      v.erase(v.begin() + static_cast<long>(bend));
      radius.erase(radius.begin() + static_cast<long>(bend));
    }
  }
  for (size_t k = 1; k + 2 < v.size();) {
    // A pair cut to fit exactly by fillet_lengths() still fits, rounding aside.
    const double room = (v[k + 1] - v[k]).norm() - min_straight + 1e-9;
    Vec3 x;
    // Only a pair with no room even at min_clr each is merged: otherwise fillet_lengths() takes
    // what the wider of the two has above min_clr.
    if (min_clr * (half_tan(k) + half_tan(k + 1)) <= room ||
        !crossing_ahead(v[k], (v[k] - v[k - 1]).normalized(), v[k + 1],
                        (v[k + 2] - v[k + 1]).normalized(), x)) {
      ++k;
      continue;
    }
    v[k] = x;
    v.erase(v.begin() + static_cast<long>(k) + 1);
    radius.erase(radius.begin() + static_cast<long>(k) + 1);
    radius[k] = min_clr;
    // The merged vertex may now crowd the one before it.
    if (k > 1) --k;
  }
  std::vector<double> t(v.size(), 0.0);
  for (size_t i = 1; i + 1 < v.size(); ++i) t[i] = tangent(i);
  TubePath out = fillet_lengths(v, t, min_straight, min_clr);
  // A radius set to min_clr comes back from its tangent length a hair off.
  for (double& r : out.clr)
    if (r < min_clr && r > min_clr * (1 - 1e-9)) r = min_clr;
  return out;
}

/// A polyline by arc length, for points and tangents anywhere along it.
class ArcLength {
 public:
  explicit ArcLength(const std::vector<Vec3>& p) : p_(p), s_(arc_lengths(p)) {}
  double length() const { return s_.back(); }
  Vec3 at(double s) const {
    s = std::clamp(s, 0.0, length());
    const size_t i =
        std::min<size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin(), p_.size() - 1);
    const size_t a = i == 0 ? 0 : i - 1;
    const double seg = s_[a + 1] - s_[a];
    return seg > 0 ? Vec3(p_[a] + (p_[a + 1] - p_[a]) * ((s - s_[a]) / seg)) : p_[a];
  }
  /// Unit tangent at s, as the chord over ±h (which also smooths the axis' small kinks).
  Vec3 tangent(double s, double h) const {
    h = std::min(h, 0.25 * length());
    // One-sided, second order, where the chord would run past an end.
    if (s - h < 0) return (-3.0 * at(s) + 4.0 * at(s + h) - at(s + 2 * h)).normalized();
    if (s + h > length()) return (3.0 * at(s) - 4.0 * at(s - h) + at(s - 2 * h)).normalized();
    return (at(s + h) - at(s - h)).normalized();
  }

 private:
  const std::vector<Vec3>& p_;
  std::vector<double> s_;
};

/// The arc from tangent point q0 (tangent t0) to q1 (tangent t1): its bend vertex — where the two
/// tangent lines come closest — and its tangent length. False when the tangents are parallel or the
/// vertex would lie behind a tangent point (no arc: a straight).
bool arc_between(const Vec3& q0, const Vec3& t0, const Vec3& q1, const Vec3& t1, Vec3& x,
                 double& tangent_length) {
  if (!crossing_ahead(q0, t0, q1, t1, x)) return false;
  tangent_length = 0.5 * ((x - q0).norm() + (x - q1).norm());
  return true;
}

/// Appends k points of the arc of radius r that leaves `start` along u0 and turns by `angle`
/// towards u1 (the last point is the arc's end; `start` itself is not appended).
void append_arc(std::vector<Vec3>& out, const Vec3& start, const Vec3& u0, const Vec3& u1, double r,
                double angle, int k) {
  const Vec3 normal = u0.cross(u1).normalized();
  const Vec3 centre = start + r * normal.cross(u0);
  const Vec3 from = start - centre;
  for (int j = 1; j <= k; ++j)
    out.push_back(centre + Eigen::AngleAxisd(angle * j / k, normal) * from);
}

/// Largest distance from the axis points strictly between indices [i0, i1] to the arc (or chord).
double interval_deviation(const std::vector<Vec3>& axis, size_t i0, size_t i1, const Vec3& q0,
                          const Vec3& q1, bool arc, const Vec3& x, double tl) {
  std::vector<Vec3> line;
  if (arc) {
    const Vec3 u0 = (x - q0).normalized(), u1 = (q1 - x).normalized();
    const Vec3 a = x - tl * u0, c = x + tl * u1;
    const double ang = std::acos(std::clamp(u0.dot(u1), -1.0, 1.0));
    line = {q0, a};
    append_arc(line, a, u0, u1, tl / std::tan(0.5 * ang), ang, 16);
    line.push_back(c);
    line.push_back(q1);
  } else {
    line = {q0, q1};
  }
  double worst = 0;
  for (size_t i = i0; i <= i1 && i < axis.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k + 1 < line.size(); ++k)
      best = std::min(best, point_segment_distance(axis[i], line[k], line[k + 1]));
    worst = std::max(worst, best);
  }
  return worst;
}

/// G1 arc spline through tangent points placed greedily along the axis: from each tangent point the
/// next is as far as possible (up to max_spacing) with the arc between them within `within` of the
/// axis. Returns the bend vertices (ends first and last) and each vertex's tangent length.
std::pair<std::vector<Vec3>, std::vector<double>> tangent_spline(const std::vector<Vec3>& axis,
                                                                 const ArcLength& al,
                                                                 double max_spacing, double within,
                                                                 double min_clr, double h) {
  const std::vector<double> cum = arc_lengths(axis);
  auto index_at = [&](double s) {
    return static_cast<size_t>(std::lower_bound(cum.begin(), cum.end(), s) - cum.begin());
  };
  const double L = al.length(), min_spacing = std::min(kMinTangentSpacingMm, 0.5 * L);
  std::vector<Vec3> v = {axis.front()};
  std::vector<double> t = {0.0};
  double s = 0;
  while (s < L - 1e-9) {
    double step = std::min(max_spacing, L - s);
    const Vec3 q0 = al.at(s), t0 = al.tangent(s, h);
    for (;;) {
      double s1 = s + step;
      if (L - s1 < min_spacing) s1 = L;  // no sliver at the end
      const Vec3 q1 = al.at(s1), t1 = al.tangent(s1, h);
      Vec3 x;
      double tl = 0;
      const bool arc = arc_between(q0, t0, q1, t1, x, tl);
      const double dev = interval_deviation(axis, index_at(s), index_at(s1), q0, q1, arc, x, tl);
      // A longer interval turns more gently through the same tangents: too tight an arc is
      // shortened, like one too far from the axis.
      double radius = std::numeric_limits<double>::infinity();
      if (arc) {
        const double ang =
            std::acos(std::clamp((x - q0).normalized().dot((q1 - x).normalized()), -1.0, 1.0));
        if (ang > 1e-12) radius = tl / std::tan(0.5 * ang);
      }
      if ((dev <= within && radius >= kArcRadiusMargin * min_clr) || step <= min_spacing) {
        if (arc) {
          v.push_back(x);
          t.push_back(tl);
        }
        s = s1;
        break;
      }
      step = std::max(min_spacing, kIntervalShrink * step);
    }
  }
  v.push_back(axis.back());
  t.push_back(0.0);
  return {v, t};
}

}  // namespace

std::vector<Vec3> without_straight_vertices(const std::vector<Vec3>& v) {
  std::vector<Vec3> out = {v.front()};
  for (size_t i = 1; i + 1 < v.size(); ++i) {
    const Vec3 u0 = (v[i] - out.back()).normalized(), u1 = (v[i + 1] - v[i]).normalized();
    if (u0.cross(u1).norm() > 1e-9) out.push_back(v[i]);
  }
  out.push_back(v.back());
  return out;
}

ArcSpline arc_spline(const std::vector<Vec3>& smooth, double max_spacing, double within,
                     double min_clr) {
  const ArcLength arc_length(smooth);
  auto [v, t] = tangent_spline(smooth, arc_length, max_spacing, within, min_clr, kTangentChordMm);
  return {std::move(v), std::move(t)};
}

std::vector<Vec3> sample_path(const TubePath& p, const LraTable& lra, double step) {
  std::vector<Vec3> out;
  const size_t n = p.bends();
  Vec3 at = p.points.front();
  out.push_back(at);
  auto line_to = [&](const Vec3& to) {
    const double len = (to - at).norm();
    const int k = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int j = 1; j <= k; ++j) out.push_back(at + (to - at) * (static_cast<double>(j) / k));
    at = to;
  };
  for (size_t i = 1; i <= n; ++i) {
    const Vec3 u0 = (p.points[i] - p.points[i - 1]).normalized();
    const Vec3 u1 = (p.points[i + 1] - p.points[i]).normalized();
    const double a = lra.rows[i - 1].a * M_PI / 180.0, r = p.clr[i];
    const double t = r * std::tan(0.5 * a);
    line_to(p.points[i] - t * u0);
    append_arc(out, at, u0, u1, r, a, std::max(2, static_cast<int>(std::ceil(r * a / step))));
    at = out.back();
  }
  line_to(p.points.back());
  return out;
}

void check_axis(const std::vector<Vec3>& axis) {
  if (axis.size() < 2) throw InputError("the axis needs at least two points");
  for (size_t i = 0; i < axis.size(); ++i) {
    if (!axis[i].allFinite())
      throw InputError("point " + std::to_string(i) + ": not a finite coordinate");
    if (i > 0 && (axis[i] - axis[i - 1]).norm() < kDuplicateMm)
      throw InputError("point " + std::to_string(i) + ": duplicates the point before it");
    if (i > 1) {
      const Vec3 u0 = (axis[i - 1] - axis[i - 2]).normalized(),
                 u1 = (axis[i] - axis[i - 1]).normalized();
      if (u0.dot(u1) < std::cos(kReversalDeg * M_PI / 180.0))
        throw InputError("point " + std::to_string(i - 1) +
                         ": the axis reverses, sharper than any bend radius");
    }
  }
}

std::vector<Vec3> smoothed_axis(const std::vector<Vec3>& axis, double tolerance_mm) {
  // The axis of a spiral carries kinks a few mm long (mesh-edge crossings, turn starts) that no
  // bender should follow.
  return smoothed_within(axis, kSmoothingWindowMm, tolerance_mm / kSmoothingShiftDivisor);
}

struct AxisGauge::Impl {
  Impl(const std::vector<Vec3>& a, double tol)
      : axis(a), tolerance_mm(tol), grid(a, kGridCellTolerances * tol) {}
  const std::vector<Vec3>& axis;
  double tolerance_mm;
  SegmentGrid grid;
};

AxisGauge::AxisGauge(const std::vector<Vec3>& axis, double tolerance_mm)
    : impl_(std::make_unique<Impl>(axis, tolerance_mm)) {}

AxisGauge::~AxisGauge() = default;

TubeFit AxisGauge::measure(TubePath path, double setting) const {
  const std::vector<Vec3>& axis = impl_->axis;
  const double tolerance_mm = impl_->tolerance_mm;
  TubeFit fit;
  fit.axis_length_mm = polyline_length(axis);
  fit.chord_tolerance_mm = setting;
  fit.path = std::move(path);
  fit.lra = lra_from_path(fit.path);
  // Exact deviation both ways: the centre line sampled finely against the axis polyline, and the
  // axis points against the sampled centre line.
  const std::vector<Vec3> line =
      sample_path(fit.path, fit.lra, kDeviationSampleShare * tolerance_mm);
  const SegmentGrid line_grid(line, kGridCellTolerances * tolerance_mm);
  for (const Vec3& q : line)
    fit.max_deviation_mm = std::max(fit.max_deviation_mm, impl_->grid.distance(q));
  for (size_t i = 0; i < axis.size(); ++i) {
    const double d = line_grid.distance(axis[i]);
    if (d > fit.max_deviation_mm) {
      fit.max_deviation_mm = d;
      fit.worst_axis_point = i;
    }
  }
  return fit;
}

TubeFit fit_freeform(const std::vector<Vec3>& axis, const FreeformOptions& o) {
  if (!(o.min_clr_mm > 0) || !(o.tolerance_mm > 0) || !(o.min_straight_mm >= 0))
    throw InputError("bender: min_clr and tolerance must be > 0, min_straight ≥ 0");
  check_axis(axis);
  TubeFit best;
  // Two ways to place the bend vertices, each tightened until the centre line is within the
  // tolerance: an arc spline through evenly spaced tangent points (smooth axes: it reproduces their
  // curvature), and Douglas–Peucker vertices on the axis (axes with corners). The one within the
  // tolerance with fewer bends is kept; failing that, the one nearer to it. Both work on the axis
  // smoothed within a third of the tolerance; the deviation is still measured from the axis.
  const std::vector<Vec3> smooth = smoothed_axis(axis, o.tolerance_mm);
  const ArcLength arc_length(smooth);
  const AxisGauge gauge(axis, o.tolerance_mm);
  auto measure_path = [&](TubePath path, double setting) {
    return gauge.measure(std::move(path), setting);
  };
  auto measure = [&](std::vector<Vec3> v, double setting) {
    return measure_path(fillet(without_straight_vertices(v), o.min_straight_mm, o.min_clr_mm),
                        setting);
  };
  auto measure_lengths = [&](const std::vector<Vec3>& v, const std::vector<double>& t,
                             double setting) {
    return measure_path(fillet_lengths(v, t, o.min_straight_mm, o.min_clr_mm), setting);
  };
  auto tight = [&](const TubeFit& f) { return f.path.bends_tighter_than(o.min_clr_mm); };
  // Within the tolerance first, then fewer bends below the smallest radius, then fewer bends, then
  // the smaller deviation.
  auto better = [&](const TubeFit& a, const TubeFit& b) {  // is a better than b?
    const bool ia = a.max_deviation_mm <= o.tolerance_mm, ib = b.max_deviation_mm <= o.tolerance_mm;
    if (ia != ib) return ia;
    const int ta = tight(a), tb = tight(b);
    if (ta != tb) return ta < tb;
    if (a.path.bends() != b.path.bends()) return a.path.bends() < b.path.bends();
    return a.max_deviation_mm < b.max_deviation_mm;
  };
  bool have = false;
  auto consider = [&](TubeFit&& fit) {
    if (!have || better(fit, best)) best = std::move(fit);
    have = true;
  };
  // Bends still below the smallest radius where arcs crowd: each widened to it, merged with its
  // neighbour where the two then overlap, and kept where the whole stays within the tolerance.
  auto widened = [&](TubeFit fit) {
    for (size_t bend = 1, attempts = 0;
         bend <= fit.path.bends() && attempts < 4 * fit.path.bends() &&
         fit.max_deviation_mm <= o.tolerance_mm;
         ++attempts) {
      if (fit.path.clr[bend] >= o.min_clr_mm) {
        ++bend;
        continue;
      }
      TubeFit w = measure_path(widened_to_min_clr(fit.path, bend, o.min_straight_mm, o.min_clr_mm),
                               fit.chord_tolerance_mm);
      if (w.max_deviation_mm <= o.tolerance_mm && tight(w) < tight(fit)) {
        fit = std::move(w);
        bend = std::max<size_t>(1, bend - 1);  // a merge shifts the bends after it
      } else {
        ++bend;
      }
    }
    return fit;
  };
  // Tangent points: up to the spacing whose sagitta on the smallest allowed radius is twice the
  // tolerance, each interval's arc within a share of the tolerance, tightened if the whole is not.
  const double max_spacing = 2.0 * std::sqrt(8.0 * o.min_clr_mm * o.tolerance_mm);
  // Tightened until within the tolerance with no bend below min_clr (a tighter share moves the
  // tangent points, and with them the places where neighbouring arcs crowd each other).
  for (double share = kFirstShare; share > kLastShare; share *= kShareStep) {
    auto [v, t] = tangent_spline(smooth, arc_length, max_spacing, share * o.tolerance_mm,
                                 o.min_clr_mm, kTangentChordMm);
    TubeFit fit = measure_lengths(v, t, share);
    const bool clean = fit.max_deviation_mm <= o.tolerance_mm && tight(fit) == 0;
    consider(std::move(fit));
    if (clean) break;
  }
  // Douglas–Peucker only when the arc spline did not do: within the tolerance and nowhere tighter
  // than the smallest radius.
  const bool spline_clean = best.max_deviation_mm <= o.tolerance_mm && tight(best) == 0;
  double chord = 0.5 * o.tolerance_mm;
  for (int attempt = 0; attempt < kChordAttempts && !spline_clean; ++attempt, chord *= kChordStep) {
    std::vector<Vec3> v;
    for (size_t i : simplify(smooth, chord)) v.push_back(smooth[i]);
    TubeFit fit = measure(v, chord);
    const bool within = fit.max_deviation_mm <= o.tolerance_mm;
    consider(std::move(fit));
    if (within) break;
  }
  if (tight(best) > 0) best = widened(std::move(best));
  return best;
}

}  // namespace spiralcool
