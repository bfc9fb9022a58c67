#pragma once
/// \file heat.h
/// The heat side of the cooling check (../docs/heat.md): the heat the plastic gives up per cycle,
/// each channel's share and its coolant's temperature rise, and the paper's Eq. 1 evaluated
/// locally on the part — at every part vertex, from its real distance to the nearest channel
/// wall against that channel's own nearest approach to the part.

#include <string>
#include <vector>

#include "core/mesh/closest_point.h"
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

/// The coolant's rise through a channel carrying `power_w` at `flow_lpm`: Q̇ / (ρ·V̇·c_p) with
/// water's ρ and c_p at `water_c`.
double coolant_rise_at(double power_w, double flow_lpm, double water_c);

/// The rise with water taken at the mean bulk temperature: one fixed-point pass — the rise at
/// the inlet temperature gives the mean inlet + rise/2, and the rise is taken again there.
struct CoolantRise {
  double rise_c = 0;
  double mean_c = 0;  ///< the mean bulk temperature the second pass took water's properties at
};
/// 	hrow InputError when that mean lies above 60 °C, beyond water's known properties.
CoolantRise coolant_rise(double power_w, double flow_lpm, double inlet_c);

struct DeltaTMapOptions {
  /// ρ_p·c_p·l_p / (t_cycle·K_m) in 1/mm (l_p half the part's wall), times T_melt − T_eject.
  double kelvin_per_mm = 0;
  double bore_mm = 10;  ///< D: distances are to the channel's wall
  double sample_mm = 1.0;
  /// The working surfaces' points, each with its mould half (`surface_half`, any small integer)
  /// and whether a channel is meant to reach it (`surface_judged`: farther than W/2 from its
  /// boundary). Each part vertex belongs to the half of its nearest surface point and is measured
  /// only against that half's centre lines (`line_half`): heat leaves a face of the part through
  /// the steel on its own side. It is judged when that point is one a channel is meant to reach
  /// and lies within `judged_within_mm`.
  std::vector<Vec3> surface_points;
  std::vector<int> surface_half;
  std::vector<char> surface_judged;
  std::vector<int> line_half;  ///< per centre line; empty: all in half 0
  double judged_within_mm = 0;
  /// A closest-point query of the part already built (the clearances' one), else one is built.
  const ClosestPointQuery* part_query = nullptr;
};

struct DeltaTMap {
  std::vector<double> delta_t_c;  ///< per part vertex; NaN without any channel
  std::vector<char> judged;       ///< per part vertex
  double max_c = 0;               ///< over the judged vertices
  Vec3 at = Vec3::Zero();         ///< where
  double mean_c = 0;              ///< over the judged vertices
  double share_above = 0;         ///< of the judged vertices, the share above `limit_c`
  size_t judged_count = 0;
  size_t judged_without_channel = 0;  ///< judged vertices whose half has no channel at all
};

/// Eq. 1 at every part vertex x: with c the nearest centre-line point of its half's channels,
/// l(x) = |x − c| − D/2 and l_A(c) = dist(c, part) − D/2, ΔT(x) = kelvin_per_mm·(l(x) − l_A(c)):
/// how much warmer the mould surface at x runs than right over the channel. `limit_c` only sets
/// share_above.
DeltaTMap delta_t_map(const Mesh& part, const std::vector<std::vector<Vec3>>& centre_lines,
                      const DeltaTMapOptions& options, double limit_c);

}  // namespace spiralcool
