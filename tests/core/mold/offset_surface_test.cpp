#include "core/mold/offset_surface.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "core/errors.h"
#include "core/geometry.h"
#include "core/samples/parts.h"
#include "core/samples/shapes.h"
#include "tests/core/mold/icosphere.h"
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

std::string format(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

/// Smallest and largest distance of the mesh's vertices from `centre`.
std::pair<double, double> radius_range(const Mesh& m, const Vec3& centre) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (auto v : m.vertices()) {
    const double r = (m.point(v) - centre).norm();
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  return {lo, hi};
}

/// Volume enclosed by a closed mesh (positive when its faces face outwards).
double signed_volume(const Mesh& m) {
  double v = 0;
  for (auto f : m.faces()) {
    const auto c = face_points(m, f);
    v += c[0].dot(c[1].cross(c[2])) / 6.0;
  }
  return v;
}

}  // namespace

// ---- Known answers ------------------------------------------------------------------------------

// A sphere of radius R offset by l_m is the sphere of radius R + l_m about the same centre.
TEST(OffsetSurface, SphereGrowsByTheOffsetDistance) {
  const double R = 50, lm = 12.7, voxel = 2.5;
  const Vec3 centre(3.3, -1.7, 8.1);                      // off the voxel lattice
  const Mesh sphere = fixtures::icosphere(R, 5, centre);  // edges ≈ 1.7 mm, sagitta < 0.01 mm
  ASSERT_GT(signed_volume(sphere), 0.0);
  OffsetOptions o;
  o.distance_mm = lm;
  o.voxel_mm = voxel;
  const OffsetResult off = offset_surface(sphere, o);
  EXPECT_TRUE(off.signed_distance);
  EXPECT_EQ(off.voxel_mm, voxel);
  EXPECT_GT(off.active_voxels, 0u);
  EXPECT_EQ(boundary_loop_count(off.mesh), 0);
  // The sphere mesh lies between the balls of radius R − s and R (s its largest sagitta), so its
  // l_m-offset lies between the spheres R − s + l_m and R + l_m.
  double sagitta = 0;
  for (auto f : sphere.faces()) {
    const auto c = face_points(sphere, f);
    sagitta = std::max(sagitta, R - point_triangle_distance(centre, c[0], c[1], c[2]));
  }
  ASSERT_LT(sagitta, 0.01 * voxel);
  ::testing::Test::RecordProperty("sagitta_mm", format(sagitta));
  const auto [lo, hi] = radius_range(off.mesh, centre);
  ::testing::Test::RecordProperty("radius_min_mm", format(lo));
  ::testing::Test::RecordProperty("radius_max_mm", format(hi));
  EXPECT_GE(lo, R - sagitta + lm - 1e-6);
  EXPECT_LE(hi, R + lm + 1e-6);
  const double area = surface_area(off.mesh), exact = 4 * M_PI * (R + lm) * (R + lm);
  ::testing::Test::RecordProperty("area_mm2", format(area));
  EXPECT_NEAR(area, exact, 0.002 * exact);  // inscribed: a little smaller
  // Outward, and enclosing the sphere's volume.
  const double volume = signed_volume(off.mesh);
  EXPECT_NEAR(volume, 4.0 / 3.0 * M_PI * std::pow(R + lm, 3), 0.005 * volume);
  EXPECT_NEAR(average_edge_length(off.mesh), voxel, 0.3 * voxel);
}

// An open shell is offset on both sides: the hemisphere of radius R at distance d gives the
// spheres R + d and R − d joined round the rim by half a torus of tube radius d. Area
// 2π(R + d)² + 2π(R − d)² + 2π²·R·d.
TEST(OffsetSurface, OpenHemisphereIsWrappedOnBothSides) {
  const double R = 50, d = 10, voxel = 2.0;
  const Mesh hemi = make_hemisphere(R, {2.0, 0.25, 3});
  OffsetOptions o;
  o.distance_mm = d;
  o.voxel_mm = voxel;
  const OffsetResult off = offset_surface(hemi, o);
  EXPECT_FALSE(off.signed_distance);
  EXPECT_EQ(boundary_loop_count(off.mesh), 0);
  double worst = 0;
  for (size_t i = 0; i < off.mesh.n_vertices(); i += 10)
    worst = std::max(
        worst,
        std::abs(brute_distance(hemi, off.mesh.point(off.mesh.vertex_handle(static_cast<int>(i)))) -
                 d));
  ::testing::Test::RecordProperty("worst_offset_error_mm", format(worst));
  EXPECT_LT(worst, 1e-6);  // every vertex is projected to exactly d
  const double area = surface_area(off.mesh);
  const double exact =
      2 * M_PI * (R + d) * (R + d) + 2 * M_PI * (R - d) * (R - d) + 2 * M_PI * M_PI * R * d;
  ::testing::Test::RecordProperty("area_mm2", format(area));
  EXPECT_NEAR(area, exact, 0.002 * exact);
  // Above the rim plane the offset is the two spheres.
  for (auto v : off.mesh.vertices()) {
    const Vec3 p = off.mesh.point(v);
    if (p.z() < 0.5 * voxel) continue;
    const double r = p.norm();
    EXPECT_TRUE(std::abs(r - (R + d)) < 0.05 * voxel || std::abs(r - (R - d)) < 0.05 * voxel) << r;
  }
}

// ---- Bad input ----------------------------------------------------------------------------------

TEST(OffsetSurface, RejectsANonPositiveDistance) {
  const Mesh sphere = fixtures::icosphere(20, 2);
  OffsetOptions o;
  o.voxel_mm = 1;
  for (double d : {0.0, -5.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    o.distance_mm = d;
    EXPECT_THROW(offset_surface(sphere, o), InputError) << d;
  }
}

TEST(OffsetSurface, RejectsAVoxelLargerThanHalfTheDistance) {
  const Mesh sphere = fixtures::icosphere(20, 2);
  OffsetOptions o;
  o.distance_mm = 6;
  for (double voxel : {3.01, 10.0, 0.0, -1.0, std::nan("")}) {
    o.voxel_mm = voxel;
    EXPECT_THROW(offset_surface(sphere, o), InputError) << voxel;
  }
  o.voxel_mm = 3.0;  // exactly half is allowed
  EXPECT_NO_THROW(offset_surface(sphere, o));
}

TEST(OffsetSurface, RejectsAnEmptyPart) {
  // Built by make_mesh, like every mesh the stages receive.
  const Mesh empty = make_mesh({}, {}, "empty");
  ASSERT_EQ(empty.n_faces(), 0u);
  EXPECT_THROW(offset_surface(empty, OffsetOptions()), InputError);
}

// ---- The product's own parts --------------------------------------------------------------------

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
