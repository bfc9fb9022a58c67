#include "bending/flow.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"

using namespace spiralcool;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRoughness = 0.0015;  // mm, drawn copper

/// A straight tube of `length` mm.
TubePath straight(double length) {
  TubePath p;
  p.points = {{0, 0, 0}, {length, 0, 0}};
  p.clr = {0, 0};
  return p;
}

/// `turns` turns of a helix (centre-line radius `rho`, pitch `pitch` per turn) as a polygon of
/// `sides` per turn whose bends meet tangent point to tangent point: every arc of the same CLR,
/// no straight between them, a coil.
TubePath helix(double rho, double pitch, int sides, int turns, double* clr) {
  TubePath p;
  const int n = sides * turns;
  for (int k = 0; k <= n; ++k) {
    const double phi = 2 * kPi * k / sides;
    p.points.emplace_back(rho * std::cos(phi), rho * std::sin(phi), pitch * phi / (2 * kPi));
  }
  const double s = (p.points[1] - p.points[0]).norm();
  const double half_tan = half_turn_tan(p.points[0], p.points[1], p.points[2]);
  *clr = 0.5 * s / half_tan * (1 - 1e-9);  // tangent points meet (within rounding)
  p.clr.assign(p.points.size(), *clr);
  p.clr.front() = p.clr.back() = 0;
  return p;
}

}  // namespace

TEST(Flow, WaterAt25CIsTheIapwsTable) {
  const Water w = water_at(25);
  EXPECT_NEAR(w.density, 997.05, 0.05);
  EXPECT_NEAR(w.viscosity, 0.8900e-3, 0.002 * 0.89e-3);
  EXPECT_NEAR(w.kinematic, 0.8927e-6, 0.002 * 0.8927e-6);
  EXPECT_NEAR(w.specific_heat, 4181, 2);
  EXPECT_NEAR(w.conductivity, 0.6065, 0.001);
  EXPECT_NEAR(w.prandtl, 6.14, 0.03);
  EXPECT_THROW(water_at(5), InputError);
  EXPECT_THROW(water_at(70), InputError);
}

TEST(Flow, ThePapersFlowIsRe5034AndItsStraightGradient738PaPerMetre) {
  // 8 mm bore at 1.694 L/min and 25 °C: V = 0.5617 m/s, Re = 5034; Colebrook f = 0.0375 and
  // 738 Pa/m (flow-and-heat.md §7).
  FlowOptions o;
  o.bore_mm = 8;
  o.flow_lpm = 1.694;
  o.coolant_temp_c = 25;
  const FlowResult r = tube_flow(straight(1000), o);
  EXPECT_NEAR(r.velocity_m_s, 0.5617, 0.0005);
  EXPECT_NEAR(r.reynolds, 5034, 5);
  EXPECT_NEAR(r.dynamic_pressure_pa, 157.3, 0.2);
  EXPECT_NEAR(r.straight_friction, 0.0375, 0.0002);
  EXPECT_NEAR(r.pressure_drop_kpa, 0.738, 0.005);
  EXPECT_EQ(r.discrete_bends, 0);
  EXPECT_TRUE(r.turbulent_straight);
  // Sized for a Reynolds number instead: the same flow back.
  o.target_reynolds = 5034;
  EXPECT_NEAR(tube_flow(straight(1000), o).flow_lpm, 1.694, 0.002);
}

TEST(Flow, StraightFrictionIsBlasiusInItsRangeAnd64OverReWhenLaminar) {
  for (double re : {5e3, 2e4, 8e4})
    EXPECT_NEAR(straight_friction(re, 1e-7), 0.3164 * std::pow(re, -0.25),
                0.028 * 0.3164 * std::pow(re, -0.25))
        << re;
  EXPECT_NEAR(straight_friction(1000, 1e-4), 0.064, 1e-5);
  EXPECT_NEAR(straight_friction(500, 1e-4), 0.128, 1e-5);
  // Continuous through the transitional range: Churchill meets Colebrook at 4000 within 2 %.
  EXPECT_NEAR(straight_friction(2299.9, 1e-4), straight_friction(2300.1, 1e-4), 1e-5);
  EXPECT_NEAR(straight_friction(3999.9, 1e-4), straight_friction(4000.1, 1e-4),
              0.02 * straight_friction(4000.1, 1e-4));
}

TEST(Flow, ANinetyDegreeBendsLossCoefficientIsRennelsTable) {
  // 8 mm smooth copper, Re 1e4 (flow-and-heat.md §4): K = 0.30 at R/d 2, 0.34 at R/d 4.
  const double f = straight_friction(1e4, kRoughness / 8);
  EXPECT_NEAR(bend_loss_coefficient(kPi / 2, 2, f), 0.30, 0.01);
  EXPECT_NEAR(bend_loss_coefficient(kPi / 2, 4, f), 0.34, 0.01);
  EXPECT_NEAR(bend_loss_coefficient(kPi / 2, 5, f), 0.38, 0.01);
}

