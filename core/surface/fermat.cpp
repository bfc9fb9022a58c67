#include "core/surface/fermat.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry.h"
#include "core/mesh/closest_point.h"
#include "core/surface/contours.h"
#include "core/surface/winding_spiral.h"

namespace spiralcool {

namespace {
FermatResult join_arms(const Mesh& mesh, const std::vector<double>& bdm, const SpiralOptions& o,
                       SpiralResult in, SpiralResult out);

/// Keeps the first `turns` turns of an arm, ending on the contour where turn `turns` would start.
void keep_turns(SpiralResult& arm, int turns) {
  if (turns >= arm.turns()) return;
  const size_t end = static_cast<size_t>(arm.turn_start[turns]) + 1;
  arm.points.resize(end);
  arm.bdm.resize(end);
  arm.turn_start.resize(turns);
}

double tightest_radius(const std::vector<Vec3>& p, double chord) {
  double r_min = std::numeric_limits<double>::infinity();
  if (p.size() < 3) return r_min;
  double step = 0;
  for (size_t i = 1; i < p.size(); ++i) step += (p[i] - p[i - 1]).norm();
  step /= static_cast<double>(p.size() - 1);
  const size_t q =
      std::max<size_t>(1, static_cast<size_t>(std::lround(chord / std::max(step, 1e-12))));
  for (size_t j = q; j + q < p.size(); ++j)
    r_min = std::min(r_min, circumradius(p[j - q], p[j], p[j + q]));
  return r_min;
}

}  // namespace

FermatResult fermat(const Mesh& mesh, const std::vector<double>& bdm, const SpiralOptions& o) {
  const double W = o.pitch_mm;
  SpiralOptions arm_options = o;
  arm_options.pitch_mm = 2.0 * W;
  arm_options.margin_mm = o.margin();
  arm_options.finish_at_peak = false;
  arm_options.min_island_height_mm = o.min_island_height();
  SpiralResult in = spiral(mesh, bdm, arm_options);
  FermatResult r;
  if (in.turns() == 0) return r;
  if (in.ring) {
    // No contour a double pitch inside the outermost one: a single ring along it, open by one
    // pitch, already has both ends on the outermost contour.
    r.points = in.points;
    r.bdm = in.bdm;
    r.min_turn_radius_mm = in.min_turn_radius_mm;
    r.s_turn_radius_mm = std::numeric_limits<double>::infinity();
    r.length_mm = in.length_mm;
    r.end_value_mm = in.end_value_mm;
    r.area_inside_mm2 = in.area_inside_mm2;
    r.s_turn_begin = r.s_turn_end = r.points.size();
    return r;
  }
  std::vector<Vec3> starts;
  for (int t : in.turn_start) starts.push_back(in.points[t].position);
  starts.push_back(in.points.back().position);
  arm_options.opposite_of = &starts;
  SpiralResult out = spiral(mesh, bdm, arm_options);

  return join_arms(mesh, bdm, o, std::move(in), std::move(out));
}

namespace {
/// Joins two arms that run from the outside in, ending on one contour at opposite points, by an
/// S-turn; while the S-turn is tighter than bend_radius_mm both arms give up their innermost turn.
FermatResult join_arms(const Mesh& mesh, const std::vector<double>& bdm, const SpiralOptions& o,
                       SpiralResult in, SpiralResult out) {
  const double W = o.pitch_mm;
  FermatResult r;
  const ClosestPointQuery surface(mesh);
  const double l_avg = average_edge_length(mesh);
  for (int turns = std::min(in.turns(), out.turns()); turns >= 1; --turns) {
    keep_turns(in, turns);
    keep_turns(out, turns);
    // The S-turn: two half circles of radius |AB|/4 through the midpoint, leaving A along the
    // in-going arm (its direction made square to AB) and arriving at B along the same direction,
    // as the out-going arm leaves it; projected point by point onto the surface. Between opposite
    // points of a circle of radius R this is the loosest G1 S-curve: radius R/2 throughout.
    const Vec3 a = in.points.back().position, b = out.points.back().position;
    const Vec3 ta = (a - in.points[in.points.size() - 2].position).normalized();
    const double span = (b - a).norm();
    const Vec3 d = (b - a) / span;
    Vec3 side = ta - ta.dot(d) * d;
    if (side.squaredNorm() < 1e-12) side = d.unitOrthogonal();
    side.normalize();
    const double rho = 0.25 * span;
    const int half = std::max(8, static_cast<int>(std::ceil(M_PI * rho / std::max(l_avg, 1e-9))));
    const double level = in.bdm.back();
    auto value_at = [&](const SurfacePoint& p) {
      double v = 0;
      int c = 0;
      for (auto vh : mesh.fv_range(mesh.face_handle(p.face)))
        v += p.barycentric[c++] * bdm[vh.idx()];
      return v;
    };
    // On an elongated innermost contour the half circles would bulge out of it and across the
    // arms: flatten them into half ellipses (side semi-axis `bulge`) until the S-turn stays inside
    // the contour, where only it runs.
    std::vector<SurfacePoint> s_turn;
    for (double bulge = rho; bulge > 0.05 * rho; bulge *= 0.8) {
      s_turn.clear();
      bool inside = true;
      for (int k = 1; k < 2 * half; ++k) {
        const double phi = M_PI * (k % half) / half;
        const Vec3 h =
            k < half
                ? Vec3(a + rho * d - rho * std::cos(phi) * d + bulge * std::sin(phi) * side)
                : Vec3(a + 3 * rho * d - rho * std::cos(phi) * d - bulge * std::sin(phi) * side);
        const auto hit = surface.closest(h);
        SurfacePoint p;
        p.face = hit.face;
        p.position = hit.point;
        p.barycentric = barycentric_in_face(mesh, mesh.face_handle(hit.face), hit.point);
        if (value_at(p) < level - 1e-9 * W) inside = false;
        s_turn.push_back(p);
      }
      if (inside) break;
    }
    std::vector<Vec3> s_positions;
    s_positions.push_back(a);
    for (const auto& p : s_turn) s_positions.push_back(p.position);
    s_positions.push_back(b);
    const double radius = tightest_radius(s_positions, 0.25 * W);
    if (o.bend_radius_mm > 0 && radius < o.bend_radius_mm && turns > 1) continue;
    if (o.bend_radius_mm > 0 && radius < o.bend_radius_mm) return FermatResult();

    r.turns = turns;
    r.s_turn_radius_mm = std::isfinite(radius) ? radius : 0.0;
    r.min_turn_radius_mm = std::min(in.min_turn_radius_mm, out.min_turn_radius_mm);
    r.points = in.points;
    r.bdm = in.bdm;
    r.s_turn_begin = r.points.size() - 1;
    for (const auto& p : s_turn) {
      r.points.push_back(p);
      double v = 0;
      int c = 0;
      for (auto vh : mesh.fv_range(mesh.face_handle(p.face)))
        v += p.barycentric[c++] * bdm[vh.idx()];
      r.bdm.push_back(v);
    }
    r.s_turn_end = r.points.size();
    for (size_t i = out.points.size(); i-- > 0;) {
      r.points.push_back(out.points[i]);
      r.bdm.push_back(out.bdm[i]);
    }
    r.end_value_mm = in.bdm.back();
    r.area_inside_mm2 = area_above(mesh, bdm, r.end_value_mm, o.face_mask);
    r.drag_failures = in.drag_failures + out.drag_failures;
    for (size_t i = 1; i < r.points.size(); ++i)
      r.length_mm += (r.points[i].position - r.points[i - 1].position).norm();
    return r;
  }
  return r;
}
}  // namespace

FermatResult winding_fermat(const Mesh& mesh, const std::vector<double>& bdm,
                            const SpiralOptions& o, const WindingFieldOptions& fo) {
  const double W = o.pitch_mm;
  const double m = o.margin();
  const double P = 2.0 * W;
  WindingFieldOptions field_options = fo;
  if (!field_options.plateau_mm) field_options.plateau_mm = 0.25 * W;
  const WindingField field = winding_field(mesh, bdm, field_options);
  const double peak = *std::max_element(bdm.begin(), bdm.end());
  // Arm A: u − 2W·θ from the inlet, where the seam crosses u = m. Arm B: the level W higher, half a
  // turn behind, which crosses the seam at u ≈ m + W: traced from there inwards, and backwards out
  // to u = m, where its end lies opposite A's inlet.
  const auto inlet = seam_point(mesh, bdm, field, P, false, m);
  if (!inlet) return FermatResult();
  const auto across = seam_point(mesh, bdm, field, P, true, inlet->level + W);
  if (!across) return FermatResult();
  const double stop = peak - 0.05 * W;
  LevelTrace a = trace_level(mesh, bdm, field, P, *inlet, true, stop, -1.0);
  LevelTrace b_in = trace_level(mesh, bdm, field, P, *across, true, stop, -1.0);
  LevelTrace b_out = trace_level(mesh, bdm, field, P, *across, false, stop, m);
  if (!b_out.reached_stop) return FermatResult();
  // Both arms as spirals of pitch 2W whose turn j ends on the contour u = m + 2W·j.
  auto arm = [&](std::vector<SurfacePoint> pts, std::vector<double> u, int failures) {
    SpiralResult s;
    s.points = std::move(pts);
    s.bdm = std::move(u);
    s.drag_failures = failures;
    s.turn_start.push_back(0);
    for (size_t i = 0; i < s.bdm.size(); ++i)
      if (s.bdm[i] >= m + P * static_cast<double>(s.turn_start.size()))
        s.turn_start.push_back(static_cast<int>(i));
    // The last entry is where the innermost contour is reached: the arm ends there, as fermat()'s
    // arms do, and what runs on towards the centre is dropped.
    if (s.turn_start.size() > 1) {
      s.points.resize(s.turn_start.back() + 1);
      s.bdm.resize(s.turn_start.back() + 1);
      s.turn_start.pop_back();
    } else {
      s.turn_start.clear();
    }
    s.min_turn_radius_mm = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < s.turn_start.size(); ++k) {
      const size_t to = k + 1 < s.turn_start.size() ? s.turn_start[k + 1] + 1 : s.points.size();
      const double radius = min_circle_radius(s.points, s.turn_start[k], to);
      if (std::isfinite(radius)) s.min_turn_radius_mm = std::min(s.min_turn_radius_mm, radius);
    }
    if (!std::isfinite(s.min_turn_radius_mm)) s.min_turn_radius_mm = 0;
    return s;
  };
  std::vector<SurfacePoint> bp(b_out.points.rbegin(), b_out.points.rend());
  std::vector<double> bu(b_out.bdm.rbegin(), b_out.bdm.rend());
  bp.insert(bp.end(), b_in.points.begin() + 1, b_in.points.end());
  bu.insert(bu.end(), b_in.bdm.begin() + 1, b_in.bdm.end());
  SpiralResult in = arm(std::move(a.points), std::move(a.bdm), a.failures);
  SpiralResult out = arm(std::move(bp), std::move(bu), b_in.failures + b_out.failures);
  if (in.turns() < 1 || out.turns() < 1) return FermatResult();
  return join_arms(mesh, bdm, o, std::move(in), std::move(out));
}

}  // namespace spiralcool
