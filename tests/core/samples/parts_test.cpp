#include "core/samples/parts.h"

#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/mesh/closest_point.h"
#include "core/mesh/submesh.h"

using namespace spiralcool;

namespace {

const Mesh& helmet() {
  static const Mesh m = make_helmet_part();
  return m;
}
const Mesh& cover() {
  static const Mesh m = make_phone_cover_part();
  return m;
}

struct Box {
  Vec3 lo, hi;
  Vec3 size() const { return hi - lo; }
};
Box box(const Mesh& m) {
  Box b{m.point(*m.vertices_begin()), m.point(*m.vertices_begin())};
  for (auto v : m.vertices()) {
    b.lo = b.lo.cwiseMin(m.point(v));
    b.hi = b.hi.cwiseMax(m.point(v));
  }
  return b;
}

/// Volume enclosed by a closed mesh, positive when its faces face outwards.
double signed_volume(const Mesh& m) {
  double v = 0;
  for (auto f : m.faces()) {
    const auto c = face_points(m, f);
    v += c[0].dot(c[1].cross(c[2])) / 6.0;
  }
  return v;
}

/// Lowest z of the vertices within the box [x0, x1] × [y0, y1].
double lowest_z_within(const Mesh& m, double x0, double x1, double y0, double y1) {
  double z = std::numeric_limits<double>::infinity();
  for (auto v : m.vertices()) {
    const Vec3& p = m.point(v);
    if (p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1) z = std::min(z, p.z());
  }
  return z;
}

}  // namespace

// ---- Helmet (paper, case study I) ---------------------------------------------------------------

TEST(Parts, HelmetIsAClosedShellOfThePapersEnvelope) {
  const Mesh& m = helmet();
  EXPECT_EQ(boundary_loop_count(m), 0);
  EXPECT_EQ(m.n_faces(), 69120u);  // docs/working-surfaces.md
  // Table 4: 229.8 × 316.6 × 157.0 mm, rim on z = 0.
  const Box b = box(m);
  EXPECT_NEAR(b.size().x(), 229.8, 1e-9);
  EXPECT_NEAR(b.size().y(), 316.6, 1e-9);
  EXPECT_NEAR(b.lo.z(), 0.0, 1e-9);
  EXPECT_NEAR(b.hi.z(), 157.0, 1e-9);
  EXPECT_NEAR(b.lo.x() + b.hi.x(), 0.0, 1e-9);  // centred on the draw axis
  EXPECT_NEAR(b.lo.y() + b.hi.y(), 0.0, 1e-9);
}

TEST(Parts, HelmetWallIsTwoAndAHalfMillimetres) {
  // The volume between the half-ellipsoids a, b, c and a − t, b − t, c − t, t = 2.5 mm:
  // (2/3)π(abc − (a − t)(b − t)(c − t)); the 240 × 72 sampling cuts it by about 0.02 %.
  const double a = 229.8 / 2, b = 316.6 / 2, c = 157.0, t = 2.5;
  const double exact = 2.0 / 3.0 * M_PI * (a * b * c - (a - t) * (b - t) * (c - t));
  const double volume = signed_volume(helmet());
  ::testing::Test::RecordProperty("volume_mm3", std::to_string(volume));
  EXPECT_GT(volume, 0.0);  // outward
  EXPECT_NEAR(volume, exact, 0.002 * exact);
  // The inside of the crown is 2.5 mm below the outside.
  EXPECT_NEAR(lowest_z_within(helmet(), -1e-9, 1e-9, -1e-9, 1e-9), c - t, 1e-9);
}

TEST(Parts, HelmetIsOpenTowardsMinusZ) {
  // The rim faces on z = 0 face down; nothing lies below them.
  int rim = 0;
  for (auto f : helmet().faces()) {
    const auto c = face_points(helmet(), f);
    if (std::max({std::abs(c[0].z()), std::abs(c[1].z()), std::abs(c[2].z())}) > 1e-9) continue;
    ++rim;
    EXPECT_LT(face_normal(helmet(), f).z(), -0.99);
  }
  EXPECT_EQ(rim, 2 * 240);
}

// ---- Phone cover (paper, case study II) ---------------------------------------------------------

