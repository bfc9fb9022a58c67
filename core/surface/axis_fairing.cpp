#include "core/surface/axis_fairing.h"

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/surface/spiral.h"

namespace spiralcool {

namespace {

/// The polyline at n evenly spaced points along its length (ends kept).
std::vector<Vec3> resampled(const std::vector<Vec3>& p, double step) {
  const std::vector<double> s = arc_lengths(p);
  const double L = s.back();
  const size_t n = std::max<size_t>(2, static_cast<size_t>(std::ceil(L / step)) + 1);
  std::vector<Vec3> out(n);
  size_t seg = 1;
  for (size_t j = 0; j < n; ++j) {
    const double t = L * static_cast<double>(j) / static_cast<double>(n - 1);
    while (seg + 1 < p.size() && s[seg] < t) ++seg;
    const double len = s[seg] - s[seg - 1];
    const double f = len > 0 ? std::clamp((t - s[seg - 1]) / len, 0.0, 1.0) : 0.0;
    out[j] = p[seg - 1] + f * (p[seg] - p[seg - 1]);
  }
  out.back() = p.back();
  return out;
}

/// Radius at every point of an evenly sampled polyline: the circle through i − k, i, i + k; the
/// points within k of an end take the nearest measured value.
std::vector<double> radii(const std::vector<Vec3>& p, size_t k) {
  const size_t n = p.size();
  std::vector<double> r(n, std::numeric_limits<double>::infinity());
  if (n < 2 * k + 1) return r;
  for (size_t i = k; i + k < n; ++i) r[i] = circumradius(p[i - k], p[i], p[i + k]);
  for (size_t i = 0; i < k; ++i) r[i] = r[k];
  for (size_t i = n - k; i < n; ++i) r[i] = r[n - k - 1];
  return r;
}

/// radii() of a polyline whose points are not evenly spaced: measured on it resampled at `step`,
/// each point taking the value nearest its own arc length.
std::vector<double> radii_along(const std::vector<Vec3>& p, double step, size_t k) {
  const std::vector<Vec3> even = resampled(p, step);
  const std::vector<double> r_even = radii(even, k);
  const std::vector<double> s = arc_lengths(p);
  const double spacing = s.back() / static_cast<double>(even.size() - 1);
  std::vector<double> r(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    const size_t j = static_cast<size_t>(std::lround(s[i] / std::max(spacing, 1e-12)));
    // The worst of the two even points either side, so no tight stretch falls between them.
    const size_t lo = j > 0 ? j - 1 : 0, hi = std::min(even.size() - 1, j + 1);
    r[i] = std::min({r_even[lo], r_even[std::min(j, hi)], r_even[hi]});
  }
  return r;
}

size_t scale_steps(double scale, double step) {
  return std::max<size_t>(1, static_cast<size_t>(std::lround(scale / step)));
}

/// Unit normals at the vertices, from the area-weighted normals of their faces (as the faces are
/// oriented: away from the part on a working surface).
std::vector<Vec3> vertex_normals(const Mesh& mesh) {
  std::vector<Vec3> n(mesh.n_vertices(), Vec3::Zero());
  for (auto f : mesh.faces()) {
    const auto c = face_points(mesh, f);
    const Vec3 area2 = (c[1] - c[0]).cross(c[2] - c[0]);
    for (auto v : mesh.fv_range(f)) n[v.idx()] += area2;
  }
  for (Vec3& v : n)
    if (v.norm() > 0) v.normalize();
  return n;
}

/// The surface normal at a point of face f, interpolated from its corners (smooth across faces,
/// so a lift along it does not jump from facet to facet).
Vec3 normal_at(const Mesh& mesh, const std::vector<Vec3>& normals, int f, const Vec3& p) {
  const auto fh = mesh.face_handle(f);
  const Vec3 b = barycentric_in_face(mesh, fh, p);
  Vec3 n = Vec3::Zero();
  int c = 0;
  for (auto v : mesh.fv_range(fh)) n += b[c++] * normals[v.idx()];
  return n.norm() > 0 ? Vec3(n.normalized()) : n;
}

/// Cost of one unit (1/mm) of curvature beyond the bender's, against one mm of lift at one point:
/// an infeasible window (not room enough to stand off) still gets the lift that comes nearest.
constexpr double kCurvatureSlackCost = 1e6;
/// Cost of the lift's own bend (1/mm at one point) against one mm of lift at one point: where the
/// lift is not needed to round a bend, it runs straight, instead of waving between its bounds.
constexpr double kLiftBendCost = 200.0;
/// A window reaches this many bend radii beyond the points that need lifting: room for the
/// S-bends that take the tube off the surface and back.
constexpr double kLiftWindowRadii = 3.0;
/// Linear programs per lift: each takes the slope and height of the last into the curvature.
constexpr int kLiftPasses = 4;
/// Share of the distance to where the normals of a valley meet that a lift may reach.
constexpr double kMaxFocalShare = 0.5;
/// How far above the surface a smoothed point must lie before it is left there (mm): a chord
/// across a valley stands that much off, a smooth surface's hollows do not.
constexpr double kValleyChordFloorMm = 0.5;
/// The lift is solved every this many measuring scales along the axis (coarse_lift_profile), as
/// tightest_radius() samples it: four steps to the scale. At half a scale the programs average
/// away a corner's bounds, and a turn round a box's walls came out cut.
constexpr double kLiftStepScales = 0.25;
/// The least share of the bender's curvature a point's lift is held to after corrections.
constexpr double kMinAllowance = 0.5;

/// The smallest lift (Σ h, a linear program) of the window [from, to), flat (h = 0 at two points)
/// at an end that lies inside the axis, and
/// lo ≤ h'' ≤ hi in between, 0 ≤ h ≤ max_mm; the curvature bounds are soft at kCurvatureSlackCost.
void lift_window(const std::vector<double>& lo, const std::vector<double>& hi, double step,
                 const std::vector<double>& ceiling, size_t from, size_t to, bool flat_start,
                 bool flat_end, std::vector<double>& h) {
  const int nh = static_cast<int>(to - from);
  const int rows = nh - 2;
  if (rows <= 0) return;
  // Columns: h (nh), the slacks below and above each row, and the lift's own bend h'' split into
  // its positive and negative parts (u − v), whose use costs kLiftBendCost.
  const int cols = nh + 4 * rows;
  std::vector<double> col_lo(cols, 0.0), col_hi(cols, COIN_DBL_MAX), cost(cols, 0.0);
  for (int j = 0; j < nh; ++j) {
    // Inside the axis the lift starts and ends flat on the surface: h = 0 at two points.
    col_hi[j] = ((flat_start && j <= 1) || (flat_end && j >= nh - 2)) ? 0.0 : ceiling[from + j];
    cost[j] = 1.0;
  }
  for (int j = nh; j < nh + 2 * rows; ++j) cost[j] = kCurvatureSlackCost;
  for (int j = nh + 2 * rows; j < cols; ++j) cost[j] = kLiftBendCost;
  const double c = 1.0 / (step * step);
  std::vector<int> row_index, col_index;
  std::vector<double> value, row_lo(2 * rows), row_hi(2 * rows);
  for (int r = 0; r < rows; ++r) {
    // Row rows + r: h'' − u + v = 0.
    const int us[5] = {r, r + 1, r + 2, nh + 2 * rows + r, nh + 3 * rows + r};
    const double uv[5] = {c, -2.0 * c, c, -1.0, 1.0};
    for (int e = 0; e < 5; ++e) {
      row_index.push_back(rows + r);
      col_index.push_back(us[e]);
      value.push_back(uv[e]);
    }
    row_lo[rows + r] = row_hi[rows + r] = 0.0;
    const size_t i = from + static_cast<size_t>(r) + 1;
    const int cs[5] = {r, r + 1, r + 2, nh + r, nh + rows + r};
    const double vs[5] = {c, -2.0 * c, c, 1.0, -1.0};
    for (int e = 0; e < 5; ++e) {
      row_index.push_back(r);
      col_index.push_back(cs[e]);
      value.push_back(vs[e]);
    }
    row_lo[r] = std::isfinite(lo[i]) ? lo[i] : -COIN_DBL_MAX;
    row_hi[r] = std::isfinite(hi[i]) ? hi[i] : COIN_DBL_MAX;
  }
  const CoinPackedMatrix matrix(false, row_index.data(), col_index.data(), value.data(),
                                static_cast<CoinBigIndex>(value.size()));
  ClpSimplex lp;
  lp.setLogLevel(0);
  lp.loadProblem(matrix, col_lo.data(), col_hi.data(), cost.data(), row_lo.data(), row_hi.data());
  lp.dual();
  if (lp.status() != 0) return;  // no lift from this window
  const double* x = lp.primalColumnSolution();
  for (int j = 0; j < nh; ++j)
    h[from + static_cast<size_t>(j)] =
        std::clamp(x[j], 0.0, ceiling[from + static_cast<size_t>(j)]);
}

/// The lift h ∈ [0, max] of an on-surface curve b along its outward normals n that keeps its
/// curvature within 1/radius: developed along the curve, the lifted curve bends in the normal
/// plane by κ_n / (1 − κ_n h) + h'' (κ_n the surface's normal curvature along b, the first term
/// that of the parallel curve at height h, taken at the `previous` lift), so
/// |κ_n / (1 − κ_n h) + h''| ≤ c with c² = 1/radius² − κ_g² (κ_g: what the curve turns within
/// the surface). Over a convex edge the smallest lift touches the offset at the edge's middle and
/// rises either side, coming down in S-bends; across a crease it bridges the valley. Curvatures
/// are measured over k points, as the radius is. Only windows round the points that need it are
/// solved; h = 0 elsewhere.
std::vector<double> lift_profile(const std::vector<Vec3>& b, const std::vector<Vec3>& n,
                                 double step, size_t k, double radius,
                                 const std::vector<double>& room,
                                 const std::vector<double>& previous,
                                 const std::vector<double>& allowance) {
  const size_t m = b.size();
  std::vector<double> h = previous;
  if (m < 2 * k + 1) return std::vector<double>(m, 0.0);
  const double L = step * static_cast<double>(k);
  const double inf = std::numeric_limits<double>::infinity();
  // The surface's bends along the curve, over k points as the radius is measured.
  std::vector<double> kn(m, 0.0), c(m, 1.0 / radius);
  for (size_t i = k; i + k < m; ++i) {
    const Vec3 d2 = (b[i - k] - 2.0 * b[i] + b[i + k]) / (L * L);
    kn[i] = d2.dot(n[i]);
    c[i] = std::sqrt(std::max(0.0, 1.0 / (radius * radius) - (d2 - kn[i] * n[i]).squaredNorm()));
  }
  for (size_t i = 0; i < m; ++i) c[i] *= allowance[i];
  for (size_t i = 0; i < k; ++i) {  // the ends bend as their nearest measured point
    kn[i] = kn[k], c[i] = c[k];
    kn[m - 1 - i] = kn[m - 1 - k], c[m - 1 - i] = c[m - 1 - k];
  }
  // Where the surface bends towards its normal (a valley, a crease seen from above), the normals
  // meet at the distance 1/κ_n: a lift beyond it would fold the curve over itself.
  std::vector<double> ceiling = room;
  for (size_t i = 0; i < m; ++i)
    if (kn[i] > 0) ceiling[i] = std::min(room[i], kMaxFocalShare / kn[i]);
  const size_t reach = static_cast<size_t>(std::ceil(kLiftWindowRadii * radius / step));
  for (int pass = 0; pass < kLiftPasses; ++pass) {
    // Developed along b, the lifted curve b + h n has the curvature
    //   κ = (A² κ_n + A h'' + 2 κ_n h'²) / (A² + h'²)^(3/2),  A = 1 − κ_n h,
    // linear in h'' once A and h' are taken from the last pass: bounds on h''.
    std::vector<double> lo(m, -inf), hi(m, inf);
    std::vector<size_t> needing;
    for (size_t i = 1; i + 1 < m; ++i) {
      const double slope = (h[i + 1] - h[i - 1]) / (2.0 * step);
      const double A = std::max(0.1, 1.0 - kn[i] * h[i]);
      const double D = std::pow(A * A + slope * slope, 1.5);
      const double bend = A * A * kn[i] + 2.0 * kn[i] * slope * slope;
      lo[i] = (-c[i] * D - bend) / A;
      hi[i] = (c[i] * D - bend) / A;
      if (lo[i] > 0 || hi[i] < 0) needing.push_back(i);
    }
    std::vector<double> next(m, 0.0);
    for (size_t g = 0; g < needing.size();) {
      size_t last = g;
      while (last + 1 < needing.size() && needing[last + 1] - needing[last] <= 2 * reach) ++last;
      const size_t from = needing[g] > reach ? needing[g] - reach : 0;
      const size_t to = std::min(m, needing[last] + reach + 1);
      lift_window(lo, hi, step, ceiling, from, to, from > 0, to < m, next);
      g = last + 1;
    }
    h = std::move(next);
  }
  return h;
}

/// The lift solved on the curve resampled `coarsen` times coarser, then interpolated back: a lift
/// that keeps the bend radius varies over R, not over the axis' own sampling, and the linear
/// programs grow faster than their length. The room and the allowance are each interval's least.
std::vector<double> coarse_lift_profile(const std::vector<Vec3>& b, const std::vector<Vec3>& n,
                                        double step, size_t k, double radius,
                                        const std::vector<double>& room,
                                        const std::vector<double>& previous,
                                        const std::vector<double>& allowance, size_t coarsen) {
  const size_t m = b.size();
  if (coarsen <= 1 || m < 4 * coarsen)
    return lift_profile(b, n, step, k, radius, room, previous, allowance);
  const size_t mc = (m - 1 + coarsen - 1) / coarsen + 1;
  const double span = static_cast<double>(m - 1) / static_cast<double>(mc - 1);  // fine steps
  std::vector<Vec3> bc(mc), nc(mc);
  std::vector<double> room_c(mc), previous_c(mc), allowance_c(mc);
  for (size_t j = 0; j < mc; ++j) {
    const double t = span * static_cast<double>(j);
    const size_t i0 = std::min(m - 2, static_cast<size_t>(t));
    const double f = t - static_cast<double>(i0);
    bc[j] = (1 - f) * b[i0] + f * b[i0 + 1];
    const Vec3 nn = (1 - f) * n[i0] + f * n[i0 + 1];
    nc[j] = nn.norm() > 0 ? Vec3(nn.normalized()) : nn;
    previous_c[j] = (1 - f) * previous[i0] + f * previous[i0 + 1];
    const size_t lo = static_cast<size_t>(std::max(0.0, std::floor(t - 0.5 * span)));
    const size_t hi = std::min(m - 1, static_cast<size_t>(std::ceil(t + 0.5 * span)));
    room_c[j] = *std::min_element(room.begin() + lo, room.begin() + hi + 1);
    allowance_c[j] = *std::min_element(allowance.begin() + lo, allowance.begin() + hi + 1);
  }
  const size_t kc = std::max<size_t>(1, static_cast<size_t>(std::lround(k / span)));
  const std::vector<double> hc =
      lift_profile(bc, nc, step * span, kc, radius, room_c, previous_c, allowance_c);
  std::vector<double> h(m);
  for (size_t i = 0; i < m; ++i) {
    const double t = static_cast<double>(i) / span;
    const size_t j0 = std::min(mc - 2, static_cast<size_t>(t));
    const double f = t - static_cast<double>(j0);
    h[i] = std::clamp((1 - f) * hc[j0] + f * hc[j0 + 1], 0.0, std::max(0.0, room[i]));
  }
  return h;
}

}  // namespace

double tightest_radius(const std::vector<Vec3>& axis, double scale_mm) {
  if (axis.size() < 3) return std::numeric_limits<double>::infinity();
  const double step = 0.25 * scale_mm;
  const std::vector<double> r = radii(resampled(axis, step), scale_steps(scale_mm, step));
  return *std::min_element(r.begin(), r.end());
}

FairingResult fair_axis(const Mesh& mesh, const std::vector<double>& bdm,
                        const ClosestPointQuery& surface, const std::vector<Vec3>& axis,
                        const FairingOptions& o) {
  FairingResult out;
  out.points = axis;
  out.standoff_mm.assign(axis.size(), 0.0);
  const double target = o.margin * o.bend_radius_mm;
  if (!(o.bend_radius_mm > 0) || axis.size() < 3) return out;
  std::vector<Vec3> a = resampled(axis, o.step_mm);
  const size_t n = a.size(), k = scale_steps(o.scale_mm, o.step_mm);
  double h = 0;
  for (size_t i = 1; i < n; ++i) h += (a[i] - a[i - 1]).norm();
  h /= static_cast<double>(n - 1);
  std::vector<double> r = radii(a, k);
  out.tightest_radius_mm = *std::min_element(r.begin(), r.end());
  if (out.tightest_radius_mm >= o.bend_radius_mm) return out;  // bendable as laid

  // Smoothing spline: Σ w_i |p_i − a_i|² + Σ |p_{i−1} − 2 p_i + p_{i+1}|², whose smoothing length
  // is h · w^(−1/4). Each point carries its own length, which grows where the result is still
  // too tight and nowhere else, so straight stretches stay where they were laid — but for the
  // wiggles shorter than the denoise length, which the first solve takes out everywhere.
  std::vector<double> length(n, std::max(0.5 * h, o.denoise_mm));
  Eigen::SparseMatrix<double> bend(static_cast<int>(n), static_cast<int>(n));
  {
    std::vector<Eigen::Triplet<double>> t;
    const double c[3] = {1.0, -2.0, 1.0};
    for (size_t i = 1; i + 1 < n; ++i)
      for (int x = 0; x < 3; ++x)
        for (int y = 0; y < 3; ++y)
          t.emplace_back(static_cast<int>(i - 1 + x), static_cast<int>(i - 1 + y), c[x] * c[y]);
    bend.setFromTriplets(t.begin(), t.end());
  }
  Eigen::MatrixX3d data(n, 3);
  for (size_t i = 0; i < n; ++i) data.row(static_cast<Eigen::Index>(i)) = a[i].transpose();
  std::vector<Vec3> p = a, unprojected = a;
  std::vector<int> face(n, -1);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  const bool stand_off = o.standoff.active();
  const double max_length = o.max_length_radii * o.bend_radius_mm;
  std::vector<Vec3> on_surface = a;  // the spline's points projected onto the surface
  // The curve the lift starts from: on the surface, or above it where the smoothing cut across a
  // valley (a chord on the far side from the part is allowed as it is), by `above`.
  std::vector<Vec3> base = a;
  std::vector<double> above(n, 0.0);

  std::vector<double> standoff(n, 0.0);  // and how far each is lifted off it
  const std::vector<Vec3> normals = stand_off ? vertex_normals(mesh) : std::vector<Vec3>();
  // With room to stand off, the smoothing first rounds only where the curve turns too tightly
  // within the surface (a cheap solve each); what the surface itself holds too tight is then
  // lifted (a linear program each), and only what is still too tight is smoothed further.
  std::vector<Vec3> up;
  bool lifted = false;  // the lift is made, once nothing turns too tightly within the surface
  std::vector<double> allowance(n, 1.0);        // share of the bender's curvature the lift may use
  std::vector<double> turn_in_surface(n, 0.0);  // |κ_g| of the on-surface curve, over k points
  std::vector<double> surface_bend(n, 0.0);     // |κ_n|: how the surface bends along it
  auto measure_surface = [&]() {
    up.resize(n);
    for (size_t i = 0; i < n; ++i) {
      if (face[i] < 0) face[i] = surface.closest(on_surface[i]).face;
      up[i] = normal_at(mesh, normals, face[i], on_surface[i]);
    }
    const double L = h * static_cast<double>(k);
    for (size_t i = k; i + k < n; ++i) {
      const Vec3 d2 = (base[i - k] - 2.0 * base[i] + base[i + k]) / (L * L);
      turn_in_surface[i] = (d2 - d2.dot(up[i]) * up[i]).norm();
      surface_bend[i] = std::abs(d2.dot(up[i]));
    }
    if (!lifted) r = radii(base, k);
  };
  auto lift = [&]() {
    std::vector<double> room(n);
    for (size_t i = 0; i < n; ++i) room[i] = o.standoff.max_mm - above[i];
    standoff = coarse_lift_profile(base, up, h, k, target, room, standoff, allowance,
                                   scale_steps(kLiftStepScales * o.scale_mm, h));
    for (size_t i = 0; i < n; ++i) p[i] = base[i] + standoff[i] * up[i];
    r = radii_along(p, h, k);  // lifted points lie farther apart than on the surface
    // The developed model is first order: where the lifted curve still measures tighter than
    // aimed, the next lift allows it proportionally less curvature there.
    for (size_t i = 0; i < n; ++i)
      if (r[i] < target)
        for (size_t j = i > k ? i - k : 0; j <= std::min(n - 1, i + k); ++j)
          allowance[j] =
              std::min(allowance[j], std::max(kMinAllowance, allowance[j] * r[i] / target));
  };
  if (stand_off) measure_surface();
  int lifts_alone = 0;     // iterations in a row that only lifted
  bool lift_done = false;  // and no more of them helps
  for (out.iterations = 0; out.iterations < o.max_iterations; ++out.iterations) {
    // Stiffen around every point still too tight: the window reaches as far as that point's own
    // smoothing length (at least the measuring scale), so a corner's fillet can spread.
    std::vector<double> grown = length;
    bool tight = false, grows = false;
    for (size_t i = 0; i < n; ++i) {
      if (r[i] >= target) continue;
      // A point turning mostly within the surface is rounded there, by the smoothing; one where
      // the surface itself bends (an edge, a crease) is left to the lift — until the lift has
      // done what it can: then whatever is still tight is smoothed too.
      const bool in_surface =
          turn_in_surface[i] * target >= 1.0 || turn_in_surface[i] >= surface_bend[i];
      if (stand_off && !in_surface && !lift_done) {
        if (lifted) tight = true;
        continue;
      }
      tight = true;
      grows = true;
      const size_t reach = k + static_cast<size_t>(std::ceil(length[i] / h));
      const size_t lo = i > reach ? i - reach : 0, hi = std::min(n - 1, i + reach);
      for (size_t j = lo; j <= hi; ++j) grown[j] = std::max(grown[j], 1.5 * length[i]);
    }
    if (stand_off && !lifted && !tight) {
      lift();
      lifted = true;
      continue;
    }
    if (!tight) break;
    if (stand_off && !grows) {
      // Only the lift can help: again, from its own last heights and slopes, a few times.
      if (++lifts_alone > 3 * kLiftPasses) {
        lift_done = true;
        continue;
      }
      lift();
      continue;
    }
    lifts_alone = 0;
    for (double& l : grown) l = std::min(l, max_length);
    length = grown;
    Eigen::SparseMatrix<double> A = bend;
    Eigen::MatrixX3d rhs = data;
    for (size_t i = 0; i < n; ++i) {
      const double w = std::pow(h / length[i], 4.0);
      A.coeffRef(static_cast<int>(i), static_cast<int>(i)) += w;
      rhs.row(static_cast<Eigen::Index>(i)) *= w;
    }
    solver.compute(A);
    const Eigen::MatrixX3d x = solver.solve(rhs);
    for (size_t i = 0; i < n; ++i) {
      const Vec3 q = x.row(static_cast<Eigen::Index>(i)).transpose();
      // Where the solve left a point where it was, so is its projection.
      if (face[i] >= 0 && (q - unprojected[i]).norm() < 1e-9) continue;
      unprojected[i] = q;
      const auto hit = surface.closest(q);
      on_surface[i] = hit.point;
      face[i] = hit.face;
      base[i] = hit.point;
      if (!stand_off) continue;
      const Vec3 normal = normal_at(mesh, normals, hit.face, hit.point);
      // A smooth surface's own valleys leave the spline a hair above it: that stays on it.
      above[i] =
          std::clamp((q - hit.point).dot(normal) - kValleyChordFloorMm, 0.0, o.standoff.max_mm);
      base[i] += above[i] * normal;
    }
    p = base;
    if (stand_off) {
      measure_surface();
      if (lifted) lift();
    } else {
      r = radii(p, k);
    }
  }
  if (stand_off && !lifted) lift();
  out.changed = true;
  // Stretches still tighter than the bender can go are dropped: the axis keeps its longest
  // bendable run (a point's circle reaches k points either side of it). Where the axis is
  // lifted, its points lie farther apart than on the surface: measured along its own length.
  if (stand_off) r = radii_along(p, h, k);
  std::vector<char> bad(n, 0);
  for (size_t i = 0; i < n; ++i)
    if (r[i] < o.bend_radius_mm)
      for (size_t j = i > k ? i - k : 0; j <= std::min(n - 1, i + k); ++j) bad[j] = 1;
  size_t best_from = 0, best_to = 0;
  for (size_t i = 0; i < n;) {
    if (bad[i]) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j < n && !bad[j]) ++j;
    if (j - i > best_to - best_from) best_from = i, best_to = j;
    i = j;
  }
  if (best_to - best_from < n) {
    if (best_to - best_from < 2) best_from = 0, best_to = std::min<size_t>(n, 2);
    out.cut = true;
    out.cut_from_inlet_mm = h * static_cast<double>(best_from);
    out.cut_length_mm = h * static_cast<double>(n - best_to);
    p = std::vector<Vec3>(p.begin() + best_from, p.begin() + best_to);
    r = std::vector<double>(r.begin() + best_from, r.begin() + best_to);
    face = std::vector<int>(face.begin() + best_from, face.begin() + best_to);
    standoff = std::vector<double>(standoff.begin() + best_from, standoff.begin() + best_to);
    above = std::vector<double>(above.begin() + best_from, above.begin() + best_to);
    on_surface = std::vector<Vec3>(on_surface.begin() + best_from, on_surface.begin() + best_to);
    a = std::vector<Vec3>(a.begin() + best_from, a.begin() + best_to);
  }
  out.tightest_radius_mm = *std::min_element(r.begin(), r.end());
  out.standoff_mm = standoff;
  for (size_t i = 0; i < standoff.size(); ++i) out.standoff_mm[i] += above[i];
  out.points = p;
  const size_t m = p.size();
  out.bdm.assign(m, 0.0);
  for (size_t i = 0; i < m; ++i) {
    const double shift = (p[i] - a[i]).norm();
    if (shift > out.max_shift_mm) {
      out.max_shift_mm = shift;
      out.max_shift_at = p[i];
    }
    if (face[i] < 0) face[i] = surface.closest(on_surface[i]).face;
    const auto fh = mesh.face_handle(face[i]);
    const Vec3 b = barycentric_in_face(mesh, fh, on_surface[i]);  // below a lifted point
    int c = 0;
    for (auto v : mesh.fv_range(fh)) out.bdm[i] += b[c++] * bdm[v.idx()];
  }
  return out;
}

}  // namespace spiralcool
