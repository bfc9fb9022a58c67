#include "bending/block_fit.h"

#include <gtest/gtest.h>

namespace spiralcool {
namespace {

// By value: the tests pass it temporaries.
Check named(const std::vector<Check>& checks, const std::string& name) {
  for (const Check& c : checks)
    if (c.name == name) return c;
  throw std::runtime_error("no check " + name);
}

BlockFitOptions cube() {
  BlockFitOptions o;
  o.block = {0, 0, 0, 100, 100, 100};
  return o;
}

TubePath path(std::vector<Vec3> points, double clr) {
  TubePath p;
  p.points = std::move(points);
  p.clr.assign(p.points.size(), clr);
  p.clr.front() = p.clr.back() = 0;
  return p;
}

TEST(BlockFit, EndsThatLeaveSquareThroughTheirStraightsFitTheirFittings) {
  // In through +x, one bend, out through +z: 25 mm of straight beyond each face.
  const TubePath p = path({{125, 50, 50}, {50, 50, 50}, {50, 50, 125}}, 20);
  const std::vector<Check> c = block_fit_checks("core-1", p, cube());
  const Check in = named(c, "inlet_fitting");
  EXPECT_TRUE(in.pass);
  EXPECT_NEAR(in.value, 25.0, 1e-6);
  EXPECT_EQ(in.to, "the +x face");
  ASSERT_TRUE(in.at.has_value());
  EXPECT_NEAR((*in.at - Vec3(100, 50, 50)).norm(), 0.0, 1e-6);
  EXPECT_EQ(in.channel, "core-1");
  const Check out = named(c, "outlet_fitting");
  EXPECT_TRUE(out.pass);
  EXPECT_EQ(out.to, "the +z face");
  EXPECT_TRUE(named(c, "tube_in_block").pass);
  EXPECT_NEAR(named(c, "tube_in_block").value, 0.0, 1e-9);
  EXPECT_FALSE(named(c, "tube_in_block").at.has_value());
  // Too short a straight for a 30 mm fitting.
  BlockFitOptions longer = cube();
  longer.fitting_length_mm = 30;
  EXPECT_FALSE(named(block_fit_checks("core-1", p, longer), "inlet_fitting").pass);
}

TEST(BlockFit, AnEndOffSquareIsRefusedWithItsAngle) {
  // The inlet straight runs 10 mm across in 75 mm: atan(10/75) = 7.59° off the face's normal.
  const TubePath p = path({{125, 60, 50}, {50, 50, 50}, {50, 50, 125}}, 20);
  const TubeEndFit f = tube_end_fit(p, false, cube());
  EXPECT_EQ(f.face, "+x");
  EXPECT_NEAR(f.off_square_deg, std::atan(10.0 / 75.0) * 180 / M_PI, 1e-6);
  EXPECT_FALSE(f.ok);
  const Check in = named(block_fit_checks("c", p, cube()), "inlet_fitting");
  EXPECT_FALSE(in.pass);
  EXPECT_EQ(in.value, 0.0);
  EXPECT_NE(in.to.find("7.59° off square"), std::string::npos) << in.to;
}

TEST(BlockFit, AnEndThatLeavesInABendAndBendsOutsideIsRefused) {
  // The bend's tangent point lies 20 mm beyond the +x face: the arc crosses the face.
  const TubePath p = path({{140, 50, 50}, {90, 50, 50}, {90, 50, 125}}, 30);
  const TubeEndFit f = tube_end_fit(p, false, cube());
  EXPECT_TRUE(f.in_bend);
  EXPECT_GT(f.bent_outside_mm, 20.0);
  EXPECT_FALSE(f.ok);
  const Check in = named(block_fit_checks("c", p, cube()), "inlet_fitting");
  EXPECT_FALSE(in.pass);
  EXPECT_NE(in.to.find("in a bend"), std::string::npos) << in.to;
  EXPECT_NE(in.to.find("bent outside the block"), std::string::npos) << in.to;
}

TEST(BlockFit, ATubeThatDipsOutOfTheBlockBetweenItsEndsIsFoundWhere) {
  // A U below the block's bottom face, 20 mm beyond it.
  const TubePath p =
      path({{125, 50, 50}, {30, 50, 50}, {30, 50, -20}, {70, 50, -20}, {70, 50, 125}}, 10);
  const Check c = named(block_fit_checks("cavity-2", p, cube()), "tube_in_block");
  EXPECT_FALSE(c.pass);
  EXPECT_NEAR(c.value, 20.0, 1e-6);
  EXPECT_EQ(c.to, "beyond the -z face");
  ASSERT_TRUE(c.at.has_value());
  EXPECT_NEAR(c.at->z(), -20.0, 1e-6);
}

TEST(BlockFit, AnEndInsideTheBlockHasNoFitting) {
  const TubePath p = path({{80, 50, 50}, {50, 50, 50}, {50, 50, 125}}, 10);
  const Check in = named(block_fit_checks("c", p, cube()), "inlet_fitting");
  EXPECT_FALSE(in.pass);
  EXPECT_NE(in.to.find("stays inside"), std::string::npos);
  ASSERT_TRUE(in.at.has_value());
  EXPECT_NEAR((*in.at - Vec3(80, 50, 50)).norm(), 0.0, 1e-9);  // at the end itself
}

TEST(BlockFit, TheWallMustStayInsideNotOnlyTheCentreLine) {
  // A U whose centre line runs 2 mm above the bottom face: a 12 mm tube's wall is 4 mm through
  // it; a 4 mm tube's stays inside.
  const TubePath p =
      path({{125, 50, 50}, {30, 50, 50}, {30, 50, 2}, {70, 50, 2}, {70, 50, 125}}, 10);
  BlockFitOptions o = cube();
  o.od_mm = 12;
  const Check c = named(block_fit_checks("c", p, o), "tube_in_block");
  EXPECT_FALSE(c.pass);
  EXPECT_NEAR(c.value, 4.0, 1e-6);
  EXPECT_EQ(c.to, "beyond the -z face");
  o.od_mm = 4;
  EXPECT_TRUE(named(block_fit_checks("c", p, o), "tube_in_block").pass);
}

}  // namespace
}  // namespace spiralcool
