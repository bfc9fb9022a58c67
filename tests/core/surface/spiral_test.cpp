#include "core/surface/spiral.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/geometry.h"
#include "core/mesh/closest_point.h"
#include "core/samples/shapes.h"
#include "core/surface/axis_quality.h"
#include "core/surface/boundary_distance.h"
#include "core/surface/contours.h"

using namespace spiralcool;

namespace {

/// The quality figures the foundation issue asks for, on one surface.
void expect_quality(const Mesh& mesh, double pitch, const char* name) {
  const auto bdm = boundary_distance(mesh);
  SpiralOptions o;
  o.pitch_mm = pitch;
  const auto s = spiral(mesh, bdm.distance, o);
  ASSERT_GT(s.turns(), 3) << name;
  EXPECT_EQ(s.drag_failures, 0) << name;
  const auto axis = positions(s.points);

  // Every point on the surface, checked by an independent closest-point query.
  const double size = bounding_box_diagonal(mesh);
  const auto dist = distance_to_mesh(mesh, axis);
  for (size_t i = 0; i < dist.size(); ++i)
    ASSERT_LT(dist[i], 1e-9 * size) << name << " point " << i;

  // Every point at its BDM value m + (i + j/n)·W, monotone along the axis.
  for (size_t i = 0; i < s.points.size(); ++i) {
    const auto& p = s.points[i];
    double v = 0;
    int c = 0;
    for (auto vh : mesh.fv_range(mesh.face_handle(p.face)))
      v += p.barycentric[c++] * bdm.distance[vh.idx()];
    EXPECT_NEAR(v, s.bdm[i], 1e-9 * size) << name << " point " << i;
    if (i > 0) {
      EXPECT_GE(s.bdm[i], s.bdm[i - 1] - 1e-9) << name << " point " << i;
    }
  }

  // Neighbouring turns W apart (±10 %) over at least 95 % of the length.
  const auto spacing = neighbour_spacing(axis, s.bdm, pitch);
  const double share = spacing_share_within(axis, spacing, pitch, 0.10);
  ::testing::Test::RecordProperty(std::string(name) + "_spacing_share", std::to_string(share));
  EXPECT_GE(share, 0.95) << name;

  // No self-intersection: non-adjacent segments stay apart.
  EXPECT_GT(min_nonadjacent_distance(axis), 1e-3 * pitch) << name;

  // Coverage: 95 % of the area farther than W/2 from the boundary lies within 0.6·W of the axis.
  CoverageOptions co;
  co.radius_mm = 0.6 * pitch;
  co.min_boundary_mm = 0.5 * pitch;
  co.resolution_mm = pitch / 10;
  const auto cov = coverage(mesh, bdm.distance, {axis}, co);
  ::testing::Test::RecordProperty(std::string(name) + "_coverage", std::to_string(cov.share()));
  EXPECT_GE(cov.share(), 0.95) << name;

  // The area left inside the last turn is the area above the end level.
  EXPECT_NEAR(s.area_inside_mm2, area_above(mesh, bdm.distance, s.end_value_mm), 1e-9);
  EXPECT_EQ(s.end, SpiralEnd::kPeak);
}

}  // namespace

TEST(Spiral, DiskIsEvenlySpacedOnTheSurfaceAndCovered) {
  expect_quality(make_disk(100.0, {2.0, 0.3, 41}), 10.0, "disk");
}

TEST(Spiral, HemisphereIsEvenlySpacedOnTheSurfaceAndCovered) {
  expect_quality(make_hemisphere(100.0, {2.5, 0.3, 43}), 10.0, "hemisphere");
}

