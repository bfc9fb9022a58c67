#include "core/mesh/mesh.h"

#include <gtest/gtest.h>

#include "core/errors.h"

using namespace spiralcool;

TEST(Mesh, BuildsTwoTrianglesWithOneBoundaryLoop) {
  std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  Mesh m = make_mesh(p, {{0, 1, 2}, {0, 2, 3}});
  EXPECT_EQ(m.n_faces(), 2u);
  EXPECT_EQ(boundary_loop_count(m), 1);
  EXPECT_NEAR(surface_area(m), 1.0, 1e-15);
  EXPECT_NEAR(bounding_box_diagonal(m), std::sqrt(2.0), 1e-15);
}

TEST(Mesh, RejectsNonManifoldEdge) {
  // Three triangles on one edge.
  std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  EXPECT_THROW(make_mesh(p, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}), InputError);
}
