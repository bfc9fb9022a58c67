#include "core/surface/decomposition.h"

#include <gtest/gtest.h>

#include <deque>

#include "core/errors.h"
#include "core/samples/shapes.h"
#include "core/surface/boundary_distance.h"
#include "core/surface/contours.h"

using namespace spiralcool;

namespace {

/// The properties every decomposition must have: each face in exactly one region, each region one
/// edge-connected piece, a topological disk, and ω-simple by its own freshly computed BDM.
void expect_valid(const Mesh& mesh, const DecompositionResult& d, double omega, const char* name) {
  std::vector<int> count(mesh.n_faces(), 0);
  for (const auto& r : d.regions)
    for (int f : r.faces) ++count[f];
  for (size_t f = 0; f < count.size(); ++f) ASSERT_EQ(count[f], 1) << name << " face " << f;
  for (size_t f = 0; f < count.size(); ++f) ASSERT_GT(d.face_region[f], 0) << name;
  for (const auto& r : d.regions) {
    for (int f : r.faces) EXPECT_EQ(d.face_region[f], r.id) << name;
    const Submesh s = extract_submesh(mesh, r.faces, r.cut_edges);
    EXPECT_EQ(boundary_loop_count(s.mesh), 1) << name << " region " << r.id;
    EXPECT_EQ(euler_characteristic(s.mesh), 1) << name << " region " << r.id << " is not a disk";
    const auto bdm = boundary_distance(s.mesh);
    OmegaSimpleOptions so;
    so.min_height_mm = 0.25 * omega;
    so.offset = 0.5 * omega;
    const auto topo = omega_simple(s.mesh, bdm.distance, omega, so);
    EXPECT_TRUE(topo.simple) << name << " region " << r.id << " splits at "
                             << topo.first_split_value;
    EXPECT_TRUE(r.omega_simple) << name << " region " << r.id << ": " << r.note;
    // Edge-connected: a flood over the region's faces reaches all of them.
    std::vector<char> in(mesh.n_faces(), 0), seen(mesh.n_faces(), 0);
    for (int f : r.faces) in[f] = 1;
    std::deque<int> q{r.faces.front()};
    seen[r.faces.front()] = 1;
    size_t reached = 0;
    while (!q.empty()) {
      const int f = q.front();
      q.pop_front();
      ++reached;
      for (auto g : mesh.ff_range(mesh.face_handle(f)))
        if (in[g.idx()] && !seen[g.idx()]) {
          seen[g.idx()] = 1;
          q.push_back(g.idx());
        }
    }
    EXPECT_EQ(reached, r.faces.size()) << name << " region " << r.id << " is in pieces";
  }
  EXPECT_FALSE(d.bound_hit) << name;
}

DecompositionResult run(const Mesh& mesh, double omega) {
  DecompositionOptions o;
  o.omega_mm = omega;
  return decompose(mesh, o);
}

}  // namespace

TEST(Decomposition, OmegaSimpleDiskIsNotSplit) {
  Mesh disk = make_disk(100.0, {2.5, 0.3, 3});
  const auto d = run(disk, 20.0);
  ASSERT_EQ(d.regions.size(), 1u);
  EXPECT_TRUE(d.splits.empty());
  EXPECT_EQ(d.regions[0].depth, 0);
  expect_valid(disk, d, 20.0, "disk");
}

TEST(Decomposition, DumbbellGivesTwoRegions) {
  // Two disks of radius 50 joined by a 16 mm strip.
  Mesh peanut = make_dumbbell(50.0, 70.0, 16.0, {2.5, 0.2, 5});
  const auto d = run(peanut, 20.0);
  EXPECT_EQ(d.regions.size(), 2u);
  ASSERT_FALSE(d.splits.empty());
  EXPECT_EQ(d.splits[0].loops, 2);
  EXPECT_EQ(d.splits[0].clusters, 2);
  for (const auto& r : d.regions) EXPECT_EQ(r.depth, 1);
  expect_valid(peanut, d, 20.0, "dumbbell");
  // The two lobes, left and right of the neck.
  double cx[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    for (int f : d.regions[i].faces) {
      const auto p = face_points(peanut, peanut.face_handle(f));
      cx[i] += (p[0].x() + p[1].x() + p[2].x()) / 3.0;
    }
    cx[i] /= d.regions[i].faces.size();
  }
  EXPECT_LT(cx[0] * cx[1], 0.0);
}

TEST(Decomposition, ThreeLobesGiveAtLeastThreeRegions) {
  Mesh trefoil = make_trefoil(100.0, 0.15, {2.5, 0.2, 7});
  const auto d = run(trefoil, 15.0);
  EXPECT_GE(d.regions.size(), 3u);
  expect_valid(trefoil, d, 15.0, "trefoil");
}

TEST(Decomposition, LShapeEndsInOmegaSimpleRegions) {
  Mesh l = make_l_shape(200.0, {2.5, 0.25, 9});
  const auto d = run(l, 20.0);
  EXPECT_GE(d.regions.size(), 1u);
  expect_valid(l, d, 20.0, "L");
}

