#include "core/surface/contours.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/errors.h"
#include "core/samples/shapes.h"

using namespace spiralcool;

namespace {

std::vector<double> field_of(const Mesh& mesh, const std::function<double(const Vec3&)>& f) {
  std::vector<double> v(mesh.n_vertices());
  for (auto vh : mesh.vertices()) v[vh.idx()] = f(mesh.point(vh));
  return v;
}

double signed_area_xy(const ContourLoop& loop) {
  double a = 0;
  const auto& p = loop.points;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec3& u = p[i].position;
    const Vec3& w = p[(i + 1) % p.size()].position;
    a += 0.5 * (u.x() * w.y() - w.x() * u.y());
  }
  return a;
}

}  // namespace

TEST(Contours, CircleOnADiskIsOneCounterClockwiseLoop) {
  Mesh disk = make_disk(100.0, {2.0, 0.3, 4});
  const auto field = field_of(disk, [](const Vec3& p) { return 100.0 - p.head<2>().norm(); });
  for (double c : {10.0, 50.0, 90.0}) {
    const auto level = contour(disk, field, c);
    ASSERT_EQ(level.loops.size(), 1u) << c;
    const auto& loop = level.loops[0];
    EXPECT_TRUE(loop.closed);
    const double r = 100.0 - c;
    EXPECT_NEAR(loop.length(), 2 * M_PI * r, 0.01 * 2 * M_PI * r);
    // Higher values (the centre) on the left: counter-clockwise seen from +z.
    EXPECT_NEAR(signed_area_xy(loop), M_PI * r * r, 0.01 * M_PI * r * r);
    for (const auto& p : loop.points) {
      // Linear interpolation of r along a 2 mm edge errs by about h² / (8r) per edge.
      EXPECT_NEAR(p.position.head<2>().norm(), r, 0.5 * 2.0 * 2.0 / r);
      EXPECT_GE(p.face, 0);
    }
    EXPECT_EQ(contour_loop_count(disk, field, c), 1);
  }
}

TEST(Contours, VerticesExactlyOnTheLevelGiveNoGapsAndNoDuplicates) {
  // A regular grid whose column of vertices at x = 50 lies exactly on the level.
  Mesh sq = make_square(100.0, {5.0, 0.0, 2});
  const auto field = field_of(sq, [](const Vec3& p) { return p.x(); });
  const auto level = contour(sq, field, 50.0);
  ASSERT_EQ(level.loops.size(), 1u);
  const auto& loop = level.loops[0];
  EXPECT_FALSE(loop.closed);
  // One point per grid vertex on the line: 21 of them, all distinct, at x = 50.
  ASSERT_EQ(loop.points.size(), 21u);
  std::set<std::pair<double, double>> seen;
  for (size_t i = 0; i < loop.points.size(); ++i) {
    const Vec3& p = loop.points[i].position;
    EXPECT_EQ(p.x(), 50.0);
    EXPECT_TRUE(seen.insert({p.x(), p.y()}).second) << "duplicate point " << i;
    if (i > 0) {
      EXPECT_NEAR((p - loop.points[i - 1].position).norm(), 5.0, 1e-9) << "gap at " << i;
    }
  }
  EXPECT_NEAR(loop.length(), 100.0, 1e-9);
}

TEST(Contours, TwoBumpsGiveTwoLoopsAndTheScanFindsTheSplit) {
  Mesh disk = make_disk(100.0, {2.0, 0.3, 8});
  // Boundary distance of two overlapping disks, roughly: two peaks with a saddle at 0 between them.
  const auto field = field_of(disk, [](const Vec3& p) {
    return std::max(45.0 - (p - Vec3(-50, 0, 0)).norm(), 45.0 - (p - Vec3(50, 0, 0)).norm()) + 5.0;
  });
  EXPECT_EQ(contour_loop_count(disk, field, 30.0), 2);
  const auto r = omega_simple(disk, field, 10.0);
  EXPECT_FALSE(r.simple);
  EXPECT_EQ(r.first_split_level, 1);
  EXPECT_EQ(r.loops_at_split, 2);
  EXPECT_THROW(omega_simple(disk, field, 0.0), InputError);
}

TEST(Contours, DiskIsOmegaSimple) {
  Mesh disk = make_disk(100.0, {2.0, 0.3, 8});
  const auto field = field_of(disk, [](const Vec3& p) { return 100.0 - p.head<2>().norm(); });
  const auto r = omega_simple(disk, field, 10.0);
  EXPECT_TRUE(r.simple);
  EXPECT_EQ(r.levels_checked, 9);
}

TEST(Contours, AreaAboveMatchesTheDiskInsideTheLevel) {
  Mesh disk = make_disk(100.0, {2.0, 0.3, 8});
  const auto field = field_of(disk, [](const Vec3& p) { return 100.0 - p.head<2>().norm(); });
  EXPECT_NEAR(area_above(disk, field, 0.0), surface_area(disk), 1e-6);
  EXPECT_NEAR(area_above(disk, field, 60.0), M_PI * 40 * 40, 0.005 * M_PI * 1600);
  EXPECT_EQ(area_above(disk, field, 200.0), 0.0);
  // Exact for a linear field on one triangle: half of the unit right triangle above x + y = 1/√2·…
  Mesh tri = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}});
  const std::vector<double> x = {0.0, 1.0, 0.0};
  EXPECT_NEAR(area_above(tri, x, 0.5), 0.5 * 0.25, 1e-15);
}
