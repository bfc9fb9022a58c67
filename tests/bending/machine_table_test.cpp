#include "bending/machine_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/errors.h"

using namespace spiralcool;

TEST(MachineTable, CompensatesAndReordersWithoutChangingTheTube) {
  TubePath p;
  p.points = {{0, 0, 0}, {100, 0, 0}, {180, 60, 10}, {200, 160, 60}, {120, 240, 90}};
  p.clr = {0, 30, 45, 25, 0};
  const LraTable lra = lra_from_path(p);
  MachineOptions o;
  o.springback_fixed_deg = 1.0;
  o.springback_per_deg = 0.02;
  o.elongation_per_bend_mm = 0.5;
  o.grip_mm = 50;
  o.tail_mm = 30;
  MachineTable m = machine_table(lra, o);
  ASSERT_EQ(m.rows.size(), lra.rows.size());
  for (size_t i = 0; i + 1 < m.rows.size(); ++i) {
    EXPECT_NEAR(m.rows[i].c, lra.rows[i].a * 1.02 + 1.0, 1e-12);
    EXPECT_NEAR(m.rows[i].y, lra.rows[i].l - 0.5, 1e-12);
    EXPECT_NEAR(m.rows[i].b, lra.rows[i].r, 1e-12);
  }
  EXPECT_NEAR(m.cut_length_mm, lra.cut_length_mm + 80, 1e-9);
  // Clockwise machines take the rotations negated.
  o.rotation_ccw = false;
  m = machine_table(lra, o);
  for (size_t i = 1; i + 1 < m.rows.size(); ++i) EXPECT_NEAR(m.rows[i].b, -lra.rows[i].r, 1e-12);
  // From the outlet end: the same tube as the reversed path's LRA, rotations keeping their sign.
  TubePath reversed = p;
  std::reverse(reversed.points.begin(), reversed.points.end());
  std::reverse(reversed.clr.begin(), reversed.clr.end());
  const LraTable back = lra_from_path(reversed);
  MachineOptions plain;
  plain.from_start = false;
  m = machine_table(lra, plain);
  for (size_t i = 0; i < m.rows.size(); ++i) {
    EXPECT_NEAR(m.rows[i].y, back.rows[i].l, 1e-9) << i;
    if (i + 1 < m.rows.size()) {
      EXPECT_NEAR(m.rows[i].c, back.rows[i].a, 1e-9) << i;
      EXPECT_NEAR(m.rows[i].b, back.rows[i].r, 1e-9) << i;
    }
  }
}

namespace {

/// A 90° bend in the xy plane, then a 90° bend up out of it: LRA rows with known angles and a
/// rotation of 90°.
TubePath two_bends() {
  TubePath p;
  p.points = {{0, 0, 0}, {200, 0, 0}, {200, 150, 0}, {200, 150, 120}};
  p.clr = {0, 30, 40, 0};
  return p;
}

/// An S in one plane: left, then right: the second bend's plane is rotated by 180°.
TubePath s_bend() {
  TubePath p;
  p.points = {{0, 0, 0}, {100, 0, 0}, {100, 100, 0}, {200, 100, 0}};
  p.clr = {0, 25, 25, 0};
  return p;
}

}  // namespace

TEST(MachineTable, WithoutCompensationItIsTheLraTable) {
  const LraTable lra = lra_from_path(two_bends());
  ASSERT_EQ(lra.rows.size(), 3u);
  const MachineTable m = machine_table(lra, MachineOptions());
  ASSERT_EQ(m.rows.size(), lra.rows.size());
  for (size_t i = 0; i < m.rows.size(); ++i) {
    EXPECT_EQ(m.rows[i].bend, lra.rows[i].bend) << i;
    EXPECT_EQ(m.rows[i].y, lra.rows[i].l) << i;
    EXPECT_EQ(m.rows[i].b, lra.rows[i].r) << i;
    EXPECT_EQ(m.rows[i].c, lra.rows[i].a) << i;
    EXPECT_EQ(m.rows[i].clr, lra.rows[i].clr) << i;
  }
  EXPECT_EQ(m.cut_length_mm, lra.cut_length_mm);
}

TEST(MachineTable, SpringbackOverBendsEachAngle) {
  // C = A + S_fixed + k·A: a 90° bend with 1.5° + 2 % is set to 93.3°.
  const LraTable lra = lra_from_path(two_bends());
  ASSERT_NEAR(lra.rows[0].a, 90.0, 1e-9);
  ASSERT_NEAR(lra.rows[1].a, 90.0, 1e-9);
  MachineOptions o;
  o.springback_fixed_deg = 1.5;
  o.springback_per_deg = 0.02;
  const MachineTable m = machine_table(lra, o);
  EXPECT_NEAR(m.rows[0].c, 93.3, 1e-9);
  EXPECT_NEAR(m.rows[1].c, 93.3, 1e-9);
  EXPECT_EQ(m.rows[2].c, 0.0);  // the last row is a feed only
  // Springback changes angles only.
  for (size_t i = 0; i < m.rows.size(); ++i) {
    EXPECT_EQ(m.rows[i].y, lra.rows[i].l);
    EXPECT_EQ(m.rows[i].b, lra.rows[i].r);
  }
}

