#include "core/surface/axis_fairing.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry.h"
#include "core/mesh/closest_point.h"
#include "core/mold/offset_surface.h"
#include "core/samples/shapes.h"

using namespace spiralcool;

namespace {

std::vector<Vec3> polyline(const std::vector<Vec3>& corners, double step) {
  std::vector<Vec3> out = {corners.front()};
  for (size_t i = 1; i < corners.size(); ++i) {
    const Vec3 a = corners[i - 1], b = corners[i];
    const int k = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int j = 1; j <= k; ++j) out.push_back(a + (b - a) * (static_cast<double>(j) / k));
  }
  return out;
}

struct Faired {
  Mesh mesh = make_square(300.0);
  std::vector<double> bdm;
  Faired() : bdm(mesh.n_vertices(), 0.0) {}
  FairingResult fair(const std::vector<Vec3>& axis, double radius) {
    const ClosestPointQuery q(mesh);
    FairingOptions o;
    o.bend_radius_mm = radius;
    return fair_axis(mesh, bdm, q, axis, o);
  }
};

}  // namespace

// Square corners (90°) become fillets: nothing tighter than the radius, every point on the
// surface, each corner cut by about a fillet's R (√2 − 1) and the middle of every side in place.
TEST(AxisFairing, SquareCornersBecomeFilletsOfTheRadius) {
  Faired f;
  const std::vector<Vec3> laid = polyline(
      {{150, 50, 0}, {250, 50, 0}, {250, 250, 0}, {50, 250, 0}, {50, 60, 0}, {140, 60, 0}}, 2.0);
  const double R = 36.0;
  const FairingResult r = f.fair(laid, R);
  ASSERT_TRUE(r.changed);
  EXPECT_FALSE(r.cut);
  EXPECT_GE(r.tightest_radius_mm, R);
  EXPECT_GE(tightest_radius(r.points, FairingOptions().scale_mm), R);
  const auto dist = distance_to_mesh(f.mesh, r.points);
  for (size_t i = 0; i < dist.size(); ++i) ASSERT_LT(dist[i], 1e-9) << i;
  // A fillet of radius R in a 90° corner passes R (√2 − 1) = 14.9 mm from the corner; the
  // smoothing spline spreads the turn a little wider, never to the far side of the square.
  const double fillet_cut = R * (std::sqrt(2.0) - 1.0);
  EXPECT_GT(r.max_shift_mm, 0.5 * fillet_cut);
  EXPECT_LT(r.max_shift_mm, 2.0 * fillet_cut);
  for (const auto& corner : {Vec3(250, 50, 0), Vec3(250, 250, 0), Vec3(50, 250, 0)}) {
    const double d = point_polyline_distance(corner, r.points);
    EXPECT_GT(d, 0.7 * fillet_cut);
    EXPECT_LT(d, 1.6 * fillet_cut);
  }
  // The sides' middles stay where they were laid.
  for (const auto& mid : {Vec3(250, 150, 0), Vec3(150, 250, 0), Vec3(50, 150, 0)})
    EXPECT_LT(point_polyline_distance(mid, r.points), 0.05);
}

// An axis that is bendable as laid is returned as it was.
TEST(AxisFairing, ABendableAxisIsLeftAlone) {
  Faired f;
  std::vector<Vec3> circle;
  for (int i = 0; i <= 3000; ++i) {
    const double a = 1.8 * M_PI * i / 3000.0;
    circle.push_back(Vec3(150 + 80 * std::cos(a), 150 + 80 * std::sin(a), 0));
  }
  const FairingResult r = f.fair(circle, 36.0);
  EXPECT_FALSE(r.changed);
  EXPECT_EQ(r.points, circle);
  EXPECT_NEAR(tightest_radius(circle, 4.0), 80.0, 0.5);
}

// A hairpin too narrow for any fillet within reach cannot be bent: the axis keeps its longest
// bendable run, and that run is bendable.
TEST(AxisFairing, AnUnbendableHairpinIsDroppedAndTheLongestRunKept) {
  Faired f;
  const std::vector<Vec3> laid = polyline(
      {{20, 100, 0}, {260, 100, 0}, {260, 101, 0}, {20, 101, 0}, {20, 102, 0}, {120, 102, 0}}, 1.0);
  const FairingResult r = f.fair(laid, 36.0);
  ASSERT_TRUE(r.changed);
  ASSERT_TRUE(r.cut);
  EXPECT_GT(r.cut_from_inlet_mm + r.cut_length_mm, 100.0);
  EXPECT_GE(tightest_radius(r.points, FairingOptions().scale_mm), 36.0);
  double kept = 0;
  for (size_t i = 1; i < r.points.size(); ++i) kept += (r.points[i] - r.points[i - 1]).norm();
  EXPECT_GT(kept, 100.0);
}

