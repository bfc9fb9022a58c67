#include "core/mold/design_rules.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/format.h"

namespace spiralcool {

namespace {

void require_positive(double v, const char* what) {
  if (!(v > 0) || !std::isfinite(v))
    throw InputError(std::string(what) + ": " + short_number(v) + "; must be a positive number");
}

double l_a(double bore, double depth) {
  return depth - 0.5 * bore;
}
double l_b(double bore, double depth, double pitch) {
  return 0.5 * (-bore + std::sqrt(4.0 * depth * depth + pitch * pitch));
}

/// ρ_p c_p l_p (T_melt − T_e) / (t K_m) in °C per mm of l_B − l_A.
double eq1_factor(const MoldMaterial& mold, const PlasticMaterial& plastic, double wall_mm,
                  double cycle_s) {
  const double lp_m = 0.5 * wall_mm * 1e-3;
  const double per_m = plastic.density * plastic.specific_heat * lp_m *
                       (plastic.melt_temp - *plastic.eject_temp) / (cycle_s * mold.conductivity);
  return per_m * 1e-3;
}

}  // namespace

double mold_surface_delta_t(const MoldMaterial& mold, const PlasticMaterial& plastic,
                            double wall_mm, double cycle_s, double bore_mm, double depth_mm,
                            double pitch_mm) {
  if (!plastic.eject_temp)
    throw InputError("material " + plastic.name +
                     ": no ejection temperature; give [material] eject_temp");
  return eq1_factor(mold, plastic, wall_mm, cycle_s) *
         (l_b(bore_mm, depth_mm, pitch_mm) - l_a(bore_mm, depth_mm));
}

DesignRules design_rules(const DesignRuleOptions& o) {
  require_positive(o.wall_mm, "part thickness (mm)");
  require_positive(o.cycle_s, "cycle_time (s)");
  require_positive(o.bore_mm, "bore (mm)");
  require_positive(o.max_delta_t, "max_delta_t (°C)");
  require_positive(o.max_pitch_bores, "max_pitch (bores)");
  require_positive(o.mold.density, "mold density (kg/m³)");
  require_positive(o.mold.specific_heat, "mold specific_heat (J/(kg·K))");
  require_positive(o.mold.conductivity, "mold conductivity (W/(m·K))");
  require_positive(o.plastic.density, "plastic density (kg/m³)");
  require_positive(o.plastic.specific_heat, "plastic specific_heat (J/(kg·K))");
  if (!o.plastic.eject_temp)
    throw InputError(
        "material " + o.plastic.name +
        ": no sourced ejection temperature in the library; give [material] eject_temp");
  if (!(o.plastic.melt_temp > *o.plastic.eject_temp))
    throw InputError("material " + o.plastic.name + ": melt_temp " +
                     short_number(o.plastic.melt_temp) + " °C is not above eject_temp " +
                     short_number(*o.plastic.eject_temp) + " °C");
  if (!(o.depth_reduction >= 0 && o.depth_reduction < 1))
    throw InputError("depth_reduction: " + short_number(o.depth_reduction) +
                     "; must lie in [0, 1)");

  DesignRules r;
  const double D = o.bore_mm;
  // √(t·K/(ρc)) in m, then mm.
  r.diffusion_depth_mm =
      1e3 * std::sqrt(o.cycle_s * o.mold.conductivity / (o.mold.density * o.mold.specific_heat));
  if (o.depth_mm) {
    require_positive(*o.depth_mm, "depth (mm)");
    r.depth_mm = *o.depth_mm;
    r.depth_from = "given";
  } else {
    r.depth_mm = (1.0 - o.depth_reduction) * r.diffusion_depth_mm;
    r.depth_from = "derived: (1 - depth_reduction) * sqrt(t K / (rho c))";
  }
  if (!(r.depth_mm > 0.5 * D))
    throw DesignError("channel depth " + short_number(r.depth_mm) +
                      " mm is not more than half the bore (" + short_number(0.5 * D) +
                      " mm): the channel would break through the mold surface");

  // Eq. 1 grows with W (l_B does): the bound gives l_B ≤ l_A + max_delta_t / factor, and Eq. 2
  // solved for W: W = √((2 l_B + D)² − 4 l_m²).
  const double factor = eq1_factor(o.mold, o.plastic, o.wall_mm, o.cycle_s);
  const double lb_max = l_a(D, r.depth_mm) + o.max_delta_t / factor;
  const double w2 = (2.0 * lb_max + D) * (2.0 * lb_max + D) - 4.0 * r.depth_mm * r.depth_mm;
  r.pitch_delta_t_mm = w2 > 0 ? std::sqrt(w2) : 0.0;
  r.pitch_cap_mm = o.max_pitch_bores * D;
  if (o.pitch_mm) {
    require_positive(*o.pitch_mm, "pitch (mm)");
    if (*o.pitch_mm < D)
      throw InputError("pitch " + short_number(*o.pitch_mm) + " mm is less than the bore (" +
                       short_number(D) + " mm): neighbouring channels would overlap");
    r.pitch_mm = *o.pitch_mm;
    r.pitch_from = "given";
  } else {
    if (r.pitch_delta_t_mm <= r.pitch_cap_mm) {
      r.pitch_mm = r.pitch_delta_t_mm;
      r.pitch_from = "derived: max_delta_t";
    } else {
      r.pitch_mm = r.pitch_cap_mm;
      r.pitch_from = "derived: max_pitch (bores)";
    }
    if (!(r.pitch_mm >= D))
      throw DesignError("no pitch of at least one bore (" + short_number(D) +
                        " mm) keeps the mold-surface temperature difference within " +
                        short_number(o.max_delta_t) +
                        " °C; largest: " + short_number(r.pitch_delta_t_mm) + " mm");
  }
  r.l_a_mm = l_a(D, r.depth_mm);
  r.l_b_mm = l_b(D, r.depth_mm, r.pitch_mm);
  r.delta_t = factor * (r.l_b_mm - r.l_a_mm);
  return r;
}

}  // namespace spiralcool