// One test for the cover: it takes about two seconds to build, and every test runs in a process of
// its own.
TEST(Parts, PhoneCoverHasThePapersEnvelopeWallRibsAndBosses) {
  const Mesh& m = cover();
  EXPECT_EQ(boundary_loop_count(m), 0);
  // 219.4 × 69.68 mm across, 45.76 mm along the draw (docs/working-surfaces.md), to the level
  // set's extraction on 0.5 mm voxels.
  const Box b = box(m);
  ::testing::Test::RecordProperty("box_mm", std::to_string(b.size().x()) + " x " +
                                                std::to_string(b.size().y()) + " x " +
                                                std::to_string(b.size().z()));
  EXPECT_NEAR(b.size().x(), 219.4, 0.1);
  EXPECT_NEAR(b.size().y(), 69.68, 0.1);
  EXPECT_NEAR(b.lo.z(), 0.0, 0.1);
  EXPECT_NEAR(b.hi.z(), 45.76, 0.1);
  // Outer box minus inner box (2 mm wall, open at z = 0), plus two ribs 2 × 65.68 × 29.5 and four
  // bosses 8 × 8 × 24.5 inside the cavity.
  const double X = 219.4, Y = 69.68, Z = 45.76, w = 2.0;
  const double shell = X * Y * Z - (X - 2 * w) * (Y - 2 * w) * (Z - w);
  const double top = Z - w;  // the cavity's ceiling
  const double ribs = 2 * (2.0 * (Y - 2 * w) * (top - (top + 0.5 - 30)));
  const double bosses = 4 * (8.0 * 8.0 * (top - (top + 0.5 - 25)));
  const double exact = shell + ribs + bosses;
  const double volume = signed_volume(cover());
  ::testing::Test::RecordProperty("volume_mm3", std::to_string(volume));
  EXPECT_GT(volume, 0.0);
  EXPECT_NEAR(volume, exact, 0.01 * exact);
  // Rib bottoms 30 mm, boss bottoms 25 mm below the top of the wall they hang from.
  for (double x : {-40.0, 40.0})
    EXPECT_NEAR(lowest_z_within(cover(), x - 0.9, x + 0.9, -20, 20), top + 0.5 - 30, 0.3) << x;
  for (double x : {-80.0, 80.0})
    for (double y : {-18.0, 18.0})
      EXPECT_NEAR(lowest_z_within(cover(), x - 3.5, x + 3.5, y - 3.5, y + 3.5), top + 0.5 - 25, 0.3)
          << x << ", " << y;
  // Between them the ceiling is bare.
  EXPECT_NEAR(lowest_z_within(cover(), -5, 5, -5, 5), top, 0.3);
}

// ---- The suite of sample parts (docs/sample-parts.md) -------------------------------------------

namespace {

/// FNV-1a over the bytes of every point and the vertex indices of every face.
std::uint64_t mesh_hash(const Mesh& m) {
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&h](const void* data, size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  };
  for (auto v : m.vertices()) add(m.point(v).data(), 3 * sizeof(double));
  for (auto f : m.faces())
    for (auto v : m.fv_range(f)) {
      const int i = v.idx();
      add(&i, sizeof i);
    }
  return h;
}

/// A part built once per test process, and how long that took.
struct Built {
  Mesh mesh;
  double ms = 0;
};
Built build(Mesh (*make)()) {
  const auto t0 = std::chrono::steady_clock::now();
  Built b{make(), 0};
  b.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return b;
}

/// What every part of the suite is: a closed, 2-manifold, outward mesh of one piece with `genus`
/// through holes, of the designed outside box within a voxel, standing on z = 0, enclosing the
/// solid's volume to `volume_tolerance` (relative).
void expect_solid(const Built& b, const Box& design, int genus, double volume, double voxel_mm,
                  double volume_tolerance) {
  const Mesh& m = b.mesh;
  ::testing::Test::RecordProperty("faces", std::to_string(m.n_faces()));
  ::testing::Test::RecordProperty("build_ms", std::to_string(b.ms));
  EXPECT_EQ(boundary_loop_count(m), 0);
  for (auto e : m.edges()) ASSERT_FALSE(m.is_boundary(e)) << "edge " << e.idx();
  EXPECT_EQ(euler_characteristic(m), 2 - 2 * genus);
  EXPECT_GT(m.n_faces(), 20000u);
  EXPECT_LT(m.n_faces(), 150000u);
  const Box got = box(m);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(got.lo[i], design.lo[i], voxel_mm) << "axis " << i;
    EXPECT_NEAR(got.hi[i], design.hi[i], voxel_mm) << "axis " << i;
  }
  EXPECT_NEAR(got.lo.z(), 0.0, 1e-9);  // z = 0 lies on voxel centres: the bottom is exact
  const double v = signed_volume(m);
  ::testing::Test::RecordProperty("volume_mm3", std::to_string(v));
  ::testing::Test::RecordProperty("exact_volume_mm3", std::to_string(volume));
  EXPECT_GT(v, 0.0);  // outward
  EXPECT_NEAR(v, volume, volume_tolerance * volume);
}

