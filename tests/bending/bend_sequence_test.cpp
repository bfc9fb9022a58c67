#include "bending/bend_sequence.h"

#include <gtest/gtest.h>

#include <cmath>

#include "bending/arc_fit.h"
#include "tests/bending/test_axes.h"

namespace spiralcool {
namespace {

// A flat spiral of a mould's size: r from 40 to 160 mm, 20 mm pitch, 12 mm tube (8 mm between
// the walls of neighbouring turns), bent free-form.
constexpr double kPitch = 20, kOd = 12;

TubePath flat_spiral(bool inner_first) {
  std::vector<Vec3> axis = test::archimedes(40, kPitch / (2 * M_PI), 6, 1.0);
  if (!inner_first) std::reverse(axis.begin(), axis.end());
  FreeformOptions o;
  o.min_clr_mm = 30;
  o.tolerance_mm = 0.3;
  return fit_freeform(axis, o).path;
}

TubePath helix(double radius, double pitch, double turns) {
  std::vector<Vec3> axis;
  for (double t = 0; t <= turns * 2 * M_PI; t += 1.0 / radius)
    axis.emplace_back(radius * std::cos(t), radius * std::sin(t), pitch * t / (2 * M_PI));
  FreeformOptions o;
  o.min_clr_mm = 30;
  o.tolerance_mm = 0.3;
  return fit_freeform(axis, o).path;
}

BendSequenceOptions tube() {
  BendSequenceOptions o;
  o.od_mm = kOd;
  return o;
}

TEST(BendSequence, AFlatSpiralBentFromItsInnerEndOutwardStaysClearOfTheStock) {
  const BendSequenceResult r = bend_sequence(flat_spiral(true), true, tube());
  EXPECT_TRUE(r.clear);
  // The nearest the bent turns come to the stock is the next turn in: a pitch less one OD of wall
  // to wall at most, and never below zero.
  EXPECT_GE(r.gap_mm, 0.0);
  EXPECT_LE(r.gap_mm, kPitch - kOd + 0.5);
}

TEST(BendSequence, AFlatSpiralBentFromItsOuterEndSweepsItsFirstTurnThroughTheStock) {
  const TubePath path = flat_spiral(true);
  // The same tube bent from its outer end (the path's end).
  const BendSequenceResult r = bend_sequence(path, false, tube());
  EXPECT_FALSE(r.clear);
  EXPECT_LT(r.gap_mm, 0.0);
  EXPECT_EQ(r.to, "the stock");
  // The stock, tangent to the second turn (r ≈ 140 mm), meets the finished outer turn once the
  // head has gone most of the way round: between 300° and 360° of the outer turn's 1000 mm.
  const double outer_turn = 2 * M_PI * 150;
  EXPECT_GT(r.head_at_mm, 300.0 / 360.0 * outer_turn);
  EXPECT_LT(r.head_at_mm, outer_turn);
  // What it meets is on the outer turn.
  EXPECT_GT(std::hypot(r.at.x(), r.at.y()), 140.0);
  EXPECT_GE(r.bend, 1);
  // A path written outer end first gives the same answer from its start.
  const BendSequenceResult same = bend_sequence(flat_spiral(false), true, tube());
  EXPECT_FALSE(same.clear);
}

TEST(BendSequence, AutoPicksTheInnerEndWhicheverWayThePathRuns) {
  for (bool inner_first : {true, false}) {
    const BendEndChoice c = choose_bend_end(flat_spiral(inner_first), BendFrom::kAuto, tube());
    EXPECT_EQ(c.from_start, inner_first);
    EXPECT_TRUE(c.check.pass);
    EXPECT_EQ(c.check.name, "bend_sequence");
  }
  // Asked for the outer end, the check fails and names the bend.
  const BendEndChoice c = choose_bend_end(flat_spiral(true), BendFrom::kEnd, tube());
  EXPECT_FALSE(c.from_start);
  EXPECT_FALSE(c.check.pass);
  EXPECT_GE(c.check.bend, 1);
  ASSERT_TRUE(c.check.at.has_value());
  EXPECT_EQ(c.check.to, "the stock");
}

TEST(BendSequence, AHelixBendsFromEitherEnd) {
  // Each finished coil sits a pitch behind the head along the axis: 25 mm of pitch leaves
  // 25 − 12 = 13 mm between walls.
  const TubePath h = helix(60, 25, 4);
  for (bool from_start : {true, false}) {
    const BendSequenceResult r = bend_sequence(h, from_start, tube());
    EXPECT_TRUE(r.clear) << from_start;
    EXPECT_GT(r.gap_mm, 10.0) << from_start;
  }
}

TEST(BendSequence, TheHeadsEnvelopeCatchesTheCoilBesideIt) {
  // A head of 30 mm radius reaching 50 mm back along the stock needs 36 mm from the centre line
  // of the coil beside it, which is only a pitch (25 mm) away.
  BendSequenceOptions o = tube();
  o.head_radius_mm = 30;
  o.head_length_mm = 50;
  const BendSequenceResult r = bend_sequence(helix(60, 25, 4), true, o);
  EXPECT_FALSE(r.clear);
  EXPECT_EQ(r.to, "the bending head");
  EXPECT_LT(r.gap_mm, 0.0);
  EXPECT_GT(r.gap_mm, 25.0 - 36.0 - 1.0);
  // A slimmer head of 15 mm needs 21 mm, less than the pitch: it passes.
  o.head_radius_mm = 15;
  EXPECT_TRUE(bend_sequence(helix(60, 25, 4), true, o).clear);
}

TEST(BendSequence, TheStockBehindTheHeadIncludesTheAllowanceAtTheFarEnd) {
  // Bent from its start, the tube's last straight runs down x = 100 towards its first straight,
  // which crosses that line 50 mm beyond the tube's end. The stock behind the head is the rest of
  // the tube — it stops 50 mm short — plus the tail allowance: 200 mm of it reaches across.
  TubePath p;
  p.points = {Vec3(150, -100, 0), Vec3(50, -100, 0), Vec3(50, 100, 0), Vec3(100, 100, 0),
              Vec3(100, -50, 0)};
  p.clr = {0, 20, 20, 20, 0};
  BendSequenceOptions o = tube();
  EXPECT_TRUE(bend_sequence(p, true, o).clear);
  o.tail_mm = 200;
  const BendSequenceResult r = bend_sequence(p, true, o);
  EXPECT_FALSE(r.clear);
  EXPECT_EQ(r.to, "the stock");
  EXPECT_EQ(r.bend, 3);
  EXPECT_NEAR(r.at.y(), -100.0, 1e-6);  // on the first straight
  // The grip allowance is at the other end: bent from the start it is not behind the head.
  o.tail_mm = 0;
  o.grip_mm = 200;
  EXPECT_TRUE(bend_sequence(p, true, o).clear);
}

TEST(BendSequence, AStraightOrSingleBendTubeIsAlwaysClear) {
  TubePath p;
  p.points = {Vec3(0, 0, 0), Vec3(100, 0, 0), Vec3(100, 100, 0)};
  p.clr = {0, 40, 0};
  for (bool from_start : {true, false}) {
    const BendSequenceResult r = bend_sequence(p, from_start, tube());
    EXPECT_TRUE(r.clear);
    EXPECT_DOUBLE_EQ(r.gap_mm, kOd);  // nothing comes within one OD
    EXPECT_TRUE(r.to.empty());
  }
}

}  // namespace
}  // namespace spiralcool
