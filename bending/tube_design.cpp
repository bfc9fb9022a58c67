#include "bending/tube_design.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spiralcool {

TubeDesign design_tube(const std::vector<Vec3>& axis, const TubeOptions& o) {
  TubeDesign t;
  t.fit = fit_freeform(axis, o.fit);
  t.machine = machine_table(t.fit.lra, o.machine);
  const auto& lra = t.fit.lra;
  auto add = [&](std::string name, double value, double limit, bool at_least) {
    t.checks.push_back({std::move(name), value, limit, at_least ? ">=" : "<=",
                        at_least ? value >= limit - 1e-9 : value <= limit + 1e-9});
  };
  // The tube as a whole: its tightest bend, its shortest straight between bends, its deviation.
  add("tube_min_clr", t.fit.path.bends() ? lra.min_clr_mm : o.fit.min_clr_mm, o.fit.min_clr_mm,
      true);
  double shortest = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i + 1 < lra.rows.size(); ++i) shortest = std::min(shortest, lra.rows[i].l);
  add("tube_min_straight", std::isfinite(shortest) ? shortest : o.fit.min_straight_mm,
      o.fit.min_straight_mm, true);
  add("tube_tolerance", t.fit.max_deviation_mm, o.fit.tolerance_mm, false);
  // And every place that breaks a limit, so the shop sees where.
  for (const FitIssue& issue : t.fit.issues) {
    if (issue.name == "tolerance") continue;  // one figure for the whole tube, above
    TubeCheck c;
    c.name = "tube_" + issue.name;
    c.value = issue.value;
    c.limit = issue.limit;
    c.compare = ">=";
    c.pass = false;
    c.has_at = true;
    c.at = issue.at;
    c.bend = issue.bend;
    t.checks.push_back(c);
  }
  return t;
}

}  // namespace spiralcool
