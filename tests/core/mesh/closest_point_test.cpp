#include "core/mesh/closest_point.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/samples/shapes.h"

using namespace spiralcool;

namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// The closest face by brute force over every face; of equally close faces, the lowest index.
ClosestPointQuery::Hit brute_closest(const Mesh& mesh, const Vec3& q) {
  ClosestPointQuery::Hit best;
  best.distance = std::numeric_limits<double>::infinity();
  for (auto f : mesh.faces()) {
    const auto c = face_points(mesh, f);
    const Vec3 p = closest_point_on_triangle(q, c[0], c[1], c[2]);
    const double d = (p - q).norm();
    if (d < best.distance) {
      best.distance = d;
      best.point = p;
      best.face = f.idx();
    }
  }
  return best;
}

/// Random queries in the box around the mesh grown by `grow` on every side, against brute force.
void expect_brute_force_agrees(const Mesh& mesh, double grow, int queries, std::uint64_t seed,
                               const char* name) {
  Vec3 lo = mesh.point(*mesh.vertices_begin()), hi = lo;
  for (auto v : mesh.vertices()) {
    lo = lo.cwiseMin(mesh.point(v));
    hi = hi.cwiseMax(mesh.point(v));
  }
  lo.array() -= grow;
  hi.array() += grow;
  const ClosestPointQuery query(mesh);
  std::mt19937_64 rng(seed);
  for (int i = 0; i < queries; ++i) {
    const Vec3 q(uniform(rng, lo.x(), hi.x()), uniform(rng, lo.y(), hi.y()),
                 uniform(rng, lo.z(), hi.z()));
    const auto hit = query.closest(q);
    const auto ref = brute_closest(mesh, q);
    ASSERT_EQ(hit.face, ref.face) << name << " query " << i << " at " << q.transpose();
    EXPECT_EQ(hit.distance, ref.distance) << name << " query " << i;
    EXPECT_EQ(hit.point, ref.point) << name << " query " << i;
  }
}

}  // namespace

TEST(ClosestPoint, HemisphereAgreesWithBruteForce) {
  expect_brute_force_agrees(make_hemisphere(50.0, {3.0, 0.3, 5}), 30.0, 600, 1, "hemisphere");
}

TEST(ClosestPoint, DiskAgreesWithBruteForce) {
  // Flat: many faces are nearly as close as the closest, and points beyond the rim go to an edge.
  expect_brute_force_agrees(make_disk(40.0, {2.5, 0.3, 2}), 25.0, 600, 2, "disk");
}

TEST(ClosestPoint, IrregularTrianglesAgreeWithBruteForce) {
  // Long thin triangles, whose centroids are far from their corners: the search radius must
  // allow for them.
  const Mesh plate =
      make_grid_region(0, 0, 120, 12, [](double, double) { return true; }, {6.0, 0.45, 3});
  Mesh stretched = plate;
  for (auto v : stretched.vertices()) {
    Vec3 p = stretched.point(v);
    stretched.set_point(v, Vec3(p.x() * 4, p.y() * 0.25, 0.1 * std::sin(p.x())));
  }
  expect_brute_force_agrees(stretched, 20.0, 600, 3, "stretched grid");
}

TEST(ClosestPoint, OfEquallyCloseFacesTheLowestIndexIsReported) {
  // A query on a vertex is at distance 0 from every face around it.
  const Mesh disk = make_disk(30.0, {3.0, 0.3, 4});
  const ClosestPointQuery query(disk);
  for (auto v : disk.vertices()) {
    int lowest = std::numeric_limits<int>::max();
    for (auto f : disk.vf_range(v)) lowest = std::min(lowest, f.idx());
    const auto hit = query.closest(disk.point(v));
    EXPECT_EQ(hit.distance, 0.0) << v.idx();
    EXPECT_EQ(hit.face, lowest) << v.idx();
  }
}

TEST(ClosestPoint, PointsAboveAFlatDiskAreTheirHeightAway) {
  const Mesh disk = make_disk(50.0, {2.5, 0.3, 6});
  std::vector<Vec3> q;
  std::mt19937_64 rng(11);
  for (int i = 0; i < 400; ++i) {
    const double r = uniform(rng, 0, 45), phi = uniform(rng, 0, 2 * M_PI);
    q.emplace_back(r * std::cos(phi), r * std::sin(phi), (i % 2 ? 1 : -1) * uniform(rng, 0, 20));
  }
  const auto d = distance_to_mesh(disk, q);
  ASSERT_EQ(d.size(), q.size());
  for (size_t i = 0; i < q.size(); ++i) EXPECT_NEAR(d[i], std::abs(q[i].z()), 1e-12) << i;
}

TEST(ClosestPoint, PointsOffsetAlongAHemispheresNormalAreTheOffsetAway) {
  // The mesh's vertices lie on the sphere and its faces inside it, by at most the sagitta s: the
  // distance from a point at radius R + d lies between |d| − s and |d| + s.
  const double R = 50.0;
  const Mesh hemi = make_hemisphere(R, {2.0, 0.25, 8});
  double sagitta = 0;
  for (auto f : hemi.faces()) {
    const auto c = face_points(hemi, f);
    sagitta = std::max(sagitta, R - point_triangle_distance(Vec3::Zero(), c[0], c[1], c[2]));
  }
  ASSERT_GT(sagitta, 0.0);
  ASSERT_LT(sagitta, 0.05);
  std::mt19937_64 rng(13);
  for (double offset : {-10.0, -2.0, 0.0, 1.0, 5.0, 20.0}) {
    std::vector<Vec3> q;
    for (int i = 0; i < 200; ++i) {
      // Polar angles up to 70°: far enough from the rim that the closest point is not on it.
      const double theta = uniform(rng, 0, 70 * M_PI / 180), phi = uniform(rng, 0, 2 * M_PI);
      const Vec3 n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                   std::cos(theta));
      q.push_back((R + offset) * n);
    }
    const auto d = distance_to_mesh(hemi, q);
    for (size_t i = 0; i < q.size(); ++i) {
      EXPECT_GE(d[i], std::abs(offset) - sagitta - 1e-9) << offset;
      EXPECT_LE(d[i], std::abs(offset) + sagitta + 1e-9) << offset;
    }
  }
}

TEST(ClosestPoint, DistanceBelowALimitIsExactBelowItAndInfiniteAbove) {
  // Against brute force on a hemisphere: below the limit the exact distance, at or above it +inf.
  const Mesh mesh = make_hemisphere(50.0, {3.0, 0.3, 5});
  const ClosestPointQuery query(mesh);
  std::mt19937_64 rng(11);
  int below = 0, above = 0;
  for (int i = 0; i < 400; ++i) {
    const Vec3 q(uniform(rng, -80, 80), uniform(rng, -80, 80), uniform(rng, -30, 80));
    const double exact = brute_closest(mesh, q).distance;
    for (double limit : {2.0, 9.0, 30.0}) {
      const double d = query.distance_below(q, limit);
      if (exact < limit) {
        EXPECT_EQ(d, exact) << q.transpose() << " limit " << limit;
        ++below;
      } else {
        EXPECT_TRUE(std::isinf(d)) << q.transpose() << " limit " << limit;
        ++above;
      }
    }
  }
  EXPECT_GT(below, 50);  // both cases are exercised
  EXPECT_GT(above, 50);
}
