#include "bending/arc_fit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "tests/bending/test_axes.h"

using namespace spiralcool;

namespace {

/// Helix of radius R and rise c per radian, sampled every `step` mm of arc.
std::vector<Vec3> helix(double R, double c, double turns, double step) {
  const double speed = std::hypot(R, c);
  std::vector<Vec3> p;
  for (double s = 0; s <= turns * 2 * M_PI * speed; s += step) {
    const double t = s / speed;
    p.emplace_back(R * std::cos(t), R * std::sin(t), c * t);
  }
  return p;
}

/// Places where the fitted tube breaks the bender's limits: bends below min_clr, straights between
/// bends below min_straight, and a deviation over the tolerance.
int broken_limits(const TubeFit& f, const FreeformOptions& o) {
  int n = f.max_deviation_mm > o.tolerance_mm ? 1 : 0;
  for (size_t i = 1; i <= f.path.bends(); ++i) n += f.path.clr[i] < o.min_clr_mm - 1e-9;
  for (size_t i = 1; i + 1 < f.lra.rows.size(); ++i)
    n += f.lra.rows[i].l < o.min_straight_mm - 1e-9;
  return n;
}

}  // namespace

TEST(ArcFit, HelixGetsItsOwnRadiusWithinTolerance) {
  // Curvature radius of a helix: (R² + c²) / R.
  const double R = 60, c = 20 / (2 * M_PI);
  const double rho = (R * R + c * c) / R;
  FreeformOptions o;
  o.min_clr_mm = 36;
  o.tolerance_mm = 0.5;
  const TubeFit f = fit_freeform(helix(R, c, 3, 1.0), o);
  EXPECT_EQ(broken_limits(f, o), 0);
  EXPECT_LE(f.max_deviation_mm, 0.5);
  ASSERT_GT(f.path.bends(), 10u);
  // Interior bends (not the two at the ends, whose arcs take a whole end straight).
  for (size_t i = 2; i + 1 < f.path.bends(); ++i) EXPECT_NEAR(f.path.clr[i], rho, 0.05 * rho) << i;
  ::testing::Test::RecordProperty("bends_per_m", std::to_string(f.bends_per_m()));
}

TEST(ArcFit, PlanarSpiralFollowsItsCurvature) {
  const double a = 40, b = 20 / (2 * M_PI);
  FreeformOptions o;
  o.min_clr_mm = 30;
  const TubeFit f = fit_freeform(test::archimedes(a, b, 4, 1.0), o);
  EXPECT_EQ(broken_limits(f, o), 0);
  EXPECT_LE(f.max_deviation_mm, o.tolerance_mm);
  // Curvature of r = a + bθ: (r² + 2b²) / (r² + b²)^(3/2); compare at each bend's point.
  for (size_t i = 2; i + 1 < f.path.bends(); ++i) {
    const Vec3& x = f.path.points[i];
    const double r = x.head<2>().norm();
    const double rho = std::pow(r * r + b * b, 1.5) / (r * r + 2 * b * b);
    EXPECT_NEAR(f.path.clr[i], rho, 0.06 * rho) << i;
    EXPECT_GE(f.path.clr[i], o.min_clr_mm);
  }
  // Planar: every bend plane the same, so every rotation is 0 (or ±180 for an S).
  for (size_t i = 1; i + 1 < f.lra.rows.size(); ++i) EXPECT_NEAR(f.lra.rows[i].r, 0.0, 1e-6) << i;
}

TEST(ArcFit, BadAxesAreRefused) {
  const FreeformOptions o;
  EXPECT_THROW(fit_freeform({{0, 0, 0}}, o), InputError);
  EXPECT_THROW(fit_freeform({{0, 0, 0}, {10, 0, 0}, {10, 0, 0}, {20, 5, 0}}, o), InputError);
  EXPECT_THROW(fit_freeform({{0, 0, 0}, {10, 0, 0}, {0, 0, 0}}, o), InputError);
  EXPECT_THROW(fit_freeform({{0, 0, 0}, {std::nan(""), 0, 0}}, o), InputError);
}

namespace {

/// A straight of `lead` mm along +x, an arc of radius r turning `angle` in the xy plane, and a
/// straight of `lead` mm on; a sine ripple of `ripple` mm across the path, `wavelength` long (the
/// kinks a faceted surface leaves), when given. Sampled every `step` mm.
std::vector<Vec3> straight_arc_straight(double lead, double r, double angle, double step,
                                        double ripple = 0, double wavelength = 10) {
  std::vector<Vec3> p;
  const double total = 2 * lead + r * angle;
  for (double s = 0; s <= total + 1e-9; s += step) {
    Vec3 q, n;
    if (s < lead) {
      q = {s, 0, 0}, n = {0, 1, 0};
    } else if (s < lead + r * angle) {
      const double t = (s - lead) / r;
      q = {lead + r * std::sin(t), r * (1 - std::cos(t)), 0}, n = {-std::sin(t), std::cos(t), 0};
    } else {
      const double u = s - lead - r * angle;
      const Vec3 end(lead + r * std::sin(angle), r * (1 - std::cos(angle)), 0);
      q = end + u * Vec3(std::cos(angle), std::sin(angle), 0);
      n = {-std::sin(angle), std::cos(angle), 0};
    }
    p.push_back(q + ripple * std::sin(2 * M_PI * s / wavelength) * n);
  }
  return p;
}

}  // namespace

TEST(ArcFit, AnArcAHairTighterThanTheBenderIsBentAtItsRadiusWithinTolerance) {
  // 4 % tighter than min_clr over 60°: an arc of min_clr lies within 0.1 mm of it, so no bend of
  // the tube needs to be tighter than the bender can make.
  FreeformOptions o;
  o.min_clr_mm = 30;
  const TubeFit f = fit_freeform(straight_arc_straight(60, 0.96 * o.min_clr_mm, M_PI / 3, 0.5), o);
  EXPECT_EQ(broken_limits(f, o), 0);
  EXPECT_LE(f.max_deviation_mm, o.tolerance_mm);
  ASSERT_GT(f.path.bends(), 0u);
  EXPECT_GE(f.lra.min_clr_mm, o.min_clr_mm - 1e-9);
}

TEST(ArcFit, AMeshRippleOnABendableArcMakesNoTightBends) {
  // A 36 mm arc with a ±0.3 mm ripple 16 mm long — locally tighter than 22 mm, as an axis laid on
  // a faceted offset surface is — fits within 0.5 mm at the bender's 30 mm. (Fitted closely, its
  // arcs crowd each other down to 20 mm.)
  FreeformOptions o;
  o.min_clr_mm = 30;
  const TubeFit f = fit_freeform(straight_arc_straight(60, 36, M_PI / 2, 0.5, 0.3, 16), o);
  EXPECT_EQ(broken_limits(f, o), 0);
  EXPECT_LE(f.max_deviation_mm, o.tolerance_mm);
}
