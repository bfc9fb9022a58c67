#include "core/mold/mold_halves.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "core/errors.h"
#include "core/samples/shapes.h"
#include "tests/core/mold/icosphere.h"

using namespace spiralcool;

namespace {

const double kR = 50, kLm = 12.7, kRo = kR + kLm;

/// The part, a closed sphere of radius 50, and its offset, the sphere of radius 62.7.
const Mesh& part_sphere() {
  static const Mesh m = fixtures::icosphere(kR, 4);
  return m;
}
const Mesh& offset_sphere() {
  static const Mesh m = fixtures::icosphere(kRo, 5);
  return m;
}

/// Area of the zone of the sphere of radius r between two heights (Archimedes: 2πr·Δh).
double zone(double r, double h0, double h1) {
  return 2 * M_PI * r * (std::min(h1, r) - std::max(h0, -r));
}

Vec3 centroid(const Mesh& m, int face) {
  const auto c = face_points(m, m.face_handle(face));
  return (c[0] + c[1] + c[2]) / 3.0;
}

/// Meshes side by side as one mesh, each moved by its offset.
Mesh joined(const std::vector<std::pair<const Mesh*, Vec3>>& parts) {
  std::vector<Vec3> points;
  std::vector<Face> faces;
  for (const auto& [m, shift] : parts) {
    const int base = static_cast<int>(points.size());
    for (auto v : m->vertices()) points.push_back(m->point(v) + shift);
    for (auto f : m->faces()) {
      Face t;
      int k = 0;
      for (auto v : m->fv_range(f)) t[k++] = base + v.idx();
      faces.push_back(t);
    }
  }
  return make_mesh(points, faces, "joined");
}

/// Every face of the offset in at most one half, and the areas adding up.
void expect_partition(const Mesh& offset, const MoldHalvesResult& r) {
  std::set<int> seen;
  for (const MoldHalf* h : {&r.cavity, &r.core}) {
    ASSERT_EQ(h->source_face.size(), h->mesh.n_faces()) << h->name;
    for (int f : h->source_face) EXPECT_TRUE(seen.insert(f).second) << "face " << f << " twice";
    EXPECT_NEAR(h->area_mm2, surface_area(h->mesh), 1e-9 * h->area_mm2) << h->name;
  }
  EXPECT_NEAR(r.cavity.area_mm2 + r.core.area_mm2 + r.trimmed_area_mm2 + r.undercut_area_mm2 +
                  r.dropped_piece_area_mm2,
              surface_area(offset), 1e-6 * surface_area(offset));
}

MoldHalvesOptions split_at_zero(const Vec3& draw = Vec3::UnitZ()) {
  MoldHalvesOptions o;
  o.draw = draw;
  o.parting_height_mm = 0.0;
  o.parting_clearance_mm = 10.0;
  return o;
}

}  // namespace

// ---- Known answers ------------------------------------------------------------------------------

// Split along +Z at the equator: the cavity is the cap above the clearance, the core the cap below
// it, each of area 2πr(r − c); the band |z| < c between them is trimmed.
TEST(MoldHalves, SphereSplitsIntoItsUpperAndLowerCaps) {
  const double c = 10;
  const MoldHalvesResult r = split_mold_halves(offset_sphere(), part_sphere(), split_at_zero());
  expect_partition(offset_sphere(), r);
  EXPECT_EQ(r.cavity.name, "cavity");
  EXPECT_EQ(r.core.name, "core");
  EXPECT_EQ(r.parting_height_mm, 0.0);
  EXPECT_EQ(r.undercut_faces, 0);
  EXPECT_EQ(r.dropped_pieces, 0);
  EXPECT_EQ(r.cavity.pieces, 1);
  EXPECT_EQ(r.core.pieces, 1);
  EXPECT_EQ(boundary_loop_count(r.cavity.mesh), 1);
  EXPECT_EQ(boundary_loop_count(r.core.mesh), 1);
  for (int f : r.cavity.source_face) EXPECT_GE(centroid(offset_sphere(), f).z(), c);
  for (int f : r.core.source_face) EXPECT_LE(centroid(offset_sphere(), f).z(), -c);
  // Faces are assigned by their centres, so the edges of the caps are ragged by a face or so.
  const double cap = zone(kRo, c, kRo), band = zone(kRo, -c, c);
  ::testing::Test::RecordProperty("cavity_area_mm2", std::to_string(r.cavity.area_mm2));
  ::testing::Test::RecordProperty("core_area_mm2", std::to_string(r.core.area_mm2));
  ::testing::Test::RecordProperty("trimmed_area_mm2", std::to_string(r.trimmed_area_mm2));
  EXPECT_NEAR(r.cavity.area_mm2, cap, 0.01 * cap);
  EXPECT_NEAR(r.core.area_mm2, cap, 0.01 * cap);
  EXPECT_NEAR(r.trimmed_area_mm2, band, 0.03 * band);
}

// A tilted draw direction tilts the split with it (and need not be a unit vector).
TEST(MoldHalves, TiltedDrawTiltsTheSplit) {
  const double c = 10;
  const Vec3 draw(1, 0, 1);
  const MoldHalvesResult r = split_mold_halves(offset_sphere(), part_sphere(), split_at_zero(draw));
  expect_partition(offset_sphere(), r);
  const Vec3 d = draw.normalized();
  for (int f : r.cavity.source_face) EXPECT_GE(centroid(offset_sphere(), f).dot(d), c);
  for (int f : r.core.source_face) EXPECT_LE(centroid(offset_sphere(), f).dot(d), -c);
  const double cap = zone(kRo, c, kRo);
  EXPECT_NEAR(r.cavity.area_mm2, cap, 0.01 * cap);
  EXPECT_NEAR(r.core.area_mm2, cap, 0.01 * cap);
  EXPECT_EQ(r.undercut_faces, 0);
  EXPECT_EQ(r.cavity.pieces, 1);
  EXPECT_EQ(r.core.pieces, 1);
}

