#include "core/mesh/submesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/samples/shapes.h"

using namespace spiralcool;

namespace {

/// Faces of `mesh` whose centroid satisfies `keep`.
template <class Keep>
std::vector<int> faces_where(const Mesh& mesh, Keep keep) {
  std::vector<int> out;
  for (auto f : mesh.faces()) {
    const auto p = face_points(mesh, f);
    if (keep((p[0] + p[1] + p[2]) / 3.0)) out.push_back(f.idx());
  }
  return out;
}

/// Interior edges of `mesh` whose two ends satisfy `on`.
template <class On>
std::vector<int> edges_where(const Mesh& mesh, On on) {
  std::vector<int> out;
  for (auto e : mesh.edges()) {
    const auto h = mesh.halfedge_handle(e, 0);
    if (on(mesh.point(mesh.from_vertex_handle(h))) && on(mesh.point(mesh.to_vertex_handle(h))))
      out.push_back(e.idx());
  }
  return out;
}

/// What every submesh must satisfy: its faces are the parent's faces in the order given, with the
/// same corners in the same cyclic order, at the parent's points.
void expect_maps_back(const Mesh& parent, const std::vector<int>& faces, const Submesh& s) {
  ASSERT_EQ(s.mesh.n_faces(), faces.size());
  EXPECT_EQ(s.parent_face, faces);
  ASSERT_EQ(s.parent_vertex.size(), s.mesh.n_vertices());
  for (auto v : s.mesh.vertices())
    EXPECT_EQ(s.mesh.point(v), parent.point(parent.vertex_handle(s.parent_vertex[v.idx()])));
  for (auto f : s.mesh.faces()) {
    std::vector<int> mine, theirs;
    for (auto v : s.mesh.fv_range(f)) mine.push_back(s.parent_vertex[v.idx()]);
    for (auto v : parent.fv_range(parent.face_handle(s.parent_face[f.idx()])))
      theirs.push_back(v.idx());
    ASSERT_EQ(mine.size(), 3u);
    std::rotate(mine.begin(), std::find(mine.begin(), mine.end(), theirs[0]), mine.end());
    EXPECT_EQ(mine, theirs) << "face " << f.idx();
  }
  // Copies are ordered by parent vertex.
  EXPECT_TRUE(std::is_sorted(s.parent_vertex.begin(), s.parent_vertex.end()));
}

/// A 100 × 100 square on an unjittered 10 mm grid, so grid lines are exact.
Mesh grid_square() {
  return make_square(100.0, {10.0, 0.0, 1});
}

}  // namespace

TEST(Submesh, HalfASquareKeepsItsFacesAndVertices) {
  const Mesh sq = grid_square();
  const auto faces = faces_where(sq, [](const Vec3& c) { return c.x() < 50; });
  const Submesh s = extract_submesh(sq, faces);
  expect_maps_back(sq, faces, s);
  EXPECT_EQ(s.mesh.n_faces(), 100u);    // 5 × 10 cells of two triangles
  EXPECT_EQ(s.mesh.n_vertices(), 66u);  // 6 × 11 grid points
  EXPECT_EQ(boundary_loop_count(s.mesh), 1);
  EXPECT_EQ(euler_characteristic(s.mesh), 1);
  EXPECT_NEAR(surface_area(s.mesh), 5000.0, 1e-9);
  // The new boundary runs along x = 50: every vertex there is a boundary vertex of the submesh.
  for (auto v : s.mesh.vertices())
    if (s.mesh.point(v).x() == 50.0) {
      EXPECT_TRUE(s.mesh.is_boundary(v));
    }
}

TEST(Submesh, TheWholeMeshIsACopy) {
  const Mesh disk = make_disk(30.0, {3.0, 0.3, 2});
  std::vector<int> all(disk.n_faces());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const Submesh s = extract_submesh(disk, all);
  expect_maps_back(disk, all, s);
  EXPECT_EQ(s.mesh.n_vertices(), disk.n_vertices());
  for (size_t i = 0; i < s.parent_vertex.size(); ++i) EXPECT_EQ(s.parent_vertex[i], int(i));
  EXPECT_EQ(euler_characteristic(s.mesh), euler_characteristic(disk));
}

TEST(Submesh, FacesInAnyOrderKeepThatOrder) {
  const Mesh sq = grid_square();
  std::vector<int> faces = faces_where(sq, [](const Vec3& c) { return c.y() > 70; });
  std::reverse(faces.begin(), faces.end());
  const Submesh s = extract_submesh(sq, faces);
  expect_maps_back(sq, faces, s);
  EXPECT_EQ(boundary_loop_count(s.mesh), 1);
}

