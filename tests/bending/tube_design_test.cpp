#include "bending/tube_design.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/bending/test_axes.h"

using namespace spiralcool;

TEST(TubeDesign, TurnsTighterThanTheSmallestRadiusAreReportedWhereTheyAre) {
  // A spiral whose inner turns have radii below 50 mm, with min_clr 50: every such bend is listed
  // at its own intersection point, on the inner turns only.
  TubeOptions o;
  o.fit = FreeformOptions{50.0, 0.0, 0.5};
  const TubeFit f = fit_freeform(test::archimedes(20, 20 / (2 * M_PI), 4, 1.0), o.fit);
  const std::vector<Check> checks = tube_checks(f, o);
  EXPECT_FALSE(all_pass(checks));
  int places = 0;
  for (const Check& c : checks) {
    if (c.name != "tube_min_clr" || !c.at) continue;
    ++places;
    EXPECT_FALSE(c.pass);
    EXPECT_LT(c.value, 50.0);
    EXPECT_EQ(c.limit, 50.0);
    ASSERT_GT(c.bend, 0);
    EXPECT_EQ(*c.at, f.path.points[static_cast<size_t>(c.bend)]);
    EXPECT_DOUBLE_EQ(c.value, f.path.clr[static_cast<size_t>(c.bend)]);
    EXPECT_LT(c.at->head<2>().norm(), 60.0);  // inner turns only
  }
  int tight = 0;
  for (size_t i = 1; i <= f.path.bends(); ++i) tight += f.path.clr[i] < 50.0 - 1e-9;
  EXPECT_EQ(places, tight);
  EXPECT_GT(places, 0);
}

TEST(TubeDesign, AFeasibleHelixPassesEveryCheck) {
  const double R = 60, c = 20 / (2 * M_PI);
  std::vector<Vec3> axis;
  for (double t = 0; t <= 3 * 2 * M_PI; t += 1.0 / std::hypot(R, c))
    axis.emplace_back(R * std::cos(t), R * std::sin(t), c * t);
  TubeOptions o;  // 12 mm tube, min_clr 36, tolerance 0.5
  const TubeDesign t = design_tube(axis, o);
  EXPECT_TRUE(t.pass());
  EXPECT_TRUE(t.alternatives.empty());
  for (const Check& k : t.checks) EXPECT_FALSE(k.at.has_value()) << k.name;
}

TEST(TubeDesign, BendRadiusIsTheFreeformMinimumOrTheSmallestDie) {
  TubeOptions o;
  o.fit.min_clr_mm = 36;
  EXPECT_EQ(bend_radius_mm(o), 36.0);
  o.process = BendProcess::kRotaryDraw;
  o.rotary.dies_mm = {48, 30, 60};
  EXPECT_EQ(bend_radius_mm(o), 30.0);
}

// A 150° bend of radius 20 split at max 90°: two bends of 75° on the same arc, back to back, whose
// tube has the same cut length (the arc is the same; the straights around it unchanged).
TEST(TubeDesign, LargeBendsAreSplitOnTheSameArc) {
  const double a = 150.0 * M_PI / 180.0, r = 20;
  TubePath p;
  p.points = {{-100, 0, 0}, {0, 0, 0}, {100 * std::cos(a), 100 * std::sin(a), 0}};
  p.clr = {0, r, 0};
  const LraTable before = lra_from_path(p);
  ASSERT_EQ(before.rows.size(), 2u);
  EXPECT_NEAR(before.rows[0].a, 150.0, 1e-9);
  const TubePath q = split_large_bends(p, 90.0);
  ASSERT_EQ(q.bends(), 2u);
  const LraTable after = lra_from_path(q);
  ASSERT_EQ(after.rows.size(), 3u);
  EXPECT_NEAR(after.rows[0].a, 75.0, 1e-9);
  EXPECT_NEAR(after.rows[1].a, 75.0, 1e-9);
  EXPECT_NEAR(after.rows[1].l, 0.0, 1e-9);  // back to back
  EXPECT_NEAR(after.rows[1].r, 0.0, 1e-9);  // in the same plane
  EXPECT_DOUBLE_EQ(q.clr[1], r);
  EXPECT_DOUBLE_EQ(q.clr[2], r);
  EXPECT_NEAR(after.cut_length_mm, before.cut_length_mm, 1e-9);
  EXPECT_NEAR(after.rows[0].l, before.rows[0].l, 1e-9);
  EXPECT_NEAR(after.rows[2].l, before.rows[1].l, 1e-9);
  // A bend within the limit is kept as it is.
  const TubePath same = split_large_bends(p, 160.0);
  EXPECT_EQ(same.points, p.points);
}

TEST(TubeDesign, MaxAngleIsHonouredByTheDesign) {
  // A planar spiral whose fitted bends include some above 10°: with max_angle 10, none is left
  // above it and the cut length is unchanged.
  const std::vector<Vec3> axis = test::archimedes(60, 20 / (2 * M_PI), 2, 1.0);
  TubeOptions o;
  const TubeDesign free = design_tube(axis, o);
  double largest = 0;
  for (const LraRow& row : free.fit.lra.rows) largest = std::max(largest, row.a);
  ASSERT_GT(largest, 10.0);
  o.max_angle_deg = 10;
  const TubeDesign capped = design_tube(axis, o);
  for (const LraRow& row : capped.fit.lra.rows) EXPECT_LE(row.a, 10.0 + 1e-9);
  EXPECT_GT(capped.fit.path.bends(), free.fit.path.bends());
  EXPECT_NEAR(capped.fit.lra.cut_length_mm, free.fit.lra.cut_length_mm, 1e-6);
}

TEST(TubeDesign, AlternativesCountTheBendsTheLegsAdd) {
  // An alternative fitted to the axis alone promises its bends; once legs add two bends to the
  // tube, it promises two more: the tube it would make.
  TubeDesign t;
  t.fit.path.points = {Vec3(0, 0, 0), Vec3(100, 0, 0), Vec3(100, 100, 0)};
  t.fit.path.clr = {0, 36, 0};
  t.alternatives.push_back({"process", 0, "free-form", 10, 0.2});
  TubePath with_legs;
  with_legs.points = {Vec3(0, -100, 0), Vec3(0, 0, 0), Vec3(100, 0, 0), Vec3(100, 100, 0),
                      Vec3(200, 100, 0)};
  with_legs.clr = {0, 36, 36, 36, 0};
  replace_path(t, with_legs, TubeOptions());
  EXPECT_EQ(t.fit.path.bends(), 3u);
  EXPECT_EQ(t.alternatives[0].bends, 12u);
}