TEST(MachineTable, ElongationShortensEveryFeedBeforeABendButNotTheLast) {
  const LraTable lra = lra_from_path(two_bends());
  MachineOptions o;
  o.elongation_per_bend_mm = 0.8;
  const MachineTable m = machine_table(lra, o);
  EXPECT_NEAR(m.rows[0].y, lra.rows[0].l - 0.8, 1e-12);
  EXPECT_NEAR(m.rows[1].y, lra.rows[1].l - 0.8, 1e-12);
  EXPECT_EQ(m.rows[2].y, lra.rows[2].l);
  // The cut length is the tube's, grown by grip and tail only.
  EXPECT_EQ(m.cut_length_mm, lra.cut_length_mm);
  o.grip_mm = 60;
  o.tail_mm = 25;
  EXPECT_NEAR(machine_table(lra, o).cut_length_mm, lra.cut_length_mm + 85, 1e-9);
}

TEST(MachineTable, ClockwiseMachinesNegateRotationsWithinPlusMinus180) {
  const LraTable lra = lra_from_path(s_bend());
  ASSERT_NEAR(std::abs(lra.rows[1].r), 180.0, 1e-9);
  MachineOptions o;
  o.rotation_ccw = false;
  const MachineTable m = machine_table(lra, o);
  EXPECT_EQ(m.rows[0].b, 0.0);  // nothing to rotate before the first bend
  // −180° is the same turn as 180°, which is how the table writes it: (−180, 180].
  EXPECT_NEAR(m.rows[1].b, 180.0, 1e-9);
  const LraTable turn = lra_from_path(two_bends());
  EXPECT_NEAR(machine_table(turn, o).rows[1].b, -turn.rows[1].r, 1e-12);
  EXPECT_NE(turn.rows[1].r, 0.0);
}

TEST(MachineTable, BendingFromTheOutletTwiceIsTheInletTable) {
  // Reversed once, the table bends from the outlet; the rows of a reversed path reversed again are
  // the original's.
  const LraTable lra = lra_from_path(two_bends());
  MachineOptions back;
  back.from_start = false;
  const MachineTable m = machine_table(lra, back);
  TubePath reversed = two_bends();
  std::reverse(reversed.points.begin(), reversed.points.end());
  std::reverse(reversed.clr.begin(), reversed.clr.end());
  const MachineTable again = machine_table(lra_from_path(reversed), back);
  const MachineTable forward = machine_table(lra, MachineOptions());
  ASSERT_EQ(again.rows.size(), forward.rows.size());
  for (size_t i = 0; i < forward.rows.size(); ++i) {
    EXPECT_NEAR(again.rows[i].y, forward.rows[i].y, 1e-9) << i;
    EXPECT_NEAR(again.rows[i].b, forward.rows[i].b, 1e-9) << i;
    EXPECT_NEAR(again.rows[i].c, forward.rows[i].c, 1e-9) << i;
    EXPECT_NEAR(again.rows[i].clr, forward.rows[i].clr, 1e-9) << i;
  }
  // The die radii follow their bends.
  EXPECT_EQ(m.rows[0].clr, 40.0);
  EXPECT_EQ(m.rows[1].clr, 30.0);
  EXPECT_EQ(m.rows[0].bend, 1);
}

TEST(MachineTable, AStraightTubeIsOneFeed) {
  TubePath p;
  p.points = {{0, 0, 0}, {0, 0, 250}};
  p.clr = {0, 0};
  MachineOptions o;
  o.elongation_per_bend_mm = 1;
  o.springback_fixed_deg = 2;
  const MachineTable m = machine_table(lra_from_path(p), o);
  ASSERT_EQ(m.rows.size(), 1u);
  EXPECT_NEAR(m.rows[0].y, 250.0, 1e-12);
  EXPECT_NEAR(m.cut_length_mm, 250.0, 1e-12);
}

TEST(MachineTable, RejectsSpringbackThatMakesAnAngleNonPositive) {
  const LraTable lra = lra_from_path(two_bends());
  MachineOptions o;
  o.springback_fixed_deg = -90;  // 90° − 90° = 0°
  EXPECT_THROW(machine_table(lra, o), InputError);
  o.springback_fixed_deg = 0;
  o.springback_per_deg = -1.5;
  EXPECT_THROW(machine_table(lra, o), InputError);
}

TEST(MachineTable, RejectsSpringbackThatMakesAnAngleAbove180) {
  const LraTable lra = lra_from_path(two_bends());
  MachineOptions o;
  o.springback_per_deg = 1.0;  // 90° → 180°: still a bend
  EXPECT_NO_THROW(machine_table(lra, o));
  o.springback_fixed_deg = 0.5;  // 180.5°
  EXPECT_THROW(machine_table(lra, o), InputError);
}

// A table without rows (not even the last straight) is no tube: refused, never read past its end.
TEST(MachineTable, AnEmptyTableIsRefused) {
  EXPECT_THROW(machine_table(LraTable{}, MachineOptions()), InputError);
}
