#include "bending/machine_table.h"

#include <algorithm>

#include "core/errors.h"
#include "core/format.h"

namespace spiralcool {

MachineTable machine_table(const LraTable& lra, const MachineOptions& o) {
  // Bending from the outlet end walks the rows backwards: the straights reverse, and each rotation
  // moves to the straight before its bend but keeps its sign (the triple product is symmetric).
  if (lra.rows.empty()) throw InputError("bender: the LRA table has no rows (not even a straight)");
  const size_t n = lra.rows.size() - 1;  // bends
  std::vector<double> l(n + 1), r(n + 1, 0.0), a(n, 0.0), clr(n, 0.0);
  for (size_t i = 0; i <= n; ++i) l[i] = lra.rows[i].l;
  for (size_t i = 0; i < n; ++i) {
    r[i] = lra.rows[i].r;
    a[i] = lra.rows[i].a;
    clr[i] = lra.rows[i].clr;
  }
  if (!o.from_start) {
    std::reverse(l.begin(), l.end());
    std::reverse(a.begin(), a.end());
    std::reverse(clr.begin(), clr.end());
    // Rotation between bends i and i+1 sits on row i+1; reversed, it sits between the same two
    // bends, now numbered n−i and n−i−1.
    std::vector<double> rr(n, 0.0);
    for (size_t i = 1; i < n; ++i) rr[n - i] = r[i];
    for (size_t i = 0; i < n; ++i) r[i] = rr[i];
  }
  MachineTable t;
  const double sign = o.rotation_ccw ? 1.0 : -1.0;
  for (size_t i = 0; i <= n; ++i) {
    MachineRow row;
    row.bend = static_cast<int>(i + 1);
    // The bend that follows a feed lengthens the tube by the elongation: feed that much less.
    row.y = std::max(0.0, l[i] - (i < n ? o.elongation_per_bend_mm : 0.0));
    if (i < n) {
      row.b = i == 0 ? 0.0 : sign * r[i];
      if (row.b <= -180.0) row.b += 360.0;
      row.c = a[i] + o.springback_fixed_deg + o.springback_per_deg * a[i];
      if (!(row.c > 0 && row.c <= 180.0))
        throw InputError("bender: springback makes bend " + std::to_string(i + 1) + " " +
                         short_number(row.c) + "°, outside (0, 180]");
      row.clr = clr[i];
    }
    t.rows.push_back(row);
  }
  t.cut_length_mm = lra.cut_length_mm + o.grip_mm + o.tail_mm;
  t.from_start = o.from_start;
  return t;
}

}  // namespace spiralcool