TEST(Spiral, TurnsFollowTheContoursOfTheDisk) {
  // On a disk the BDM is R − r, so the point j of turn i sits at radius R − m − (i + j/n)·W.
  Mesh disk = make_disk(100.0, {2.0, 0.3, 47});
  const auto bdm = boundary_distance(disk);
  SpiralOptions o;
  o.pitch_mm = 10.0;
  const auto s = spiral(disk, bdm.distance, o);
  // Contours at 5, 15, …, 95: nine full turns and a partial one towards the centre.
  EXPECT_EQ(s.turns(), 10);
  for (size_t i = 0; i < s.points.size(); ++i)
    EXPECT_NEAR(s.points[i].position.head<2>().norm(), 100.0 - s.bdm[i], 0.6) << i;
  EXPECT_GT(s.end_value_mm, 99.0);  // within W/20 of the peak (≈ 100.5: the BDM runs long)
  EXPECT_EQ(s.end, SpiralEnd::kPeak);
  // Without the last partial turn the spiral ends on the innermost contour, as in the paper.
  o.finish_at_peak = false;
  const auto paper = spiral(disk, bdm.distance, o);
  EXPECT_EQ(paper.turns(), 9);
  EXPECT_EQ(paper.end, SpiralEnd::kInnermostContour);
  EXPECT_NEAR(paper.end_value_mm, 95.0, 1e-12);
  // Inlet: the point of the outermost contour with the largest x.
  EXPECT_NEAR(s.points[0].position.x(), 95.0, 0.6);
  EXPECT_NEAR(s.points[0].position.y(), 0.0, 2.0);
}

TEST(Spiral, MinimumRadiusStopsBeforeATighterTurn) {
  Mesh disk = make_disk(100.0, {2.0, 0.3, 47});
  const auto bdm = boundary_distance(disk);
  SpiralOptions o;
  o.pitch_mm = 10.0;
  o.bend_radius_mm = 30.0;
  const auto s = spiral(disk, bdm.distance, o);
  EXPECT_EQ(s.end, SpiralEnd::kMinRadius);
  EXPECT_GE(s.min_turn_radius_mm, 30.0);
  // Turns run from radius 95 inwards; the one ending at radius 25 is too tight, so the spiral
  // ends on the contour of radius 35 (BDM 65) and leaves the disk of radius 35 inside.
  EXPECT_NEAR(s.end_value_mm, 65.0, 1e-12);
  // The BDM runs about 0.5 % long, so its level 65 lies a little outside r = 35.
  EXPECT_NEAR(s.area_inside_mm2, M_PI * 35 * 35, 0.03 * M_PI * 35 * 35);
}

TEST(Spiral, NarrowSurfaceHasNoTurn) {
  Mesh disk = make_disk(4.0, {1.0, 0.2, 3});
  const auto bdm = boundary_distance(disk);
  SpiralOptions o;
  o.pitch_mm = 10.0;
  const auto s = spiral(disk, bdm.distance, o);
  EXPECT_EQ(s.end, SpiralEnd::kNoContour);
  EXPECT_TRUE(s.points.empty());
  EXPECT_NEAR(s.area_inside_mm2, 0.0, 1e-9);
}

TEST(Spiral, RejectsSplitLevelsAndBadPitch) {
  // Two disks side by side sharing one face row: the middle contours split in two.
  Mesh sq = make_square(100.0, {2.0, 0.2, 5});
  std::vector<double> field(sq.n_vertices());
  for (auto v : sq.vertices()) {
    const Vec3& p = sq.point(v);
    field[v.idx()] =
        std::max(40.0 - (p - Vec3(25, 50, 0)).norm(), 40.0 - (p - Vec3(75, 50, 0)).norm());
  }
  SpiralOptions o;
  o.pitch_mm = 10.0;
  o.margin_mm = 20.0;
  EXPECT_THROW(spiral(sq, field, o), DesignError);
  o.pitch_mm = 0;
  EXPECT_THROW(spiral(sq, field, o), InputError);
}

TEST(Spiral, SameInputSameOutput) {
  Mesh hemi = make_hemisphere(60.0, {3.0, 0.3, 5});
  const auto bdm = boundary_distance(hemi);
  SpiralOptions o;
  o.pitch_mm = 8.0;
  const auto a = spiral(hemi, bdm.distance, o);
  const auto b = spiral(hemi, bdm.distance, o);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i)
    EXPECT_EQ(a.points[i].position, b.points[i].position);
}