/// Distance from q to the mesh.
double distance_to(const Mesh& m, const Vec3& q) {
  return ClosestPointQuery(m).closest(q).distance;
}

/// Volume of a rectangular housing standing on z = 0, open below: X × Y × Z outside, wall t, its
/// edges rounded to r outside and r − t inside (r = 0: sharp): each solid is a core box grown by
/// a ball, cut square at z = 0.
double housing_volume(double X, double Y, double Z, double t, double r) {
  auto solid = [](double p, double q, double h, double r) {  // core p × q up to h − r, ball r
    const double section = p * q + 2 * r * (p + q) + M_PI * r * r;
    return section * (h - r) + p * q * r + 0.5 * M_PI * r * r * (p + q) +
           2.0 / 3.0 * M_PI * r * r * r;
  };
  if (r == 0) return X * Y * Z - (X - 2 * t) * (Y - 2 * t) * (Z - t);
  return solid(X - 2 * r, Y - 2 * r, Z, r) - solid(X - 2 * r, Y - 2 * r, Z - t, r - t);
}

const Built& box_part() {
  static const Built b = build(make_box_part);
  return b;
}

}  // namespace

TEST(Parts, BoxIsAClosedSharpEdgedHousing) {
  const Built& b = box_part();
  expect_solid(b, {{-80, -55, 0}, {80, 55, 45}}, 0, housing_volume(160, 110, 45, 2.5, 0), 0.5,
               0.005);
  // Sharp: the mesh reaches the edges and corners of the outside and of the inside within a voxel
  // (dual contouring puts a cell's vertex at the mean of its edge crossings, cutting an edge by
  // 0.2–0.4 mm), where 5 mm fillets would leave 2.1 and 3.7 mm.
  for (const Vec3& corner : {Vec3(80, 55, 20), Vec3(0, 55, 45), Vec3(80, 55, 45),
                             Vec3(77.5, 52.5, 20), Vec3(-77.5, 0, 42.5), Vec3(77.5, 52.5, 42.5)})
    EXPECT_LT(distance_to(b.mesh, corner), 0.5) << corner.transpose();
  // Open towards −Z: the ceiling of the inside is 2.5 mm below the top.
  EXPECT_NEAR(lowest_z_within(b.mesh, -5, 5, -5, 5), 42.5, 1e-6);
}

TEST(Parts, FilletedBoxHasFiveMillimetreFilletsOutsideAndTwoAndAHalfInside) {
  const Built b = build(make_filleted_box_part);
  expect_solid(b, {{-80, -55, 0}, {80, 55, 45}}, 0, housing_volume(160, 110, 45, 2.5, 5), 0.5,
               0.005);
  // From the sharp corner of an edge, on its bisector, the fillet of radius r lies r(√2 − 1)
  // away; from a corner of three edges r(√3 − 1). Inside, the sharp corner of the inner box lies
  // in the wall, √2·2.5 − 2.5 from the inner fillet round the same axis.
  const double r = 5, edge = r * (std::sqrt(2.0) - 1), corner = r * (std::sqrt(3.0) - 1);
  const double tol = 0.15;
  EXPECT_NEAR(distance_to(b.mesh, {80, 55, 20}), edge, tol);   // vertical edge
  EXPECT_NEAR(distance_to(b.mesh, {-80, 55, 20}), edge, tol);  // its mirror
  EXPECT_NEAR(distance_to(b.mesh, {0, 55, 45}), edge, tol);    // top edges
  EXPECT_NEAR(distance_to(b.mesh, {80, 0, 45}), edge, tol);
  EXPECT_NEAR(distance_to(b.mesh, {80, 55, 45}), corner, tol);  // top corner
  EXPECT_NEAR(distance_to(b.mesh, {77.5, 52.5, 20}), 2.5 * (std::sqrt(2.0) - 1), tol);
  EXPECT_NEAR(distance_to(b.mesh, {0, 52.5, 42.5}), 2.5 * (std::sqrt(2.0) - 1), tol);
  // The flat faces are where the box's are.
  EXPECT_NEAR(distance_to(b.mesh, {80, 0, 20}), 0.0, 0.05);
  EXPECT_NEAR(distance_to(b.mesh, {0, 0, 45}), 0.0, 0.05);
  EXPECT_NEAR(lowest_z_within(b.mesh, -5, 5, -5, 5), 42.5, 1e-6);
}