namespace {

/// A closed box [0, 200]² × [0, 60] of twelve triangles, outward.
Mesh box_part() {
  std::vector<Vec3> p;
  for (int k = 0; k < 8; ++k) p.emplace_back(k & 1 ? 200 : 0, k & 2 ? 200 : 0, k & 4 ? 60 : 0);
  const std::vector<Face> f = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                               {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return make_mesh(p, f);
}

}  // namespace

// A turn round a box's walls at depth l_m runs on the offset: plan-view corners of radius l_m,
// far tighter than the bender. With room to stand off, each corner becomes a bend of the bender's
// radius outside the offset cylinder, touching it at the corner's middle and lifted either side
// (at least (R − l_m)(1 − cos 45°), what a single arc needs), back on the surface in the middle of
// every wall; never nearer the box than l_m, never farther than the room allows.
TEST(AxisFairing, ATurnRoundBoxWallsStandsOffAtTheCornersNeverTowardsThePart) {
  const Mesh part = box_part();
  const double lm = 10.0, R = 36.0;
  OffsetOptions oo;
  oo.distance_mm = lm;
  oo.voxel_mm = 1.0;
  const Mesh surface = offset_surface(part, oo).mesh;
  const std::vector<double> bdm(surface.n_vertices(), 0.0);
  // The turn at z = 30 on the exact offset: straights at −lm and 100 + lm, quarter circles of
  // radius lm round the vertical edges; open by 10 mm so that it is a spiral's turn.
  std::vector<Vec3> laid;
  const double step = 1.0;
  const Vec3 corners[4] = {{200, 0, 30}, {200, 200, 30}, {0, 200, 30}, {0, 0, 30}};
  for (int c = 0; c < 4; ++c) {
    const Vec3 o = corners[c];
    const double a0 = (c - 1) * 0.5 * M_PI;  // the wall before corner c faces this way
    for (double s = 100.0 * (c == 0); s < 200.0; s += step) {  // along the wall into corner c
      const Vec3 n(std::cos(a0), std::sin(a0), 0), t(-std::sin(a0), std::cos(a0), 0);
      laid.push_back(o + lm * n - (200.0 - s) * t);
    }
    for (double a = 0; a < 0.5 * M_PI; a += step / lm)
      laid.push_back(o + lm * Vec3(std::cos(a0 + a), std::sin(a0 + a), 0));
  }
  for (double x = 0; x < 90.0; x += step) laid.push_back(Vec3(x, -lm, 30));  // ends mid-wall
  const ClosestPointQuery on_surface(surface);
  FairingOptions o;
  o.bend_radius_mm = R;
  o.standoff.max_mm = 0.5 * R;
  const FairingResult r = fair_axis(surface, bdm, on_surface, laid, o);
  ASSERT_TRUE(r.changed);
  EXPECT_FALSE(r.cut) << r.cut_from_inlet_mm << " " << r.cut_length_mm;
  EXPECT_GE(tightest_radius(r.points, o.scale_mm), R);
  const auto to_part = distance_to_mesh(part, r.points);
  double largest = 0;
  for (size_t i = 0; i < r.points.size(); ++i) {
    ASSERT_GE(to_part[i], lm - 0.1 * oo.voxel_mm) << i;  // the offset mesh's own accuracy
    ASSERT_LE(to_part[i], lm + o.standoff.max_mm + 1e-6) << i;
    largest = std::max(largest, to_part[i] - lm);
  }
  EXPECT_GT(largest, (R - lm) * (1 - std::cos(M_PI / 4)) - 1.0);
  EXPECT_LE(largest, o.standoff.max_mm + 1e-9);
  ASSERT_EQ(r.standoff_mm.size(), r.points.size());
  // Along the middle of every wall the tube lies on the surface.
  for (const Vec3& mid : {Vec3(210, 100, 30), Vec3(100, 210, 30), Vec3(-10, 100, 30)})
    EXPECT_LT(point_polyline_distance(mid, r.points), 0.5);
}
