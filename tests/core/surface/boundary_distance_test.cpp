#include "core/surface/boundary_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/errors.h"
#include "core/samples/shapes.h"

using namespace spiralcool;

namespace {

/// Mean relative error of the BDM against an exact boundary distance, over the vertices at least
/// two mean edge lengths inside (closer in, the relative error of a single graph step dominates).
double mean_relative_error(const Mesh& mesh, int k,
                           const std::function<double(const Vec3&)>& exact) {
  BoundaryDistanceOptions o;
  o.refine = k;
  const auto bdm = boundary_distance(mesh, o);
  const double inner = 2.0 * average_edge_length(mesh);
  double sum = 0;
  int n = 0;
  for (auto v : mesh.vertices()) {
    const double d = exact(mesh.point(v));
    if (d < inner) continue;
    sum += std::abs(bdm.distance[v.idx()] - d) / d;
    ++n;
  }
  return sum / n;
}

double disk_exact(const Vec3& p) {
  return 100.0 - std::hypot(p.x(), p.y());
}
double square_exact(const Vec3& p) {
  return std::min({p.x(), p.y(), 100.0 - p.x(), 100.0 - p.y()});
}
double hemisphere_exact(const Vec3& p) {
  return 100.0 * (0.5 * M_PI - std::acos(std::clamp(p.z() / p.norm(), -1.0, 1.0)));
}

}  // namespace

TEST(BoundaryDistance, BoundaryVerticesAreZeroAndInteriorPositive) {
  Mesh disk = make_disk(50.0, {3.0, 0.25, 7});
  const auto bdm = boundary_distance(disk);
  ASSERT_TRUE(bdm.has_boundary);
  for (auto v : disk.vertices()) {
    if (disk.is_boundary(v))
      EXPECT_EQ(bdm.distance[v.idx()], 0.0);
    else
      EXPECT_GT(bdm.distance[v.idx()], 0.0);
  }
  EXPECT_EQ(bdm.graph_nodes, disk.n_vertices() + 3 * disk.n_edges());
}

TEST(BoundaryDistance, NeverBelowTheExactDistanceOnAFlatDisk) {
  // Every graph path is a polyline in the plane, so it can only be longer than the straight line
  // to the mesh's own (polygonal) boundary.
  Mesh disk = make_disk(100.0, {2.0, 0.3, 3});
  std::vector<std::pair<Vec3, Vec3>> boundary;
  for (auto e : disk.edges())
    if (disk.is_boundary(e)) {
      auto h = disk.halfedge_handle(e, 0);
      boundary.emplace_back(disk.point(disk.from_vertex_handle(h)),
                            disk.point(disk.to_vertex_handle(h)));
    }
  const auto bdm = boundary_distance(disk);
  for (auto v : disk.vertices()) {
    const Vec3& p = disk.point(v);
    double exact = 1e300;
    for (const auto& [a, b] : boundary) {
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      exact = std::min(exact, (a + t * (b - a) - p).norm());
    }
    EXPECT_GE(bdm.distance[v.idx()], exact - 1e-9);
  }
}

TEST(BoundaryDistance, DiskMatchesRadiusMinusR) {
  Mesh disk = make_disk(100.0, {1.5, 0.3, 11});
  EXPECT_LT(mean_relative_error(disk, 3, disk_exact), 0.01);
}

TEST(BoundaryDistance, SquareMatchesDistanceToNearestSide) {
  Mesh square = make_square(100.0, {1.5, 0.3, 5});
  EXPECT_LT(mean_relative_error(square, 3, square_exact), 0.01);
}

TEST(BoundaryDistance, HemisphereMatchesArcLengthToEquatorAtK3) {
  // About 20k triangles, irregular.
  Mesh hemi = make_hemisphere(100.0, {2.5, 0.3, 17});
  ASSERT_GT(hemi.n_faces(), 18000u);
  ASSERT_LT(hemi.n_faces(), 26000u);
  const double err = mean_relative_error(hemi, 3, hemisphere_exact);
  RecordProperty("mean_relative_error_k3", std::to_string(err));
  EXPECT_LT(err, 0.01);
}

