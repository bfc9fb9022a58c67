#include "core/surface/ring_path.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/mesh/closest_point.h"
#include "core/samples/shapes.h"
#include "core/surface/axis_quality.h"
#include "core/surface/boundary_distance.h"

using namespace spiralcool;

namespace {

struct Measured {
  double spacing_share = 0, separation_mm = 0, coverage = 0;
};

Measured measure(const Mesh& mesh, const std::vector<double>& bdm, const SpiralResult& s,
                 double W) {
  const auto axis = positions(s.points);
  Measured m;
  m.spacing_share = spacing_share_within(axis, neighbour_spacing(axis, s.bdm, W), W, 0.1);
  m.separation_mm = min_turn_gap(axis, 3 * W);
  CoverageOptions co;
  co.radius_mm = 0.6 * W;
  co.min_boundary_mm = 0.5 * W;
  co.resolution_mm = W / 10;
  m.coverage = coverage(mesh, bdm, {axis}, co).share();
  return m;
}

}  // namespace

TEST(RingPath, AnnulusGetsThreeRingsAPitchApart) {
  // An annulus 60 mm wide at W = 20: the outer front's loop (r = 90), the ridge (r = 70) and the
  // hole front's loop (r = 50), joined by a lane change each. The BDM is the uncut annulus's own.
  const double W = 20;
  const Mesh ring = make_annulus(100.0, 40.0, {2.5, 0.2, 11});
  const auto u = boundary_distance(ring).distance;
  SpiralOptions o;
  o.pitch_mm = W;
  ASSERT_TRUE(ring_simple(ring, u, o));
  const SpiralResult s = ring_path(ring, u, o);
  ASSERT_EQ(s.turns(), 3);
  EXPECT_EQ(s.drag_failures, 0);
  // The lanes: radius 90, 70, 50 in turn (each lane's first point, off its lane change).
  const double expected[] = {90, 70, 50};
  for (int t = 0; t < 3; ++t) {
    const Vec3& p = s.points[s.turn_start[t] + 2].position;
    EXPECT_NEAR(p.head<2>().norm(), expected[t], 1.5) << "lane " << t;
  }
  const auto dist = distance_to_mesh(ring, positions(s.points));
  for (size_t i = 0; i < dist.size(); ++i) ASSERT_LT(dist[i], 1e-9 * 200) << "point " << i;
  const Measured m = measure(ring, u, s, W);
  EXPECT_GE(m.spacing_share, 0.95);
  EXPECT_GE(m.separation_mm, 0.5 * W);
  EXPECT_GE(m.coverage, 0.98);
}

TEST(RingPath, ThinInnermostLoopIsFollowedAlongOneSide) {
  // The L's arms are 100 mm wide: the innermost level hugs their ridge, a loop whose two sides
  // lie a few mm apart. The path runs along one side from tip to tip, never back along the other.
  const double W = 20;
  const Mesh l = make_l_shape(200.0, {2.5, 0.25, 9});
  const auto u = boundary_distance(l).distance;
  SpiralOptions o;
  o.pitch_mm = W;
  const SpiralResult s = ring_path(l, u, o);
  ASSERT_EQ(s.turns(), 3);
  const Measured m = measure(l, u, s, W);
  EXPECT_GE(m.separation_mm, 0.5 * W);
  EXPECT_GE(m.spacing_share, 0.9);
  EXPECT_GE(m.coverage, 0.95);
  // It ends at the far tip, the end of the other arm's ridge: 50 mm from the L's outer sides.
  EXPECT_NEAR(s.points.back().position.x(), 50.0, 3.0);
  EXPECT_GT(s.points.back().position.y(), 140.0);
}

TEST(RingPath, RegionWithoutRingsGetsNoPath) {
  const double W = 20;
  SpiralOptions o;
  o.pitch_mm = W;
  // Two holes: not a ring region at all.
  const Mesh plate = make_plate_with_holes(200.0, {{60, 100, 20}, {140, 100, 20}}, {2.5, 0.2, 3});
  const auto u = boundary_distance(plate).distance;
  EXPECT_FALSE(ring_simple(plate, u, o));
  EXPECT_EQ(ring_path(plate, u, o).turns(), 0);
  // A dumbbell: its first level splits in two.
  const Mesh bell = make_dumbbell(50.0, 70.0, 16.0, {2.5, 0.2, 5});
  const auto ub = boundary_distance(bell).distance;
  EXPECT_FALSE(ring_simple(bell, ub, o));
  EXPECT_EQ(ring_path(bell, ub, o).turns(), 0);
  // One hole far off centre: the two fronts meet on one side long before the other.
  const Mesh off = make_plate_with_holes(200.0, {{50, 100, 20}}, {2.5, 0.2, 3});
  EXPECT_FALSE(ring_simple(off, boundary_distance(off).distance, o));
}

TEST(RingPath, RejectsBadPitchAndField) {
  const Mesh disk = make_disk(50.0, {2.5, 0.2, 3});
  const auto u = boundary_distance(disk).distance;
  SpiralOptions o;
  o.pitch_mm = 0;
  EXPECT_THROW(ring_path(disk, u, o), InputError);
  o.pitch_mm = 10;
  EXPECT_THROW(ring_path(disk, std::vector<double>(3, 0.0), o), InputError);
}

TEST(RingPath, SameInputSameOutput) {
  const Mesh ring = make_annulus(100.0, 40.0, {2.5, 0.2, 11});
  const auto u = boundary_distance(ring).distance;
  SpiralOptions o;
  o.pitch_mm = 20;
  const SpiralResult a = ring_path(ring, u, o), b = ring_path(ring, u, o);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].position, b.points[i].position);
    EXPECT_EQ(a.points[i].face, b.points[i].face);
  }
}