TEST(Parts, RibbedBoxHasTwoRibsAndABossWithABlindHole) {
  const Built b = build(make_ribbed_box_part);
  const double ceiling = 42.5, rib = 1.8, depth = 25;
  const double ribs = rib * 105 * depth + rib * (77.5 - (-30 + 0.5 * rib)) * depth;
  const double boss = M_PI * (6 * 6 - 3 * 3) * 30;
  expect_solid(b, {{-80, -55, 0}, {80, 55, 45}}, 0,
               housing_volume(160, 110, 45, 2.5, 0) + ribs + boss, 0.5, 0.005);
  const Mesh& m = b.mesh;
  // Rib A at x = −30 across, rib B at y = 20 from it to the +X wall: 25 mm below the ceiling.
  EXPECT_NEAR(lowest_z_within(m, -30.5, -29.5, -50, 50), ceiling - depth, 0.25);
  EXPECT_NEAR(lowest_z_within(m, -25, 75, 19.5, 20.5), ceiling - depth, 0.25);
  // Their thickness: the faces 0.9 mm either side of the middle plane.
  EXPECT_NEAR(distance_to(m, {-30, 0, 30}), 0.5 * rib, 0.1);
  EXPECT_NEAR(distance_to(m, {20, 20, 30}), 0.5 * rib, 0.1);
  // The boss at (35, −22): Ø 12 mm, 30 mm tall, its Ø 6 mm hole reaching up to the ceiling.
  EXPECT_NEAR(lowest_z_within(m, 35 + 3.5, 35 + 5.5, -23, -21), ceiling - 30, 0.25);
  EXPECT_NEAR(lowest_z_within(m, 35 - 1.8, 35 + 1.8, -22 - 1.8, -22 + 1.8), ceiling, 0.25);
  EXPECT_NEAR(distance_to(m, {35, -22, 30}), 3.0, 0.1);      // hole wall
  EXPECT_NEAR(distance_to(m, {35 + 7, -22, 30}), 1.0, 0.1);  // outside of the boss
  // Elsewhere the ceiling is bare.
  EXPECT_NEAR(lowest_z_within(m, -70, -40, -40, 40), ceiling, 1e-6);
}

