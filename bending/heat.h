#pragma once
/// \file heat.h
/// The heat side of the cooling check (../docs/heat.md): the heat the plastic gives up per cycle,
/// each channel's share and its coolant's temperature rise, and the paper's Eq. 1 evaluated
/// locally on the part — at every part vertex, from its real distance to the nearest channel
/// wall against that channel's own nearest approach to the part.

#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mold/materials.h"

namespace spiralcool {

/// Heat per cycle of one shot (Q = m·[c_p·(T_melt − T_eject) + latent]).
struct PartHeat {
  double volume_mm3 = 0;
  double mass_kg = 0;
  double sensible_j = 0;  ///< m·c_p·(T_melt − T_eject)
  double latent_j = 0;    ///< m·latent_heat, when asked for; else 0
  double per_cycle_j = 0;
  double power_w = 0;  ///< per_cycle_j / cycle time
};

/// The part's volume: a closed part's enclosed volume, an open one's area × `thickness_mm`.
double part_volume_mm3(const Mesh& part, bool closed, double thickness_mm);

/// \throw InputError when the plastic has no ejection temperature or the melt is not above it.
PartHeat part_heat(double volume_mm3, const PlasticMaterial& plastic, bool latent,
                   double cycle_time_s);

/// The coolant's rise through a channel carrying `power_w` at `flow_lpm`: Q̇ / (ρ·V̇·c_p), water
/// taken at the mean bulk temperature inlet + rise/2 (one fixed-point pass from the inlet,
/// within water's 10–60 °C).
struct CoolantRise {
  double rise_c = 0;
  double mean_c = 0;  ///< the mean bulk temperature the water's properties were taken at
};
CoolantRise coolant_rise(double power_w, double flow_lpm, double inlet_c);

struct DeltaTMapOptions {
  /// ρ_p·c_p·l_p / (t_cycle·K_m) in 1/mm (l_p half the part's wall), times T_melt − T_eject.
  double kelvin_per_mm = 0;
  double bore_mm = 10;  ///< D: distances are to the channel's wall
  double sample_mm = 1.0;
  /// Judged: the vertices within `judged_within_mm` of one of `judged_near` (the working
  /// surfaces' points a channel is meant to reach); the others are mapped but not judged.
  std::vector<Vec3> judged_near;
  double judged_within_mm = 0;
};

struct DeltaTMap {
  std::vector<double> delta_t_c;  ///< per part vertex; NaN without any channel
  std::vector<char> judged;       ///< per part vertex
  double max_c = 0;               ///< over the judged vertices
  Vec3 at = Vec3::Zero();         ///< where
  double mean_c = 0;              ///< over the judged vertices
  double share_above = 0;         ///< of the judged vertices, the share above `limit_c`
  size_t judged_count = 0;
};

/// Eq. 1 at every part vertex x: with c the nearest centre-line point of any channel,
/// l(x) = |x − c| − D/2 and l_A(c) = dist(c, part) − D/2, ΔT(x) = kelvin_per_mm·(l(x) − l_A(c)):
/// how much warmer the mould surface at x runs than right over the channel. `limit_c` only sets
/// share_above.
DeltaTMap delta_t_map(const Mesh& part, const std::vector<std::vector<Vec3>>& centre_lines,
                      const DeltaTMapOptions& options, double limit_c);

}  // namespace spiralcool
