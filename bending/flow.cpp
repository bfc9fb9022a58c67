#include "bending/flow.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/format.h"

namespace spiralcool {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLaminarRe = 2300;  ///< Schmidt's base: a straight tube's critical Re
constexpr double kTurbulentRe = 4000;

double swamee_jain(double re, double rr) {
  const double l = std::log10(rr / 3.7 + 5.74 / std::pow(re, 0.9));
  return 0.25 / (l * l);
}

/// Colebrook 1939, solved by Newton on x = 1/√f: x + 2 log10(rr/3.7 + 2.51 x/Re) = 0.
double colebrook(double re, double rr) {
  const double a = rr / 3.7, b = 2.51 / re;
  double x = 1 / std::sqrt(swamee_jain(re, rr));
  for (int i = 0; i < 8; ++i) {
    const double g = x + 2 * std::log10(a + b * x);
    const double dg = 1 + 2 * b / ((a + b * x) * std::log(10.0));
    const double step = g / dg;
    x -= step;
    if (std::abs(step) < 1e-12 * x) break;
  }
  return 1 / (x * x);
}

/// Churchill 1977: continuous over every Re, exactly 64/Re when laminar.
double churchill(double re, double rr) {
  const double A = std::pow(2.457 * std::log(1 / (std::pow(7 / re, 0.9) + 0.27 * rr)), 16);
  const double B = std::pow(37530 / re, 16);
  return 8 * std::pow(std::pow(8 / re, 12) + std::pow(A + B, -1.5), 1.0 / 12);
}

std::string round_number(double v) {
  return short_number(std::round(v), 7);
}

}  // namespace

Water water_at(double t) {
  if (!(t >= 10 && t <= 60))
    throw InputError("coolant temperature " + short_number(t) +
                     " °C is outside 10-60 °C, where SpiralCool knows water's properties");
  Water w;
  const double T = t + 273.15;
  w.viscosity = 3.158e-5 * std::exp(487.6 / (T - 152.1));
  w.density = 1000.09 + 0.025583 * t - 6.43984e-3 * t * t + 2.20914e-5 * t * t * t;
  w.specific_heat = 4212.66 - 2.22923 * t + 0.0459608 * t * t - 2.76656e-4 * t * t * t;
  w.conductivity = 0.55839 + 2.18914e-3 * t - 1.08427e-5 * t * t;
  w.kinematic = w.viscosity / w.density;
  w.prandtl = w.viscosity * w.specific_heat / w.conductivity;
  return w;
}

double straight_friction(double re, double rr) {
  // Churchill below 4000: 64/Re when laminar and continuous through the transition, where a
  // jump at 2300 would make a sized flow depend on which side of it a rounding falls.
  if (re >= kTurbulentRe) return colebrook(re, rr);
  return churchill(re, rr);
}

double critical_reynolds_curved(double delta) {
  return delta > 0 ? kLaminarRe * (1 + 8.6 * std::pow(delta, 0.45)) : kLaminarRe;
}

double curved_friction(double re, double delta, double rr) {
  if (!(delta > 0)) return straight_friction(re, rr);
  if (re < critical_reynolds_curved(delta)) {
    // White 1929: laminar with Dean vortices.
    const double de = re * std::sqrt(delta);
    if (de <= 11.6) return 64 / re;
    const double ratio = 1 / (1 - std::pow(1 - std::pow(11.6 / de, 0.45), 1 / 0.45));
    return 64 / re * ratio;
  }
  // Ito 1959, turbulent, on smooth drawn copper; beyond its range (Re δ² > 300) his ratio
  // (Re δ²)^(1/20) to the straight tube.
  const double rd2 = re * delta * delta;
  if (rd2 <= 300) return 0.304 * std::pow(re, -0.25) + 0.029 * std::sqrt(delta);
  return straight_friction(re, rr) * std::pow(rd2, 0.05);
}

double bend_loss_coefficient(double theta, double bend_ratio, double f) {
  const double s = std::sin(0.5 * theta);
  return f * theta * bend_ratio + (0.10 + 2.4 * f) * s +
         6.6 * f * (std::sqrt(s) + s) / std::pow(bend_ratio, 4 * theta / kPi);
}

