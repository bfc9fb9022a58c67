#include "bending/tube_suggestion.h"

#include <algorithm>

#include "core/errors.h"

namespace spiralcool {

namespace {

/// A free-form bender's usual smallest centre-line radius, in outer diameters.
constexpr double kFreeformRadiusOds = 3.0;

}  // namespace

const std::vector<StandardTube>& standard_copper_tubes() {
  static const std::vector<StandardTube> tubes = {{6, 1}, {8, 1}, {10, 1}, {12, 1}, {15, 1}};
  return tubes;
}

double area_weighted_coverage(const PartDesign& d) {
  double covered = 0, eligible = 0;
  for (const WorkingSurface& s : d.surfaces) {
    covered += s.design.coverage.covered_area_mm2;
    eligible += s.design.coverage.eligible_area_mm2;
  }
  return eligible > 0 ? covered / eligible : 1.0;
}

double worst_surface_coverage(const PartDesign& d) {
  double worst = 1.0;
  for (const WorkingSurface& s : d.surfaces)
    if (s.design.coverage.eligible_area_mm2 > 0) worst = std::min(worst, s.design.coverage.share());
  return worst;
}

TubeSuggestion suggest_tube(const Mesh& part, const PartPipelineOptions& asked,
                            const TubeSuggestionOptions& o) {
  TubeSuggestion out;
  out.asked_coverage = o.asked_coverage;
  out.target = o.target;
  const auto& sizes = standard_copper_tubes();
  for (auto it = sizes.rbegin(); it != sizes.rend(); ++it) {
    if (!(it->od_mm < o.asked_od_mm)) continue;
    PartPipelineOptions p = asked;
    p.rules.bore_mm = it->od_mm - 2.0 * it->wall_mm;
    p.tube_radius_mm = 0.5 * it->od_mm;
    p.surface.spiral.bend_radius_mm = std::max(o.min_radius_mm, kFreeformRadiusOds * it->od_mm);
    p.surface.min_turn_gap_mm = it->od_mm + o.min_tube_gap_mm;
    TubeTrial t;
    t.tube = *it;
    t.bend_radius_mm = p.surface.spiral.bend_radius_mm;
    try {
      const PartDesign d = design_part(part, p);
      t.pitch_mm = d.rules.pitch_mm;
      t.coverage = area_weighted_coverage(d);
      t.worst_surface = worst_surface_coverage(d);
    } catch (const InputError&) {
      continue;
    } catch (const DesignError&) {
      // The job's own pitch or depth may not hold for a smaller bore: that size is no answer.
      continue;
    }
    t.reaches = t.worst_surface >= o.target;
    out.tried.push_back(t);
    if (t.reaches) {
      out.suggested = t;
      break;
    }
  }
  return out;
}

}  // namespace spiralcool
