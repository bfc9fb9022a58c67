#include "bending/bend_sequence.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "bending/arc_fit.h"

namespace spiralcool {

namespace {

/// Where the ray from p along unit d leaves the box (0 when p is outside it).
double exit_along(const Eigen::AlignedBox3d& box, const Vec3& p, const Vec3& d) {
  if (!box.contains(p)) return 0.0;
  double t = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (d[k] > 1e-12) t = std::min(t, (box.max()[k] - p[k]) / d[k]);
    if (d[k] < -1e-12) t = std::min(t, (box.min()[k] - p[k]) / d[k]);
  }
  return t;
}

/// Arc length from the machine's start to each bend's first tangent point, in machine order.
std::vector<double> bend_starts(const LraTable& lra, bool from_start) {
  const size_t n = lra.rows.empty() ? 0 : lra.rows.size() - 1;
  std::vector<double> start(n), end(n);
  double s = 0;
  for (size_t k = 0; k < n; ++k) {
    s += lra.rows[k].l;
    start[k] = s;
    s += lra.rows[k].clr * lra.rows[k].a * M_PI / 180.0;
    end[k] = s;
  }
  if (!lra.rows.empty()) s += lra.rows.back().l;
  if (from_start) return start;
  std::vector<double> out(n);
  for (size_t k = 0; k < n; ++k) out[k] = s - end[n - 1 - k];
  return out;
}

}  // namespace

BendSequenceResult bend_sequence(const TubePath& path, bool from_start,
                                 const BendSequenceOptions& o) {
  BendSequenceResult r;
  r.gap_mm = o.od_mm;
  const LraTable lra = lra_from_path(path);
  std::vector<Vec3> p;
  for (const Vec3& q : sample_path(path, lra, o.sample_mm))  // joins of pieces repeat a point
    if (p.empty() || (q - p.back()).norm() > 1e-9) p.push_back(q);
  if (!from_start) std::reverse(p.begin(), p.end());
  const size_t n = p.size();
  if (n < 3) return r;
  std::vector<double> u(n, 0.0);
  for (size_t i = 1; i < n; ++i) u[i] = u[i - 1] + (p[i] - p[i - 1]).norm();
  const double length = u.back();
  // The feed direction at each place: the tangent towards the stock (increasing u).
  std::vector<Vec3> t(n);
  for (size_t i = 0; i < n; ++i)
    t[i] = (p[std::min(n - 1, i + 1)] - p[i == 0 ? 0 : i - 1]).normalized();

  // Wall to wall: centre lines one OD apart from the stock; OD/2 from the head's envelope.
  const double stock_need = o.od_mm;
  const double head_need = std::max(stock_need, o.head_radius_mm + 0.5 * o.od_mm);
  const double head_length = o.head_radius_mm > 0.5 * o.od_mm ? o.head_length_mm : 0.0;
  // Gaps are measured up to one OD: search that far beyond the larger need.
  const double reach = head_need + o.od_mm;
  // Cells twice the reach, marched a reach at a time: every sample within reach of the stock's
  // line lies in the 27 cells round one of the marched points. Only what is bent already is in
  // the grid and its box, added as the head passes it: the stock is searched only as far as the
  // bent part reaches.
  CellGrid grid(2.0 * reach);
  Eigen::AlignedBox3d box;
  const std::vector<double> starts = bend_starts(lra, from_start);
  std::vector<size_t> seen(n, std::numeric_limits<size_t>::max());

  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i + 1 < n; ++i) {
    grid.insert(p[i - 1], i - 1);
    box.extend(p[i - 1] - Vec3::Constant(reach));
    box.extend(p[i - 1] + Vec3::Constant(reach));
    // Straight stock still behind the head: the rest of the tube and the allowance at its far end.
    const double stock = length - u[i] + (from_start ? o.tail_mm : o.grip_mm);
    const double march = std::min(stock + reach, exit_along(box, p[i], t[i]));
    double worst = std::numeric_limits<double>::infinity();
    size_t worst_j = 0;
    bool head = false;
    auto visit = [&](const std::vector<size_t>& cell) {
      for (size_t j : cell) {
        if (seen[j] == i) continue;  // once per place
        seen[j] = i;
        const Vec3 d = p[j] - p[i];
        const double along = d.dot(t[i]);
        if (along <= 0) continue;  // in front of the head: the bent part's own side
        // Inside the head's length, to the head's axis; beyond it, to the stock (which ends).
        const bool in_head = along <= head_length;
        const double on = in_head ? along : std::min(along, stock);
        const double need = in_head ? head_need : stock_need;
        const double gap = (d - on * t[i]).norm() - need;
        if (gap < worst) worst = gap, worst_j = j, head = in_head;
      }
      return false;
    };
    for (double a = 0; a <= march + 1e-9; a += reach) grid.visit_near(p[i] + a * t[i], visit);
    if (!(worst < best)) continue;
    best = worst;
    r.gap_mm = std::min(worst, o.od_mm);
    r.head_at_mm = u[i];
    r.at = p[worst_j];
    r.to = head ? "the bending head" : "the stock";
    r.bend = static_cast<int>(std::upper_bound(starts.begin(), starts.end(), u[i] + 1e-9) -
                              starts.begin());
    if (worst < 0) {
      r.clear = false;
      break;  // the first collision in machine order
    }
  }
  return r;
}

BendEndChoice choose_bend_end(const TubePath& path, BendFrom from, const BendSequenceOptions& o) {
  BendEndChoice c;
  if (from != BendFrom::kEnd) c.start = bend_sequence(path, true, o);
  if (from != BendFrom::kStart) c.end = bend_sequence(path, false, o);
  if (from == BendFrom::kAuto)
    c.from_start = c.start.clear || (!c.end.clear && c.start.head_at_mm >= c.end.head_at_mm);
  else
    c.from_start = from == BendFrom::kStart;
  const BendSequenceResult& r = c.from_start ? c.start : c.end;
  c.check = Check::at_least("bend_sequence", r.gap_mm, 0.0);
  if (!r.to.empty()) c.check.near(r.at, r.to);
  c.check.bend = r.bend;
  return c;
}

}  // namespace spiralcool