TEST(Submesh, ACutAcrossTheSquareMakesTwoPieces) {
  const Mesh sq = grid_square();
  std::vector<int> all(sq.n_faces());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const auto cut = edges_where(sq, [](const Vec3& p) { return p.x() == 50.0; });
  ASSERT_EQ(cut.size(), 10u);
  const Submesh s = extract_submesh(sq, all, cut);
  expect_maps_back(sq, all, s);
  EXPECT_EQ(s.mesh.n_vertices(), sq.n_vertices() + 11);  // the 11 points on x = 50, doubled
  EXPECT_EQ(boundary_loop_count(s.mesh), 2);
  EXPECT_EQ(euler_characteristic(s.mesh), 2);  // two disks
}

TEST(Submesh, ASlitDoublesEveryVertexButItsTip) {
  const Mesh sq = grid_square();
  std::vector<int> all(sq.n_faces());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const auto cut = edges_where(sq, [](const Vec3& p) { return p.x() == 50.0 && p.y() <= 50.0; });
  ASSERT_EQ(cut.size(), 5u);
  const Submesh s = extract_submesh(sq, all, cut);
  expect_maps_back(sq, all, s);
  EXPECT_EQ(s.mesh.n_vertices(), sq.n_vertices() + 5);  // y = 0 … 40 doubled, the tip y = 50 not
  EXPECT_EQ(boundary_loop_count(s.mesh), 1);
  EXPECT_EQ(euler_characteristic(s.mesh), 1);
  EXPECT_EQ(s.mesh.n_edges(), sq.n_edges() + 5);
}

TEST(Submesh, ACutFromHoleToRimMakesADisk) {
  // A square with a 20 × 20 hole (an annulus: χ = 0, two loops), cut along x = 50 from the hole's
  // top edge to the rim.
  const Mesh ring = make_grid_region(
      0, 0, 100, 100, [](double x, double y) { return !(x > 40 && x < 60 && y > 40 && y < 60); },
      {10.0, 0.0, 1});
  ASSERT_EQ(euler_characteristic(ring), 0);
  ASSERT_EQ(boundary_loop_count(ring), 2);
  std::vector<int> all(ring.n_faces());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const auto cut = edges_where(ring, [](const Vec3& p) { return p.x() == 50.0 && p.y() >= 60.0; });
  ASSERT_EQ(cut.size(), 4u);
  const Submesh s = extract_submesh(ring, all, cut);
  expect_maps_back(ring, all, s);
  EXPECT_EQ(euler_characteristic(s.mesh), 1);
  EXPECT_EQ(boundary_loop_count(s.mesh), 1);
  EXPECT_EQ(s.mesh.n_vertices(), ring.n_vertices() + 5);  // both ends lie on a boundary
}

TEST(Submesh, CutEdgesOutsideTheRegionOrOnItsBoundaryChangeNothing) {
  const Mesh sq = grid_square();
  const auto faces = faces_where(sq, [](const Vec3& c) { return c.x() < 50; });
  const auto cut = edges_where(sq, [](const Vec3& p) { return p.x() >= 50.0; });
  const Submesh plain = extract_submesh(sq, faces), cut_open = extract_submesh(sq, faces, cut);
  EXPECT_EQ(cut_open.parent_vertex, plain.parent_vertex);
  EXPECT_EQ(cut_open.mesh.n_edges(), plain.mesh.n_edges());
}

TEST(Submesh, PiecesTouchingAtOneVertexAreSplitThere) {
  // Two cells of a 2 × 2 grid that meet only at the centre (10, 10).
  const Mesh sq = make_square(20.0, {10.0, 0.0, 1});
  const auto faces = faces_where(sq, [](const Vec3& c) { return (c.x() < 10) == (c.y() < 10); });
  ASSERT_EQ(faces.size(), 4u);
  const Submesh s = extract_submesh(sq, faces);
  expect_maps_back(sq, faces, s);
  EXPECT_EQ(s.mesh.n_vertices(), 8u);  // the centre twice
  int centre = 0;
  for (int v : s.parent_vertex)
    if (sq.point(sq.vertex_handle(v)) == Vec3(10, 10, 0)) ++centre;
  EXPECT_EQ(centre, 2);
  EXPECT_EQ(boundary_loop_count(s.mesh), 2);
  EXPECT_EQ(euler_characteristic(s.mesh), 2);
}
