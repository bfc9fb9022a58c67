#include "core/samples/shapes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace spiralcool;

TEST(Shapes, GeneratorsAreDeterministicAndManifold) {
  for (int pass = 0; pass < 2; ++pass) {
    Mesh a = make_hemisphere(50.0, {3.0, 0.3, 5});
    Mesh b = make_hemisphere(50.0, {3.0, 0.3, 5});
    ASSERT_EQ(a.n_vertices(), b.n_vertices());
    for (auto v : a.vertices()) EXPECT_EQ(a.point(v), b.point(b.vertex_handle(v.idx())));
    EXPECT_EQ(boundary_loop_count(a), 1);
  }
  // The flat disk's area converges to πR², and every face keeps the +z orientation.
  Mesh disk = make_disk(100.0, {2.0, 0.3, 9});
  EXPECT_NEAR(surface_area(disk), M_PI * 1e4, 0.002 * M_PI * 1e4);
  for (auto f : disk.faces()) EXPECT_GT(face_normal(disk, f).z(), 0.99);
  Mesh hemi = make_hemisphere(100.0, {2.0, 0.3, 9});
  EXPECT_NEAR(surface_area(hemi), 2 * M_PI * 1e4, 0.002 * 2 * M_PI * 1e4);
  for (auto f : hemi.faces()) {
    const auto p = face_points(hemi, f);
    EXPECT_GT(face_normal(hemi, f).dot((p[0] + p[1] + p[2]).normalized()), 0.9);
  }
}
