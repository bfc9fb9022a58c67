#include "bending/rotary_fit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "bending/tube_design.h"
#include "core/errors.h"
#include "core/geometry.h"
#include "tests/bending/test_axes.h"

using namespace spiralcool;

namespace {}  // namespace

// An axis a rotary-draw bender made — straights and arcs of the die's radius, in three planes —
// is fitted as itself: one bend per die arc, at the die's radius, on the original intersection
// points, every straight above the clamp, nothing reported.
TEST(RotaryFit, ADieBentAxisComesBackAsItself) {
  TubePath made;
  made.points = {{0, 0, 0}, {200, 0, 0}, {200, 150, 0}, {200, 150, 120}, {50, 150, 120}};
  made.clr = {0, 36, 36, 36, 0};
  const LraTable made_lra = lra_from_path(made);
  const std::vector<Vec3> axis = sample_path(made, made_lra, 0.5);
  RotaryOptions o;  // one 36 mm die, clamp 36 mm, tolerance 0.5 mm
  const TubeFit fit = fit_rotary(axis, o);
  ASSERT_EQ(fit.path.bends(), 3u);
  for (size_t i = 1; i <= 3; ++i) {
    EXPECT_DOUBLE_EQ(fit.path.clr[i], 36.0);
    EXPECT_LT((fit.path.points[i] - made.points[i]).norm(), 0.05) << i;
    EXPECT_NEAR(fit.lra.rows[i - 1].a, 90.0, 0.1) << i;
    EXPECT_NEAR(fit.lra.rows[i - 1].l, made_lra.rows[i - 1].l, 0.1) << i;
  }
  EXPECT_LE(fit.max_deviation_mm, 0.01);
  for (size_t i = 1; i + 1 < fit.lra.rows.size(); ++i) EXPECT_GE(fit.lra.rows[i].l, 36.0);
}

// A spiral of turns 60 to 150 mm in radius cannot be rotary-drawn within 0.5 mm on a 36 mm die
// with a 36 mm clamp (chords of √(8ρε) ≈ 16–25 mm): the fit holds the tolerance, every straight
// below the clamp is reported at its place on the tube, and the alternatives name the freeform
// process, which can make it.
TEST(RotaryFit, ASpiralIsReportedInfeasibleWithPlacesAndAlternatives) {
  const std::vector<Vec3> axis = test::archimedes(60.0, 90.0 / (2 * M_PI * 3), 3.0, 1.0);
  TubeOptions o;
  o.process = BendProcess::kRotaryDraw;
  const TubeDesign t = design_tube(axis, o);
  EXPECT_FALSE(t.pass());
  EXPECT_LE(t.fit.max_deviation_mm, 0.5);
  int places = 0;
  for (const Check& c : t.checks) {
    if (c.name != "tube_min_straight" || !c.at) continue;
    ++places;
    EXPECT_FALSE(c.pass);
    EXPECT_LT(c.value, 36.0);
    EXPECT_EQ(c.limit, 36.0);
    EXPECT_LT(point_polyline_distance(*c.at, axis), 2.0);  // the middle of a chord, near the axis
  }
  EXPECT_GT(places, 10);
  for (size_t i = 1; i <= t.fit.path.bends(); ++i) EXPECT_DOUBLE_EQ(t.fit.path.clr[i], 36.0);
  bool freeform = false;
  for (const TubeAlternative& a : t.alternatives) {
    freeform = freeform || a.change == "process";
    EXPECT_FALSE(a.text.empty());
  }
  EXPECT_TRUE(freeform);
}

TEST(RotaryFit, BadOptionsAreRefused) {
  const std::vector<Vec3> axis = {{0, 0, 0}, {100, 0, 0}, {100, 100, 0}};
  RotaryOptions o;
  o.dies_mm = {};
  EXPECT_THROW(fit_rotary(axis, o), InputError);
  o.dies_mm = {-5};
  EXPECT_THROW(fit_rotary(axis, o), InputError);
  o.dies_mm = {36};
  EXPECT_THROW(fit_rotary({{0, 0, 0}, {0, 0, 0}, {1, 0, 0}}, o), InputError);
}