TEST(Decomposition, AnnulusIsCutIntoOneDisk) {
  Mesh ring = make_annulus(100.0, 40.0, {2.5, 0.2, 11});
  ASSERT_EQ(boundary_loop_count(ring), 2);
  const auto d = run(ring, 15.0);
  ASSERT_EQ(d.regions.size(), 1u);
  EXPECT_EQ(d.regions[0].holes_cut, 1);
  EXPECT_FALSE(d.regions[0].cut_edges.empty());
  // The cut is a shortest path across the ring: about its width, 60 mm.
  double cut_length = 0;
  for (int e : d.regions[0].cut_edges) cut_length += ring.calc_edge_length(ring.edge_handle(e));
  EXPECT_NEAR(cut_length, 60.0, 6.0);
  expect_valid(ring, d, 15.0, "annulus");
}

TEST(Decomposition, AnnulusWithRingsIsLeftUncut) {
  // With ring_holes the annulus keeps its hole: every level is two loops round it, for a ring
  // path; its BDM is measured from both boundaries.
  Mesh ring = make_annulus(100.0, 40.0, {2.5, 0.2, 11});
  DecompositionOptions o;
  o.omega_mm = 20.0;
  o.ring_holes = true;
  const auto d = decompose(ring, o);
  ASSERT_EQ(d.regions.size(), 1u);
  const Region& r = d.regions[0];
  EXPECT_TRUE(r.rings);
  EXPECT_TRUE(r.omega_simple);
  EXPECT_EQ(r.holes_cut, 0);
  EXPECT_TRUE(r.cut_edges.empty());
  EXPECT_EQ(d.holes_cut, 0);
  EXPECT_EQ(boundary_loop_count(r.mesh.mesh), 2);
  EXPECT_NEAR(r.max_bdm_mm, 30.0, 1.5);  // the ridge at r = 70, 30 mm from either edge
}

TEST(Decomposition, HolesAreSplitWhereTheLevelsSplitBeforeTheyAreCut) {
  // A plate with three holes two pitches from the edges: its level m + W parts in pieces, so
  // with ring_holes it is split there first, uncut — the borders run through the gaps between the
  // holes — and only the holes left inside a region are then cut. Every region ends a disk (or a
  // ring region) and ω-simple.
  Mesh plate =
      make_plate_with_holes(200.0, {{60, 60, 20}, {145, 55, 15}, {100, 135, 25}}, {2.5, 0.2, 13});
  DecompositionOptions o;
  o.omega_mm = 20.0;
  o.ring_holes = true;
  const auto d = decompose(plate, o);
  ASSERT_FALSE(d.splits.empty());
  EXPECT_EQ(d.splits[0].depth, 0);
  EXPECT_NEAR(d.splits[0].bdm_mm, 30.0, 1e-9);  // m + W: the first level in pieces
  EXPECT_LT(d.holes_cut, 3);                    // fewer cuts than holes
  std::vector<int> count(plate.n_faces(), 0);
  for (const auto& r : d.regions) {
    for (int f : r.faces) ++count[f];
    EXPECT_TRUE(r.omega_simple) << "region " << r.id << ": " << r.note;
    const Submesh s = extract_submesh(plate, r.faces, r.cut_edges);
    EXPECT_EQ(boundary_loop_count(s.mesh), r.rings ? 2 : 1) << "region " << r.id;
  }
  for (size_t f = 0; f < count.size(); ++f) ASSERT_EQ(count[f], 1) << "face " << f;
}

TEST(Decomposition, PlateWithSeveralHoles) {
  Mesh plate = make_plate_with_holes(
      200.0, {{50, 50, 12}, {150, 60, 15}, {100, 140, 18}, {40, 160, 10}}, {2.5, 0.2, 13});
  ASSERT_EQ(boundary_loop_count(plate), 5);
  const auto d = run(plate, 15.0);
  EXPECT_EQ(d.holes_cut, 4);
  expect_valid(plate, d, 15.0, "plate with holes");
}

TEST(Decomposition, ExplicitBoundsStopSplitting) {
  Mesh trefoil = make_trefoil(100.0, 0.15, {3.0, 0.2, 7});
  DecompositionOptions o;
  o.omega_mm = 15.0;
  o.max_depth = 0;
  const auto d = decompose(trefoil, o);
  EXPECT_TRUE(d.bound_hit);
  ASSERT_EQ(d.regions.size(), 1u);
  EXPECT_FALSE(d.regions[0].omega_simple);
  EXPECT_EQ(d.regions[0].note, "splitting bound reached");
}

TEST(Decomposition, TerminatesOnEveryGeneratedSurface) {
  // Coarse and fine pitches over all shapes: every run must end with ω-simple regions or a stated
  // bound, never loop.
  const Mesh shapes[] = {make_peanut(80.0, 0.25, {3.0, 0.3, 1}),
                         make_trefoil(80.0, 0.3, {3.0, 0.3, 2}), make_l_shape(150.0, {3.0, 0.3, 3}),
                         make_annulus(80.0, 20.0, {3.0, 0.3, 4}),
                         make_square(120.0, {3.0, 0.3, 5})};
  for (const Mesh& m : shapes)
    for (double omega : {6.0, 12.0, 25.0}) {
      const auto d = run(m, omega);
      EXPECT_FALSE(d.regions.empty());
      for (const auto& r : d.regions) EXPECT_TRUE(r.omega_simple || !r.note.empty());
    }
}

TEST(Decomposition, RejectsBadOmega) {
  Mesh disk = make_disk(20.0, {2.0, 0.0, 1});
  EXPECT_THROW(run(disk, 0.0), InputError);
  EXPECT_THROW(run(disk, -5.0), InputError);
}