namespace {

/// The cup's wall profile in the (ρ, z) half-plane: the trapezoid from ρ = R0 at z = 0 to R1 at
/// z = H, its top corner rounded to r, as a polygon (the arc in `arc` pieces), counter-clockwise.
std::vector<Eigen::Vector2d> cup_profile(double R0, double R1, double H, double r, int arc) {
  const Eigen::Vector2d P(R1, H), down = Eigen::Vector2d(R0 - R1, -H).normalized(), left(-1, 0);
  const double alpha = std::acos(down.dot(left));  // the corner's interior angle
  const Eigen::Vector2d t1 = P + r / std::tan(0.5 * alpha) * down;
  const Eigen::Vector2d centre = P + r / std::sin(0.5 * alpha) * (down + left).normalized();
  std::vector<Eigen::Vector2d> poly = {{0, 0}, {R0, 0}};
  const double a0 = std::atan2(t1.y() - centre.y(), t1.x() - centre.x()), a1 = 0.5 * M_PI;
  for (int i = 0; i <= arc; ++i) {
    const double a = a0 + (a1 - a0) * i / arc;
    poly.push_back(centre + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  poly.push_back({0, H});
  return poly;
}

/// Volume of the solid swept by a profile polygon round the z axis: 2π ∫∫ ρ dA.
double revolved_volume(const std::vector<Eigen::Vector2d>& poly) {
  double m = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    m += (a.x() + b.x()) * (a.x() * b.y() - b.x() * a.y()) / 6.0;
  }
  return 2 * M_PI * m;
}

}  // namespace

TEST(Parts, CupIsARoundShellWithAFilletedBottomEdge) {
  const Built b = build(make_cup_part);
  // Outside: Ø 120 at the rim, Ø 90 at z = 80, 5 mm fillet; inside the same profile 2.5 mm in,
  // rounded to 2.5 mm round the same centre.
  const double R0 = 60, R1 = 45, H = 80, r = 5, t = 2.5;
  const double slant = std::hypot(R0 - R1, H);
  const double inner_r0 = R0 - t * slant / H;  // the side moved t along its normal, at z = 0
  const double inner_r1 = inner_r0 - (R0 - R1) * (H - t) / H;
  const double exact = revolved_volume(cup_profile(R0, R1, H, r, 2000)) -
                       revolved_volume(cup_profile(inner_r0, inner_r1, H - t, r - t, 2000));
  expect_solid(b, {{-60, -60, 0}, {60, 60, 80}}, 0, exact, 0.5, 0.005);
  // From the sharp corner of the profile (ρ = 45, z = 80) the fillet lies r / sin(α/2) − r away,
  // α the corner's angle; from the inner sharp corner, (r − t) / sin(α/2) − (r − t).
  const double alpha = std::acos(-(R0 - R1) / slant), s = std::sin(0.5 * alpha);
  for (double phi : {0.0, 1.0, 2.5, 4.0}) {
    const Vec3 dir(std::cos(phi), std::sin(phi), 0);
    EXPECT_NEAR(distance_to(b.mesh, R1 * dir + Vec3(0, 0, H)), r / s - r, 0.15) << phi;
    EXPECT_NEAR(distance_to(b.mesh, inner_r1 * dir + Vec3(0, 0, H - t)), (r - t) / s - (r - t),
                0.15)
        << phi;
    // The rim, Ø 120 at z = 0: 1 mm up, the slanted side lies (R0 − R1) / H · cos β inside R0.
    EXPECT_NEAR(distance_to(b.mesh, R0 * dir + Vec3(0, 0, 1)), (R0 - R1) / slant, 0.1) << phi;
  }
  EXPECT_NEAR(lowest_z_within(b.mesh, -5, 5, -5, 5), H - t, 1e-6);
}

namespace {

/// The blob's surface point in direction (θ, φ) from its centre (0, 0, −10).
Vec3 blob_point(double theta, double phi) {
  const Vec3 d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  return Vec3(0, 0, -10) + blob_radius(d) * d;
}

}  // namespace

TEST(Parts, BlobIsALobedSolidCutFlatByThePartingPlane) {
  const Built b = build(make_blob_part);
  // Its volume above z = 0 and its box, from the radius function: along direction d the solid
  // runs from the plane (10 / cos θ from the centre) out to r(d).
  const int n = 720;
  double volume = 0;
  Box design{Vec3::Constant(1e9), Vec3::Constant(-1e9)};
  for (int i = 0; i < n; ++i) {
    const double theta = 0.5 * M_PI * (i + 0.5) / n;
    for (int j = 0; j < 2 * n; ++j) {
      const double phi = M_PI * (j + 0.5) / n;
      const double r = (blob_point(theta, phi) - Vec3(0, 0, -10)).norm(), s = 10 / std::cos(theta);
      if (r > s)
        volume += (r * r * r - s * s * s) / 3 * std::sin(theta) * (0.5 * M_PI / n) * (M_PI / n);
    }
  }
  for (int i = 0; i <= 4 * n; ++i) {  // the box: the surface above z = 0, and its rim on z = 0
    const double theta = 0.5 * M_PI * i / (4 * n);
    for (int j = 0; j < 8 * n; ++j) {
      const Vec3 p = blob_point(theta, M_PI * j / (4 * n));
      if (p.z() < 0) continue;
      design.lo = design.lo.cwiseMin(p);
      design.hi = design.hi.cwiseMax(p);
    }
  }
  design.lo.z() = 0;
  expect_solid(b, design, 0, volume, 1.0, 0.005);
  const Mesh& m = b.mesh;
  // The surface lies where the radius function says, the lobes' tips (φ = 0°, 120°, 240°) and the
  // notches between them included.
  for (double theta : {0.2, 0.8, 1.2})
    for (int k = 0; k < 12; ++k)
      EXPECT_LT(distance_to(m, blob_point(theta, k * M_PI / 6)), 0.3) << theta << ", " << k;
  // The notches are concave: 5 mm above the plane, the point of each notch (φ = 45°, 135° …)
  // lies more than 3 mm inside the chord between the surface points 22.5° either side of it.
  auto at_height = [](double phi, double z) {  // the surface point above (cos φ, sin φ) at z
    double lo = 0.01, hi = 0.5 * M_PI;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (blob_point(mid, phi).z() > z ? lo : hi) = mid;
    }
    return blob_point(lo, phi);
  };
  for (int k = 0; k < 4; ++k) {
    const double phi = M_PI / 4 * (2 * k + 1), half = M_PI / 8;
    const Vec3 notch = at_height(phi, 5);
    const Vec3 chord = 0.5 * (at_height(phi - half, 5) + at_height(phi + half, 5));
    const Eigen::Vector2d out(std::cos(phi), std::sin(phi));
    EXPECT_GT(chord.head<2>().dot(out) - notch.head<2>().dot(out), 3.0) << k;
    EXPECT_LT(distance_to(m, notch), 0.3) << k;
    EXPECT_GT(distance_to(m, chord), 2.5) << k;  // outside the part, beyond the notch
  }
  // Flat bottom: the faces on z = 0 face down and fill the section.
  double bottom = 0;
  for (auto f : m.faces()) {
    const auto c = face_points(m, f);
    if (std::max({std::abs(c[0].z()), std::abs(c[1].z()), std::abs(c[2].z())}) > 1e-9) continue;
    EXPECT_LT(face_normal(m, f).z(), -0.99);
    bottom += 0.5 * (c[1] - c[0]).cross(c[2] - c[0]).norm();
  }
  EXPECT_GT(bottom, 0.9 * M_PI * 60 * 60);
}

