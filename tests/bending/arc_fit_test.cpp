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
