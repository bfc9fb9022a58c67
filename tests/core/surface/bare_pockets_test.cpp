#include "core/surface/bare_pockets.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/mesh.h"
#include "core/samples/shapes.h"

using namespace spiralcool;

namespace {

/// A circle of radius r in z = 0, every 0.5 mm.
std::vector<Vec3> circle(double r) {
  std::vector<Vec3> p;
  const int n = static_cast<int>(std::ceil(2.0 * M_PI * r / 0.5));
  for (int i = 0; i <= n; ++i)
    p.emplace_back(r * std::cos(2.0 * M_PI * i / n), r * std::sin(2.0 * M_PI * i / n), 0.0);
  return p;
}

}  // namespace

TEST(BarePockets, ARingChannelOnADiskLeavesItsMiddleAsOnePocket) {
  // A disk of radius 100 with one ring channel at radius 60: bare (10 mm from it or more) are the
  // disk inside radius 50 and the annulus 70–100. With a depth of 20 both are kept; with 35 only
  // the middle, whose centre lies 60 from the ring (the annulus reaches only 40).
  const Mesh disk = make_disk(100.0, {2.0, 0.2, 3});
  BarePocketOptions o;
  o.clearance_mm = 10;
  o.min_depth_mm = 20;
  const std::vector<Mesh> both = bare_pockets(disk, {circle(60.0)}, o);
  ASSERT_EQ(both.size(), 2u);
  // Largest first: the annulus, π(100² − 70²), before the middle, π·50² (face-wise, ±6 %).
  EXPECT_NEAR(surface_area(both[0]), M_PI * (100.0 * 100.0 - 70.0 * 70.0),
              0.06 * M_PI * (100.0 * 100.0 - 70.0 * 70.0));
  EXPECT_NEAR(surface_area(both[1]), M_PI * 50.0 * 50.0, 0.06 * M_PI * 50.0 * 50.0);
  o.min_depth_mm = 45;
  const std::vector<Mesh> middle = bare_pockets(disk, {circle(60.0)}, o);
  ASSERT_EQ(middle.size(), 1u);
  EXPECT_NEAR(surface_area(middle[0]), M_PI * 50.0 * 50.0, 0.06 * M_PI * 50.0 * 50.0);
  // Every face of the pocket at least the clearance from the ring (its centre; its corners to
  // within an edge).
  for (auto v : middle[0].vertices()) {
    const Vec3 p = middle[0].point(v);
    EXPECT_LE(std::hypot(p.x(), p.y()), 50.0 + 2.5);
  }
  // Too small an area: none.
  o.min_area_mm2 = 1e5;
  EXPECT_TRUE(bare_pockets(disk, {circle(60.0)}, o).empty());
}

TEST(BarePockets, NoAxisPointsNoPockets) {
  const Mesh disk = make_disk(50.0, {2.0, 0.2, 3});
  EXPECT_TRUE(bare_pockets(disk, {}, {}).empty());
}