TEST(BoundaryDistance, ErrorFallsAsKGrows) {
  Mesh hemi = make_hemisphere(100.0, {4.0, 0.3, 23});
  const double e0 = mean_relative_error(hemi, 0, hemisphere_exact);
  const double e1 = mean_relative_error(hemi, 1, hemisphere_exact);
  const double e3 = mean_relative_error(hemi, 3, hemisphere_exact);
  const double e6 = mean_relative_error(hemi, 6, hemisphere_exact);
  EXPECT_LT(e1, e0);
  EXPECT_LT(e3, e1);
  EXPECT_LT(e6, e3);
}

TEST(BoundaryDistance, ErrorFallsAsResolutionAndKGrowTogether) {
  // A graph metric with a fixed k is scale-invariant: on a flat patch its relative error depends on
  // the directions the refined triangle offers, not on their size (measured: 0.44–0.51 % at k = 3
  // for edges from 8 to 1 mm). What converges to the geodesic distance is the sequence with k
  // growing as the triangles shrink.
  const std::pair<double, int> steps[] = {{8.0, 1}, {4.0, 3}, {2.0, 6}};
  double previous = 1.0;
  for (const auto& [edge, k] : steps) {
    Mesh hemi = make_hemisphere(100.0, {edge, 0.3, 29});
    const double e = mean_relative_error(hemi, k, hemisphere_exact);
    EXPECT_LT(e, 0.7 * previous) << "edge " << edge << ", k " << k;
    previous = e;
  }
}

TEST(BoundaryDistance, ErrorAtK3StaysBelowOnePercentAtEveryResolution) {
  for (double edge : {8.0, 4.0, 2.0}) {
    Mesh hemi = make_hemisphere(100.0, {edge, 0.3, 29});
    EXPECT_LT(mean_relative_error(hemi, 3, hemisphere_exact), 0.01) << "edge " << edge;
  }
}

TEST(BoundaryDistance, FaceMaskMeasuresFromTheSubsetBoundary) {
  // Keep only the faces of the disk within r < 50: the BDM becomes about 50 − r.
  Mesh disk = make_disk(100.0, {2.0, 0.2, 31});
  std::vector<char> mask(disk.n_faces(), 0);
  for (auto f : disk.faces()) {
    const auto p = face_points(disk, f);
    const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
    mask[f.idx()] = c.head<2>().norm() < 50.0;
  }
  BoundaryDistanceOptions o;
  o.face_mask = &mask;
  const auto bdm = boundary_distance(disk, o);
  const Vec3 origin(0, 0, 0);
  int centre = 0;
  for (auto v : disk.vertices())
    if (disk.point(v).norm() < disk.point(disk.vertex_handle(centre)).norm()) centre = v.idx();
  EXPECT_NEAR(bdm.distance[centre], 50.0, 2.5);
  EXPECT_NEAR(bdm.max_distance, 50.0, 2.5);
  for (auto v : disk.vertices())
    if (disk.point(v).head<2>().norm() > 55.0) {
      EXPECT_TRUE(std::isinf(bdm.distance[v.idx()]));
    }
}

TEST(BoundaryDistance, ClosedSurfaceHasNoBoundary) {
  // Two hemispheres glued at the equator would need welding; a tetrahedron is enough.
  std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Mesh tet = make_mesh(p, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}});
  const auto bdm = boundary_distance(tet);
  EXPECT_FALSE(bdm.has_boundary);
  for (double d : bdm.distance) EXPECT_TRUE(std::isinf(d));
}

TEST(BoundaryDistance, RejectsNegativeRefinement) {
  Mesh disk = make_disk(10.0, {2.0, 0.0, 1});
  BoundaryDistanceOptions o;
  o.refine = -1;
  EXPECT_THROW(boundary_distance(disk, o), InputError);
}
