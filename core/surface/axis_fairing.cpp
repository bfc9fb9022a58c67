#include "core/surface/axis_fairing.h"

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

size_t scale_steps(double scale, double step) {
  return std::max<size_t>(1, static_cast<size_t>(std::lround(scale / step)));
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
  // too tight and nowhere else, so straight stretches stay where they were laid.
  std::vector<double> length(n, 0.5 * h);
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
  for (out.iterations = 0; out.iterations < o.max_iterations; ++out.iterations) {
    // Stiffen around every point still too tight: the window reaches as far as that point's own
    // smoothing length (at least the measuring scale), so a corner's fillet can spread.
    std::vector<double> grown = length;
    bool tight = false;
    for (size_t i = 0; i < n; ++i) {
      if (r[i] >= target) continue;
      tight = true;
      const size_t reach = k + static_cast<size_t>(std::ceil(length[i] / h));
      const size_t lo = i > reach ? i - reach : 0, hi = std::min(n - 1, i + reach);
      for (size_t j = lo; j <= hi; ++j) grown[j] = std::max(grown[j], 1.5 * length[i]);
    }
    if (!tight) break;
    for (double& l : grown) l = std::min(l, o.max_length_radii * o.bend_radius_mm);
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
      p[i] = hit.point;
      face[i] = hit.face;
    }
    r = radii(p, k);
  }
  out.changed = true;
  // Stretches still tighter than the bender can go are dropped: the axis keeps its longest
  // bendable run (a point's circle reaches k points either side of it).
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
    a = std::vector<Vec3>(a.begin() + best_from, a.begin() + best_to);
  }
  out.tightest_radius_mm = *std::min_element(r.begin(), r.end());
  out.points = p;
  const size_t m = p.size();
  out.bdm.assign(m, 0.0);
  for (size_t i = 0; i < m; ++i) {
    const double shift = (p[i] - a[i]).norm();
    if (shift > out.max_shift_mm) {
      out.max_shift_mm = shift;
      out.max_shift_at = p[i];
    }
    if (face[i] < 0) face[i] = surface.closest(p[i]).face;
    const auto fh = mesh.face_handle(face[i]);
    const Vec3 b = barycentric_in_face(mesh, fh, p[i]);
    int c = 0;
    for (auto v : mesh.fv_range(fh)) out.bdm[i] += b[c++] * bdm[v.idx()];
  }
  return out;
}

}  // namespace spiralcool
