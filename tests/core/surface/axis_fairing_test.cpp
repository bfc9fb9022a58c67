#include "core/surface/axis_fairing.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry.h"
#include "core/mesh/closest_point.h"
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