TEST(Flow, CurvedPipesAreLaminarAboveRe5000AndTheirFrictionIsTheNotes) {
  // Schmidt: above 5000 wherever δ > 0.012.
  EXPECT_GT(critical_reynolds_curved(0.013), 5000);
  EXPECT_LT(critical_reynolds_curved(0.011), 5000);
  // At the paper's Re 5034 in 8 mm: D_c 200 (δ 0.04) Re_c ≈ 6947 and White's f = 0.0464;
  // D_c 60 (δ 0.133) Re_c ≈ 10 290 and f = 0.060.
  EXPECT_NEAR(critical_reynolds_curved(0.04), 6947, 20);
  EXPECT_NEAR(curved_friction(5034, 0.04, kRoughness / 8), 0.0464, 0.0005);
  EXPECT_NEAR(critical_reynolds_curved(4.0 / 30), 10290, 30);
  EXPECT_NEAR(curved_friction(5034, 4.0 / 30, kRoughness / 8), 0.060, 0.0012);
  // Turbulent at Re 2e4, Ito's f_c over the smooth straight f_s: 1.22 at δ 0.05, 1.32 at 0.1.
  const double fs = straight_friction(2e4, 1e-7);
  EXPECT_NEAR(curved_friction(2e4, 0.05, 1e-7) / fs, 1.22, 0.03);
  EXPECT_NEAR(curved_friction(2e4, 0.1, 1e-7) / fs, 1.32, 0.03);
}

TEST(Flow, AHelixPaysCurvedFrictionAlongItsCoilAndNoBendLosses) {
  // A helix of centre-line radius ≈ 100 mm in 8 mm bore at the paper's flow: δ ≈ 0.04, below
  // Schmidt's critical Re, laminar with Dean vortices; its gradient is White's f = 0.0464 over
  // d times ρV²/2 = 912 Pa/m, not a sum of per-bend coefficients.
  double clr = 0;
  const TubePath p = helix(100, 20, 72, 3, &clr);
  FlowOptions o;
  o.bore_mm = 8;
  o.flow_lpm = 1.694;
  const FlowResult r = tube_flow(p, o);
  EXPECT_NEAR(clr, 100, 1);
  EXPECT_EQ(r.discrete_bends, 0);
  EXPECT_GT(r.coil_mm, 0.95 * r.length_mm);
  const double delta = 4 / clr;
  EXPECT_NEAR(
      r.coil_kpa / (r.coil_mm * 1e-3),
      curved_friction(r.reynolds, delta, kRoughness / 8) / 0.008 * r.dynamic_pressure_pa * 1e-3,
      1e-9);
  EXPECT_NEAR(r.coil_kpa / (r.coil_mm * 1e-3), 0.912, 0.015);
  EXPECT_FALSE(r.turbulent_curved);
  EXPECT_TRUE(r.turbulent_straight);
  EXPECT_NE(r.regime.find("laminar with Dean vortices"), std::string::npos) << r.regime;
  EXPECT_NE(r.regime.find("straight-pipe rule only"), std::string::npos) << r.regime;
}

TEST(Flow, ABendBetweenLongStraightsIsOneLossCoefficient) {
  // An L of two 500 mm legs and a 90° bend of CLR 40 in 10 mm bore: one discrete bend priced by
  // Rennels' K (which includes the arc's friction), the straights by f_s, no coil.
  TubePath p;
  p.points = {{0, 0, 0}, {540, 0, 0}, {540, 540, 0}};
  p.clr = {0, 40, 0};
  FlowOptions o;
  o.bore_mm = 10;
  o.flow_lpm = 6;
  const FlowResult r = tube_flow(p, o);
  EXPECT_EQ(r.discrete_bends, 1);
  EXPECT_EQ(r.coil_mm, 0);
  EXPECT_NEAR(r.straight_mm, 1000, 1e-9);
  EXPECT_NEAR(r.bends_kpa,
              bend_loss_coefficient(kPi / 2, 4, r.straight_friction) * r.dynamic_pressure_pa * 1e-3,
              1e-12);
  EXPECT_NEAR(r.pressure_drop_kpa, r.straight_kpa + r.bends_kpa, 1e-12);
}

TEST(Flow, ImpossibleInputsAreRefused) {
  FlowOptions o;
  o.bore_mm = 0;
  EXPECT_THROW(tube_flow(straight(100), o), InputError);
  o.bore_mm = 8;
  o.flow_lpm = 0;
  EXPECT_THROW(tube_flow(straight(100), o), InputError);
}
