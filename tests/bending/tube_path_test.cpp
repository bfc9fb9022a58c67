#include "bending/tube_path.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"

using namespace spiralcool;

namespace {
TubePath worked_example() {
  // shared/design/tube-bending.md: a CAD vendor's published bend report.
  TubePath p;
  p.points = {{0, 0, 0},
              {0, 0, 1495.39},
              {0, 10100, 1495.39},
              {0, 10100, 3989.39},
              {5718.30, 10136.89, 3989.39}};
  p.clr = {0, 560, 560, 560, 0};
  return p;
}
}  // namespace

TEST(TubePath, WorkedExampleIsReproduced) {
  const LraTable t = lra_from_path(worked_example());
  ASSERT_EQ(t.rows.size(), 4u);
  const double L[] = {935.39, 8980.00, 1374.00, 5158.42};
  const double R[] = {0, 180.00, 90.37};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(t.rows[i].l, L[i], 0.005) << "row " << i + 1;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(std::abs(t.rows[i].r), R[i], 0.005) << "row " << i + 1;
    EXPECT_NEAR(t.rows[i].a, 90.0, 1e-9) << "row " << i + 1;
  }
  EXPECT_NEAR(t.cut_length_mm, 19086.75, 0.01);
}

TEST(TubePath, LraRebuildsItsPointsUpToARigidMotionNeverAMirror) {
  // An irregular 3D path: six bends of different radii in different planes.
  TubePath p;
  p.points = {{0, 0, 0},      {100, 0, 0},    {180, 60, 10},  {200, 160, 60},
              {120, 240, 90}, {40, 220, 170}, {10, 120, 200}, {60, 40, 260}};
  p.clr = {0, 30, 45, 25, 60, 35, 40, 0};
  const LraTable t = lra_from_path(p);
  const TubePath back = path_from_lra(t);
  ASSERT_EQ(back.points.size(), p.points.size());
  EXPECT_LT(rigid_residual(p.points, back.points), 1e-6);
  for (size_t i = 1; i + 1 < p.points.size(); ++i) EXPECT_DOUBLE_EQ(back.clr[i], p.clr[i]);
  // The mirror image of the path has the same L and A but every R negated; it must not fit.
  std::vector<Vec3> mirror = p.points;
  for (Vec3& q : mirror) q.z() = -q.z();
  EXPECT_GT(rigid_residual(mirror, back.points), 1.0);
  const LraTable tm = lra_from_path({mirror, p.clr});
  for (size_t i = 1; i < t.rows.size() - 1; ++i) EXPECT_NEAR(tm.rows[i].r, -t.rows[i].r, 1e-9);
  // Cut length: the rebuilt path's own table gives the same.
  EXPECT_NEAR(lra_from_path(back).cut_length_mm, t.cut_length_mm, 1e-9);
}

TEST(TubePath, BadPathsAreRefused) {
  TubePath p = worked_example();
  p.points[2] = p.points[1];  // zero-length segment
  EXPECT_THROW(lra_from_path(p), InputError);
  p = worked_example();
  p.points[2] = {0, 0, 0};  // straight back: 180°
  EXPECT_THROW(lra_from_path(p), InputError);
  p = worked_example();
  p.points[3].x() = std::nan("");
  EXPECT_THROW(lra_from_path(p), InputError);
  p = worked_example();
  p.clr[2] = 9000;  // tangent lengths of neighbouring bends overlap
  EXPECT_THROW(lra_from_path(p), InputError);
}
