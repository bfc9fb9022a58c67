#include "core/mold/design_rules.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"

using namespace spiralcool;

namespace {

DesignRuleOptions helmet() {
  DesignRuleOptions o;
  o.mold = *find_mold_material("P20");
  o.plastic = *find_plastic("ABS");
  o.wall_mm = 2.5;
  o.cycle_s = 20.0;
  o.bore_mm = 10.0;
  return o;
}

}  // namespace

TEST(DesignRules, P20AtTwentySecondsDiffusesTwelvePointSevenMillimetres) {
  // Paper §5.1: l_m = 12.7 mm for P20 at t = 20 s: √(20 · 29 / (7800 · 460)) m.
  const DesignRules r = design_rules(helmet());
  EXPECT_NEAR(r.diffusion_depth_mm, 12.7, 0.05);
  EXPECT_NEAR(r.depth_mm, 0.9 * r.diffusion_depth_mm, 1e-12);  // the 10 % reduction
  EXPECT_EQ(r.depth_from.rfind("derived", 0), 0u);
}

TEST(DesignRules, HelmetCaseMeetsTheTenDegreeCriterion) {
  // ABS in P20, 2.5 mm wall, t = 20 s, D = 10, l_m = 12.7, W = 20: Eq. 1 gives 2.59 °C.
  DesignRuleOptions o = helmet();
  o.depth_mm = 12.7;
  o.pitch_mm = 20.0;
  const DesignRules r = design_rules(o);
  EXPECT_NEAR(r.l_a_mm, 7.70, 0.005);
  EXPECT_NEAR(r.l_b_mm, 11.16, 0.005);
  EXPECT_NEAR(r.delta_t, 2.59, 0.005);
  EXPECT_EQ(r.depth_from, "given");
  EXPECT_EQ(r.pitch_from, "given");
  EXPECT_NEAR(mold_surface_delta_t(o.mold, o.plastic, 2.5, 20.0, 10.0, 12.7, 20.0), r.delta_t,
              1e-12);
}

TEST(DesignRules, CoverCaseMeetsTheTenDegreeCriterion) {
  // PP in P20, 2 mm wall, D = 8, l_m = 11.0, W = 21.4, t = 14.97 s (√(tK/ρc) = 11.0 mm): 2.57 °C.
  DesignRuleOptions o;
  o.mold = *find_mold_material("p20");
  o.plastic = *find_plastic("polypropylene");
  o.wall_mm = 2.0;
  o.cycle_s = 14.97;
  o.bore_mm = 8.0;
  o.depth_reduction = 0.0;
  o.pitch_mm = 21.4;
  const DesignRules r = design_rules(o);
  EXPECT_NEAR(r.depth_mm, 11.0, 0.005);
  EXPECT_NEAR(r.delta_t, 2.57, 0.005);
}

TEST(DesignRules, AutomaticPitchIsTheTighterOfTheTwoBounds) {
  // Helmet: Eq. 1 allows W ≈ 45 mm at 10 °C, more than 3·D = 30: the cap is active.
  DesignRules r = design_rules(helmet());
  EXPECT_NEAR(r.pitch_mm, 30.0, 1e-12);
  EXPECT_EQ(r.pitch_from, "derived: max_pitch (bores)");
  EXPECT_GT(r.pitch_delta_t_mm, 30.0);
  EXPECT_LT(r.delta_t, 10.0);
  // At 2 °C the temperature bound is the tighter one, and Eq. 1 sits exactly on it.
  DesignRuleOptions o = helmet();
  o.max_delta_t = 2.0;
  r = design_rules(o);
  EXPECT_EQ(r.pitch_from, "derived: max_delta_t");
  EXPECT_NEAR(r.delta_t, 2.0, 1e-9);
  EXPECT_LT(r.pitch_mm, 30.0);
  // A slightly larger pitch would break it: W is the largest.
  EXPECT_GT(mold_surface_delta_t(o.mold, o.plastic, o.wall_mm, o.cycle_s, o.bore_mm, r.depth_mm,
                                 r.pitch_mm + 0.01),
            2.0);
}

TEST(DesignRules, BadInputsAreRefused) {
  DesignRuleOptions o = helmet();
  o.cycle_s = 0;
  EXPECT_THROW(design_rules(o), InputError);
  o = helmet();
  o.bore_mm = std::nan("");
  EXPECT_THROW(design_rules(o), InputError);
  o = helmet();
  o.plastic = *find_plastic("PC");  // no sourced ejection temperature
  EXPECT_THROW(design_rules(o), InputError);
  o.plastic.eject_temp = 127.0;
  EXPECT_NO_THROW(design_rules(o));
  o = helmet();
  o.depth_mm = 4.0;  // less than D/2 = 5: breaks through
  EXPECT_THROW(design_rules(o), DesignError);
  o = helmet();
  o.pitch_mm = 8.0;  // less than the bore
  EXPECT_THROW(design_rules(o), InputError);
}
