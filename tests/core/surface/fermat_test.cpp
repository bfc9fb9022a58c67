#include "core/surface/fermat.h"

#include <gtest/gtest.h>

#include "core/geometry.h"
#include "core/mesh/closest_point.h"
#include "core/samples/shapes.h"
#include "core/surface/axis_quality.h"
#include "core/surface/boundary_distance.h"

using namespace spiralcool;

namespace {
void expect_fermat(const Mesh& mesh, double pitch, double min_radius, const char* name) {
  const auto bdm = boundary_distance(mesh);
  SpiralOptions o;
  o.pitch_mm = pitch;
  o.bend_radius_mm = min_radius;
  const FermatResult f = fermat(mesh, bdm.distance, o);
  ASSERT_TRUE(f.made()) << name;
  EXPECT_GE(f.turns, 2) << name;
  EXPECT_EQ(f.drag_failures, 0) << name;
  const auto axis = positions(f.points);
  // Inlet and outlet both on the outermost contour, BDM = W/2, at opposite sides.
  EXPECT_NEAR(f.bdm.front(), 0.5 * pitch, 1e-9) << name;
  EXPECT_NEAR(f.bdm.back(), 0.5 * pitch, 1e-9) << name;
  EXPECT_GT((axis.front() - axis.back()).norm(), 4 * pitch) << name;
  // On the surface, without crossing, arms W ± 10 % apart over 95 % of the length.
  const double size = bounding_box_diagonal(mesh);
  const auto dist = distance_to_mesh(mesh, axis);
  for (size_t i = 0; i < dist.size(); ++i)
    ASSERT_LT(dist[i], 1e-9 * size) << name << " point " << i;
  EXPECT_GT(min_nonadjacent_distance(axis), 1e-3 * pitch) << name;
  const auto spacing = neighbour_spacing(axis, f.bdm, pitch);
  EXPECT_GE(spacing_share_within(axis, spacing, pitch, 0.10), 0.95) << name;
  // No turn of the arms and no part of the S-turn tighter than the limit.
  if (min_radius > 0) {
    EXPECT_GE(f.s_turn_radius_mm, min_radius) << name;
    EXPECT_GE(f.min_turn_radius_mm, min_radius) << name;
  }
  // Coverage, unless a minimum radius left the middle to the S-turn alone.
  if (min_radius == 0) {
    CoverageOptions co;
    co.radius_mm = 0.6 * pitch;
    co.min_boundary_mm = 0.5 * pitch;
    co.resolution_mm = pitch / 10;
    EXPECT_GE(coverage(mesh, bdm.distance, {axis}, co).share(), 0.90) << name;
  }
}
}  // namespace

TEST(Fermat, DiskDoubleSpiralHasBothEndsOnTheRim) {
  expect_fermat(make_disk(100.0, {2.0, 0.3, 41}), 10.0, 0.0, "disk");
}

TEST(Fermat, HemisphereDoubleSpiral) {
  expect_fermat(make_hemisphere(100.0, {2.5, 0.3, 43}), 10.0, 0.0, "hemisphere");
}

TEST(Fermat, STurnRespectsTheMinimumRadius) {
  // Arms of pitch 20 reach the contours of radius 95, 75, 55, 35, 15. Joining opposite points of
  // the one of radius 15 needs a 7.5 mm S-turn; with R ≥ 12 the arms stop at radius 35 (S-turn
  // 17.5 mm) and the disk of radius 35 inside is left to the S-turn.
  const Mesh disk = make_disk(100.0, {2.0, 0.3, 41});
  expect_fermat(disk, 10.0, 12.0, "disk, R ≥ 12");
  const auto bdm = boundary_distance(disk);
  SpiralOptions o;
  o.pitch_mm = 10.0;
  o.bend_radius_mm = 12.0;
  const FermatResult f = fermat(disk, bdm.distance, o);
  EXPECT_EQ(f.turns, 3);
  EXPECT_NEAR(f.s_turn_radius_mm, 17.5, 1.0);
  EXPECT_NEAR(f.end_value_mm, 65.0, 1e-9);
  EXPECT_NEAR(f.area_inside_mm2, M_PI * 35 * 35, 0.03 * M_PI * 35 * 35);
}

TEST(Fermat, WindingArmsInterleaveWithBothEndsOnTheOutermostContour) {
  const Mesh dome = make_default_dome();
  const auto bdm = boundary_distance(dome).distance;
  SpiralOptions o;
  o.pitch_mm = 20.0;
  const FermatResult f = winding_fermat(dome, bdm, o);
  ASSERT_TRUE(f.made());
  EXPECT_GE(f.turns, 4);
  EXPECT_EQ(f.drag_failures, 0);
  EXPECT_NEAR(f.bdm.front(), 10.0, 1e-9);  // inlet on u = m
  EXPECT_NEAR(f.bdm.back(), 10.0, 1e-9);   // and so is the outlet
  const auto p = positions(f.points);
  const auto dist = distance_to_mesh(dome, p);
  for (size_t i = 0; i < dist.size(); ++i) ASSERT_LT(dist[i], 1e-9 * 500) << "point " << i;
  EXPECT_GT(min_nonadjacent_distance(p), 1e-3);
  const auto spacing = neighbour_spacing(p, f.bdm, 20.0);
  EXPECT_GE(spacing_share_within(p, spacing, 20.0, 0.1), 0.95);
}
