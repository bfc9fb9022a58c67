#include "core/samples/parts.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/errors.h"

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

// ---- By name ------------------------------------------------------------------------------------

TEST(Parts, EmbeddedPartsAreKnownByName) {
  EXPECT_EQ(embedded_part_names(), (std::vector<std::string>{"helmet", "phone-cover"}));
  const Mesh h = make_embedded_part("helmet");
  ASSERT_EQ(h.n_vertices(), helmet().n_vertices());
  for (auto v : h.vertices()) ASSERT_EQ(h.point(v), helmet().point(v));  // and deterministic
  // The phone cover by name is not built a second time here: it takes about two seconds.
}

TEST(Parts, AnUnknownNameIsAnInputErrorNamingIt) {
  for (const char* name : {"", "Helmet", "phone", "phone_cover", "helmet.stl"}) {
    try {
      make_embedded_part(name);
      ADD_FAILURE() << '"' << name << "\" was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(std::string(name) + ": not a file", 0), 0u) << e.what();
    }
  }
}