TEST(MoldHalves, ThePartingClearanceSetsTheTrimmedBand) {
  for (double c : {0.0, 5.0, 25.0}) {
    MoldHalvesOptions o = split_at_zero();
    o.parting_clearance_mm = c;
    const MoldHalvesResult r = split_mold_halves(offset_sphere(), part_sphere(), o);
    expect_partition(offset_sphere(), r);
    const double cap = zone(kRo, c, kRo);
    EXPECT_NEAR(r.cavity.area_mm2, cap, 0.01 * cap) << c;
    EXPECT_NEAR(r.core.area_mm2, cap, 0.01 * cap) << c;
  }
}

TEST(MoldHalves, ByDefaultThePartingPlaneIsThePartsLowestPoint) {
  MoldHalvesOptions o;
  const MoldHalvesResult r = split_mold_halves(offset_sphere(), part_sphere(), o);
  EXPECT_NEAR(r.parting_height_mm, -kR, 1e-9);  // the sphere's south pole
  o.draw = -Vec3::UnitX();
  EXPECT_NEAR(split_mold_halves(offset_sphere(), part_sphere(), o).parting_height_mm, -kR, 1e-9);
}

TEST(MoldHalves, FacesOutsideTheBlockAreTrimmed) {
  // A block whose top is at z = 30 keeps of the cavity only the zone 10 < z < 30.
  MoldHalvesOptions o = split_at_zero();
  o.block = std::array<double, 6>{-100, -100, -100, 100, 100, 30};
  const MoldHalvesResult r = split_mold_halves(offset_sphere(), part_sphere(), o);
  expect_partition(offset_sphere(), r);
  const double kept = zone(kRo, 10, 30), cap = zone(kRo, 10, kRo);
  EXPECT_NEAR(r.cavity.area_mm2, kept, 0.02 * kept);
  EXPECT_NEAR(r.core.area_mm2, cap, 0.01 * cap);
  for (int f : r.cavity.source_face) EXPECT_LE(centroid(offset_sphere(), f).z(), 30.0);
}

// A surface between two sheets of the part sees the part both ways: all of it is undercut.
TEST(MoldHalves, FacesThatSeeThePartBothWaysAreUndercuts) {
  const Mesh sheet = make_square(100.0, {10.0, 0.0, 1});
  const Mesh part = joined({{&sheet, Vec3(-50, -50, 20)}, {&sheet, Vec3(-50, -50, -20)}});
  const Mesh between = make_square(60.0, {5.0, 0.0, 2});
  const Mesh offset = joined({{&between, Vec3(-30, -30, 0)}});
  const MoldHalvesResult r = split_mold_halves(offset, part, MoldHalvesOptions());
  EXPECT_EQ(r.parting_height_mm, -20.0);
  EXPECT_EQ(r.undercut_faces, static_cast<int>(offset.n_faces()));
  EXPECT_NEAR(r.undercut_area_mm2, 3600.0, 1e-9);
  EXPECT_EQ(r.cavity.mesh.n_faces(), 0u);
  EXPECT_EQ(r.core.mesh.n_faces(), 0u);
  EXPECT_EQ(r.cavity.pieces + r.core.pieces, 0);
}

// Of a half's connected pieces, those below min_piece_share of its largest are dropped.
TEST(MoldHalves, PiecesBelowTheShareOfTheLargestAreDropped) {
  const Mesh plate = make_square(200.0, {10.0, 0.0, 1});
  const Mesh part = joined({{&plate, Vec3(-100, -100, 0)}});
  const Mesh big = make_square(80.0, {5.0, 0.0, 3}), small = make_square(10.0, {5.0, 0.0, 4});
  const Mesh offset = joined({{&big, Vec3(-90, -40, 20)}, {&small, Vec3(50, 0, 20)}});
  MoldHalvesOptions o = split_at_zero();
  const MoldHalvesResult r = split_mold_halves(offset, part, o);
  expect_partition(offset, r);
  EXPECT_EQ(r.cavity.pieces, 1);
  EXPECT_EQ(r.dropped_pieces, 1);
  EXPECT_NEAR(r.dropped_piece_area_mm2, 100.0, 1e-9);
  EXPECT_NEAR(r.cavity.area_mm2, 6400.0, 1e-9);
  EXPECT_EQ(r.core.mesh.n_faces(), 0u);
  // At a share of 1 % the small piece (1.6 %) stays.
  o.min_piece_share = 0.01;
  const MoldHalvesResult all = split_mold_halves(offset, part, o);
  EXPECT_EQ(all.cavity.pieces, 2);
  EXPECT_EQ(all.dropped_pieces, 0);
  EXPECT_NEAR(all.cavity.area_mm2, 6500.0, 1e-9);
}

// ---- Bad input ----------------------------------------------------------------------------------

TEST(MoldHalves, RejectsAZeroDrawDirection) {
  MoldHalvesOptions o;
  o.draw = Vec3::Zero();
  EXPECT_THROW(split_mold_halves(offset_sphere(), part_sphere(), o), InputError);
}

TEST(MoldHalves, RejectsANonFiniteDrawDirection) {
  MoldHalvesOptions o;
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    o.draw = Vec3(0, bad, 1);
    EXPECT_THROW(split_mold_halves(offset_sphere(), part_sphere(), o), InputError) << bad;
  }
}
