#pragma once
/// \file flow.h
/// The coolant in one tube: water's properties, velocity, Reynolds number, friction and pressure
/// drop along the tube's exact straights and arcs, legs included, and the flow regime judged by
/// the curved-pipe criterion. Formulas and reference values: ../shared/design/flow-and-heat.md;
/// how they are added up: docs/flow.md.

#include <optional>
#include <string>

#include "bending/tube_path.h"

namespace spiralcool {

/// Water at 1 atm, from the fits to IAPWS data (flow-and-heat.md §1), valid 10–60 °C.
struct Water {
  double density = 0;        ///< kg/m³
  double viscosity = 0;      ///< dynamic, Pa·s
  double kinematic = 0;      ///< m²/s
  double specific_heat = 0;  ///< J/(kg·K)
  double conductivity = 0;   ///< W/(m·K)
  double prandtl = 0;
};

/// \throw InputError outside 10–60 °C (the fits are not extrapolated), naming the temperature.
Water water_at(double t_c);

/// Darcy friction factor of a straight tube: Colebrook (Newton on 1/√f from a Swamee–Jain start)
/// when Re ≥ 4000, else Churchill's form (64/Re when laminar, continuous through the transition).
double straight_friction(double reynolds, double relative_roughness);

/// Schmidt's critical Reynolds number of a curved tube, 2300 (1 + 8.6 δ^0.45), δ = bore radius /
/// centre-line radius (δ < 0.14); 2300 for a straight one.
double critical_reynolds_curved(double delta);

/// Darcy friction factor along a curve of curvature ratio δ: White's laminar ratio below
/// Schmidt's critical number, Ito's turbulent form above it.
double curved_friction(double reynolds, double delta, double relative_roughness);

/// Rennels and Hudson's loss coefficient of one bend (θ in radians, R/d the bend ratio, f the
/// straight friction factor); it includes the arc's own friction.
double bend_loss_coefficient(double theta_rad, double bend_ratio, double friction);

struct FlowOptions {
  double flow_lpm = 6;                    ///< used unless target_reynolds is set
  std::optional<double> target_reynolds;  ///< size the flow for this Re instead
  double coolant_temp_c = 25;             ///< water's temperature for its properties
  double bore_mm = 10;                    ///< the tube's inner diameter
  double roughness_mm = 0.0015;           ///< drawn copper tubing
  /// An arc counts as one discrete bend (a loss coefficient) when the straights on both sides are
  /// at least this many bores long; the other arcs are a coil (curved-pipe friction), never both.
  double discrete_bend_straights = 10;
};

struct FlowResult {
  double flow_lpm = 0;
  double velocity_m_s = 0;
  double reynolds = 0;
  double dynamic_pressure_pa = 0;                      ///< ρV²/2
  double straight_friction = 0;                        ///< Darcy f at Re, straight tube
  double length_mm = 0, straight_mm = 0, coil_mm = 0;  ///< centre line: all, straights, coil arcs
  int discrete_bends = 0;                              ///< arcs priced by a loss coefficient
  double pressure_drop_kpa = 0;                        ///< straights + coil + discrete bends
  double straight_kpa = 0, coil_kpa = 0, bends_kpa = 0;
  double tightest_delta = 0;        ///< largest curvature ratio d/(2R) along the tube
  double critical_reynolds = 2300;  ///< Schmidt's, at the tightest curvature
  bool turbulent_straight = false;  ///< Re ≥ 4000
  /// Re the flow must reach to be turbulent: Schmidt's critical number at the coil's tightest
  /// arc, and at least 4000 (a straight tube's).
  double turbulence_limit = 4000;
  bool turbulent_curved = false;  ///< Re ≥ turbulence_limit
  std::string regime;             ///< one line for the report
};

/// The flow through one tube. \throw InputError for a bore ≤ 0, a flow ≤ 0, or a temperature
/// outside 10–60 °C.
FlowResult tube_flow(const TubePath& path, const FlowOptions& options);

}  // namespace spiralcool
