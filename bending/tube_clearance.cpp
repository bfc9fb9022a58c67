#include "bending/tube_clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "bending/arc_fit.h"
#include "core/geometry.h"
#include "core/mesh/closest_point.h"

namespace spiralcool {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Sample {
  Vec3 p;
  int tube;
  double s;  ///< arc length along its tube (mm)
};

}  // namespace

std::string zone_check_name(const std::string& name) {
  std::string out;
  for (char c : name) out += (c == ' ' || c == '-') ? '_' : c;
  return out;
}

std::vector<Check> tube_clearances(const std::vector<ClearanceTube>& tubes,
                                   const TubeClearanceOptions& o) {
  const double r = 0.5 * o.od_mm;
  std::vector<Sample> samples;
  std::vector<std::vector<Vec3>> lines;
  for (size_t t = 0; t < tubes.size(); ++t) {
    lines.push_back(sample_path(tubes[t].path, lra_from_path(tubes[t].path), o.sample_mm));
    double s = 0;
    for (size_t i = 0; i < lines[t].size(); ++i) {
      if (i) s += (lines[t][i] - lines[t][i - 1]).norm();
      samples.push_back({lines[t][i], static_cast<int>(t), s});
    }
  }
  std::vector<Check> checks;

  // The part: each sample's wall distance.
  if (o.part) {
    std::unique_ptr<ClosestPointQuery> own;
    const ClosestPointQuery* part = o.part_query;
    if (!part) part = (own = std::make_unique<ClosestPointQuery>(*o.part)).get();
    for (size_t t = 0; t < tubes.size(); ++t) {
      double best = kInf;
      Vec3 at = Vec3::Zero();
      for (const Vec3& p : lines[t]) {
        const double d = part->closest(p).distance - r;
        if (d < best) best = d, at = p;
      }
      checks.push_back(Check::at_least("tube_part_steel", best, o.min_steel_mm, 1e-9)
                           .on(tubes[t].id)
                           .near(at, "part"));
    }
  }

  // Each zone: the nearest tube wall.
  for (size_t z = 0; z < o.zones.size(); ++z) {
    double best = kInf;
    Vec3 at = Vec3::Zero();
    int tube = -1;
    for (const Sample& s : samples) {
      const double d = distance_to_keep_out(o.zones[z], s.p) - r;
      if (d < best) best = d, at = s.p, tube = s.tube;
    }
    if (tube < 0) continue;
    checks.push_back(
        Check::at_least(zone_check_name(o.zones[z].name), best, o.zones[z].clearance_mm, 1e-9)
            .on(tubes[tube].id)
            .near(at, o.zones[z].name));
  }

  // Tube to tube and turn to turn: samples nearer than the limit are found through the grid; a
  // tube's own samples count when they lie farther along it than the window within which a tube
  // bent no tighter than its radius cannot come back near itself.
  const double limit = o.od_mm + o.min_tube_gap_mm;
  const double reach = limit + 2 * o.sample_mm;  // anything nearer is looked at exactly
  const double own_window = 2 * limit + 2 * o.sample_mm;
  CellGrid grid(reach);
  for (size_t i = 0; i < samples.size(); ++i) grid.insert(samples[i].p, i);
  std::vector<double> best(tubes.size(), kInf);
  std::vector<Vec3> at(tubes.size(), Vec3::Zero());
  std::vector<int> with(tubes.size(), -1);
  for (const Sample& a : samples)
    grid.visit_near(a.p, [&](const std::vector<size_t>& cell) {
      for (size_t j : cell) {
        const Sample& b = samples[j];
        if (b.tube == a.tube && std::abs(b.s - a.s) < own_window) continue;
        const double d = (a.p - b.p).norm() - o.od_mm;
        if (d < best[a.tube]) best[a.tube] = d, at[a.tube] = a.p, with[a.tube] = b.tube;
      }
      return false;
    });
  for (size_t t = 0; t < tubes.size(); ++t) {
    // Nothing within reach: the gap is at least what the grid looked at.
    const double value = with[t] < 0 ? reach - o.od_mm : best[t];
    Check c = Check::at_least("tube_gap", value, o.min_tube_gap_mm, 1e-9).on(tubes[t].id);
    if (with[t] >= 0)
      c.near(at[t], with[t] == static_cast<int>(t) ? "itself" : "channel " + tubes[with[t]].id);
    checks.push_back(c);
  }
  return checks;
}

}  // namespace spiralcool
