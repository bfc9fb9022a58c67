#include "core/mold/offset_surface.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/geometry.h"
#include "core/samples/parts.h"
#include "tests/core/mold/self_intersection.h"

using namespace spiralcool;

namespace {

const Mesh& helmet() {
  static const Mesh m = make_helmet_part();
  return m;
}

/// Distance from p to the part by brute force over every triangle: independent of both the level
/// set and the k-d tree the offset is built with.
double brute_distance(const Mesh& part, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (auto f : part.faces()) {
    const auto c = face_points(part, f);
    best = std::min(best, point_triangle_distance(p, c[0], c[1], c[2]));
  }
  return best;
}

/// Smallest interior angle (degrees) of every face: near-regular triangles keep it above 10°.
double smallest_angle(const Mesh& m) {
  double worst = 180;
  for (auto f : m.faces()) {
    const auto c = face_points(m, f);
    for (int i = 0; i < 3; ++i) {
      const Vec3 a = (c[(i + 1) % 3] - c[i]).normalized(), b = (c[(i + 2) % 3] - c[i]).normalized();
      worst = std::min(worst, std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180.0 / M_PI);
    }
  }
  return worst;
}

}  // namespace

TEST(OffsetSurface, HelmetOffsetLiesAtTheChannelDepth) {
  const double lm = 12.7;
  OffsetOptions o;
  o.distance_mm = lm;
  o.voxel_mm = 2.5;
  const OffsetResult off = offset_surface(helmet(), o);
  EXPECT_TRUE(off.signed_distance);
  EXPECT_EQ(boundary_loop_count(off.mesh), 0);  // closed round the closed part
  // Every 50th vertex, by brute force: within 2 % of l_m.
  double worst = 0;
  for (size_t i = 0; i < off.mesh.n_vertices(); i += 50) {
    const double d =
        brute_distance(helmet(), off.mesh.point(off.mesh.vertex_handle(static_cast<int>(i))));
    worst = std::max(worst, std::abs(d - lm));
  }
  ::testing::Test::RecordProperty("worst_offset_error_mm", std::to_string(worst));
  EXPECT_LT(worst, 0.02 * lm);
  // Near-regular triangles about a voxel across, and no face crossing another.
  EXPECT_NEAR(average_edge_length(off.mesh), 2.5, 0.5);
  EXPECT_GT(smallest_angle(off.mesh), 10.0);
  EXPECT_EQ(fixtures::self_intersections(off.mesh), 0);
}

TEST(OffsetSurface, PhoneCoverOffsetIsCleanAtItsCreases) {
  // The ribs and bosses make concave corners, where the projection onto l_m moves vertices most.
  const Mesh cover = make_phone_cover_part();
  OffsetOptions o;
  o.distance_mm = 11.0;
  o.voxel_mm = 21.4 / 8;
  const OffsetResult off = offset_surface(cover, o);
  EXPECT_EQ(boundary_loop_count(off.mesh), 0);
  EXPECT_GT(smallest_angle(off.mesh), 10.0);
  EXPECT_EQ(fixtures::self_intersections(off.mesh), 0);
  double worst = 0;
  for (size_t i = 0; i < off.mesh.n_vertices(); i += 25)
    worst = std::max(
        worst, std::abs(brute_distance(
                            cover, off.mesh.point(off.mesh.vertex_handle(static_cast<int>(i)))) -
                        11.0));
  ::testing::Test::RecordProperty("worst_offset_error_mm", std::to_string(worst));
  EXPECT_LT(worst, 0.02 * 11.0);
}

TEST(OffsetSurface, SelfIntersectionCheckFindsACrossing) {
  // Two triangles piercing each other, and two apart: the check must see the first pair only.
  const Mesh crossing =
      make_mesh({{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {2, 2, -5}, {3, 2, 5}, {2, 3, 5}},
                {{0, 1, 2}, {3, 4, 5}});
  EXPECT_EQ(fixtures::self_intersections(crossing), 1);
  const Mesh apart = make_mesh({{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {2, 2, 1}, {3, 2, 5}, {2, 3, 5}},
                               {{0, 1, 2}, {3, 4, 5}});
  EXPECT_EQ(fixtures::self_intersections(apart), 0);
}
