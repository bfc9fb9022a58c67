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