FlowResult tube_flow(const TubePath& path, const FlowOptions& o) {
  if (!(o.bore_mm > 0))
    throw InputError("the tube's bore " + short_number(o.bore_mm) + " mm is not > 0");
  const Water w = water_at(o.coolant_temp_c);
  const double d = o.bore_mm * 1e-3, area = 0.25 * kPi * d * d, rr = o.roughness_mm * 1e-3 / d;
  FlowResult r;
  if (o.target_reynolds) {
    if (!(*o.target_reynolds > 0)) throw InputError("target_reynolds is not > 0");
    r.reynolds = *o.target_reynolds;
    r.velocity_m_s = r.reynolds * w.kinematic / d;
    r.flow_lpm = r.velocity_m_s * area * 60000;
  } else {
    if (!(o.flow_lpm > 0)) throw InputError("flow_lpm " + short_number(o.flow_lpm) + " is not > 0");
    r.flow_lpm = o.flow_lpm;
    r.velocity_m_s = o.flow_lpm / 60000 / area;
    r.reynolds = r.velocity_m_s * d / w.kinematic;
  }
  r.dynamic_pressure_pa = 0.5 * w.density * r.velocity_m_s * r.velocity_m_s;
  r.straight_friction = straight_friction(r.reynolds, rr);

  // The tube's straights and arcs, from its LRA table: row i's l is the straight before bend i.
  const LraTable lra = lra_from_path(path);
  const size_t n = path.bends();
  const double discrete = o.discrete_bend_straights * o.bore_mm;
  double straight = 0, coil_pa = 0, bends_pa = 0, coil_tightest = 0;
  for (const LraRow& row : lra.rows) straight += row.l;
  for (size_t i = 0; i < n; ++i) {
    const LraRow& row = lra.rows[i];
    const double theta = row.a * kPi / 180, arc = row.clr * theta;
    const double delta = 0.5 * o.bore_mm / row.clr;
    r.tightest_delta = std::max(r.tightest_delta, delta);
    r.length_mm += arc;
    if (row.l >= discrete && lra.rows[i + 1].l >= discrete) {
      // One bend between long straights: its loss coefficient, which includes the arc's friction.
      ++r.discrete_bends;
      bends_pa += bend_loss_coefficient(theta, row.clr / o.bore_mm, r.straight_friction) *
                  r.dynamic_pressure_pa;
    } else {
      // Part of a coil: curved-pipe friction over the arc, no loss coefficient.
      r.coil_mm += arc;
      coil_tightest = std::max(coil_tightest, delta);
      coil_pa += curved_friction(r.reynolds, delta, rr) * (arc * 1e-3 / d) * r.dynamic_pressure_pa;
    }
  }
  r.straight_mm = straight;
  r.length_mm += straight;
  r.straight_kpa = r.straight_friction * (straight * 1e-3 / d) * r.dynamic_pressure_pa * 1e-3;
  r.coil_kpa = coil_pa * 1e-3;
  r.bends_kpa = bends_pa * 1e-3;
  r.pressure_drop_kpa = r.straight_kpa + r.coil_kpa + r.bends_kpa;

  // The regime by the curved-pipe criterion at the coil's tightest arc (Schmidt), else by the
  // straight tube's.
  r.critical_reynolds = critical_reynolds_curved(coil_tightest);
  r.turbulent_straight = r.reynolds >= kTurbulentRe;
  r.turbulence_limit = std::max(r.critical_reynolds, kTurbulentRe);
  r.turbulent_curved = r.reynolds >= r.turbulence_limit;
  const std::string re = "Re " + round_number(r.reynolds);
  if (coil_tightest == 0)
    r.regime = r.turbulent_straight ? "turbulent: " + re + " >= 4000 (no coil)"
                                    : "not turbulent: " + re + " < 4000 (no coil)";
  else if (r.turbulent_curved)
    r.regime = "turbulent: " + re + " is above the curved-pipe critical Re " +
               round_number(r.critical_reynolds) + " at the tightest turn (Schmidt)";
  else
    r.regime = "laminar with Dean vortices in the turns: " + re +
               " is below the curved-pipe critical Re " + round_number(r.critical_reynolds) +
               " at the tightest turn (Schmidt)" +
               (r.turbulent_straight ? "; turbulent by the straight-pipe rule only" : "");
  return r;
}

}  // namespace spiralcool
