#pragma once
/// \file design_rules.h
/// Cooling design rules (paper §2.1): the channel depth l_m from the mould material and the cycle
/// time, and the pitch W from Eq. 1 with Eq. 2, so that the mould-surface temperature difference
/// between the point over a channel (A) and the point between two channels (B) stays within a
/// bound. Lengths in mm, temperatures in °C, material data in SI.

#include <optional>
#include <string>

#include "core/mold/materials.h"

namespace spiralcool {

struct DesignRuleOptions {
  MoldMaterial mold;
  PlasticMaterial plastic;         ///< its eject_temp must be set
  double wall_mm = 2.5;            ///< part wall thickness (2·l_p)
  double cycle_s = 20.0;           ///< t_cycle
  double bore_mm = 10.0;           ///< D
  double depth_reduction = 0.10;   ///< l_m = (1 − this) · √(t·K/(ρc)) (paper: "e.g. 10 %")
  double max_delta_t = 10.0;       ///< °C: the bound on T_m^B − T_m^A (paper: 10 °C)
  double max_pitch_bores = 3.0;    ///< practical cap of the automatic pitch, in bores (2–3·D)
  std::optional<double> depth_mm;  ///< given l_m: used as it is
  std::optional<double> pitch_mm;  ///< given W: used as it is
};

struct DesignRules {
  double diffusion_depth_mm = 0;  ///< √(t·K/(ρc)): the paper's upper bound on l_m
  double depth_mm = 0;            ///< l_m
  std::string depth_from;         ///< "given" or "derived: (1 − reduction) · √(t·K/(ρc))"
  double pitch_mm = 0;            ///< W
  /// "given", "derived: max_delta_t" (Eq. 1 bound active) or "derived: max_pitch_bores" (the cap)
  std::string pitch_from;
  double pitch_delta_t_mm = 0;    ///< the largest W that keeps Eq. 1 within max_delta_t
  double pitch_cap_mm = 0;        ///< max_pitch_bores · D
  double delta_t = 0;             ///< Eq. 1 at l_m and W (°C)
  double l_a_mm = 0, l_b_mm = 0;  ///< Eq. 2 at l_m and W
};

/// Eq. 1 with Eq. 2, with equal ejection temperatures at A and B (docs/design-rules.md says why):
/// T_m^B − T_m^A = ρ_p c_p l_p (T_melt − T_e) (l_B − l_A) / (t K_m), in °C.
double mold_surface_delta_t(const MoldMaterial& mold, const PlasticMaterial& plastic,
                            double wall_mm, double cycle_s, double bore_mm, double depth_mm,
                            double pitch_mm);

/// l_m and W by the rules above. \throw InputError for non-positive or non-finite inputs or a
/// plastic without ejection temperature; DesignError when the channel would break through
/// (l_m ≤ D/2) or no pitch of at least D meets max_delta_t.
DesignRules design_rules(const DesignRuleOptions& options);

}  // namespace spiralcool