TEST(Parts, HoledPlateIsATrayWithARoundHoleAndASlotThroughItsTop) {
  const Built b = build(make_holed_plate_part);
  const double t = 2.5, hole = M_PI * 20 * 20, slot = 36 * 14 + M_PI * 7 * 7;
  expect_solid(b, {{-90, -60, 0}, {90, 60, 15}}, 2,
               housing_volume(180, 120, 15, t, 0) - t * (hole + slot), 0.5, 0.005);
  const Mesh& m = b.mesh;
  // Nothing within the hole (Ø 40 at (−45, 10)) or the slot (50 × 14 at (45, −25)); their walls
  // are where they were designed.
  for (auto v : m.vertices()) {
    const Vec3& p = m.point(v);
    ASSERT_GT(std::hypot(p.x() + 45, p.y() - 10), 20 - 0.5) << p.transpose();
    const double along = std::clamp(p.x(), 27.0, 63.0);
    ASSERT_GT(std::hypot(p.x() - along, p.y() + 25), 7 - 0.5) << p.transpose();
  }
  EXPECT_NEAR(distance_to(m, {-45, 10, 14}), 20.0, 0.1);
  EXPECT_NEAR(distance_to(m, {45, -25, 14}), 7.0, 0.1);
  EXPECT_NEAR(lowest_z_within(m, -5, 5, 20, 40), 15 - t, 1e-6);  // the top, 2.5 mm thick
}

TEST(Parts, SuitePartsAreTheSameBytesOnOneThreadAndOnMany) {
  for (auto make : {make_box_part, make_filleted_box_part, make_ribbed_box_part, make_cup_part,
                    make_blob_part, make_holed_plate_part}) {
    const std::uint64_t many = mesh_hash(make());
    std::uint64_t one = 0;
    {
      tbb::global_control only(tbb::global_control::max_allowed_parallelism, 1);
      one = mesh_hash(make());
    }
    EXPECT_EQ(one, many);
  }
}

// ---- By name ------------------------------------------------------------------------------------

TEST(Parts, EmbeddedPartsAreKnownByName) {
  EXPECT_EQ(embedded_part_names(),
            (std::vector<std::string>{"helmet", "phone-cover", "box", "filleted-box", "ribbed-box",
                                      "cup", "blob", "holed-plate"}));
  const Mesh h = make_embedded_part("helmet");
  ASSERT_EQ(h.n_vertices(), helmet().n_vertices());
  for (auto v : h.vertices()) ASSERT_EQ(h.point(v), helmet().point(v));  // and deterministic
  // The phone cover by name is not built a second time here: it takes about two seconds.
  EXPECT_EQ(mesh_hash(make_embedded_part("box")), mesh_hash(box_part().mesh));
}

TEST(Parts, AnUnknownNameIsAnInputErrorNamingIt) {
  for (const char* name : {"", "Helmet", "phone", "phone_cover", "helmet.stl", "filleted_box"}) {
    try {
      make_embedded_part(name);
      ADD_FAILURE() << '"' << name << "\" was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                std::string(name) +
                    ": not a file and not an embedded part (helmet, phone-cover, box, "
                    "filleted-box, ribbed-box, cup, blob, holed-plate)");
    }
  }
}
