#include "core/samples/shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/mesh/submesh.h"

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

namespace {

/// Same options, same mesh: every point and every face.
void expect_identical(const Mesh& a, const Mesh& b, const char* name) {
  ASSERT_EQ(a.n_vertices(), b.n_vertices()) << name;
  ASSERT_EQ(a.n_faces(), b.n_faces()) << name;
  for (auto v : a.vertices()) ASSERT_EQ(a.point(v), b.point(b.vertex_handle(v.idx()))) << name;
  for (auto f : a.faces()) {
    std::vector<int> fa, fb;
    for (auto v : a.fv_range(f)) fa.push_back(v.idx());
    for (auto v : b.fv_range(b.face_handle(f.idx()))) fb.push_back(v.idx());
    ASSERT_EQ(fa, fb) << name << " face " << f.idx();
  }
}

/// The properties of every flat generated surface: open, one piece of the expected topology, each
/// face facing +z, edges about the requested length.
void expect_flat(const Mesh& m, int loops, double edge_mm, const char* name) {
  EXPECT_EQ(boundary_loop_count(m), loops) << name;
  EXPECT_EQ(euler_characteristic(m), 2 - loops) << name;  // a disk with loops − 1 holes
  for (auto f : m.faces()) {
    ASSERT_GT(face_normal(m, f).z(), 0.99) << name << " face " << f.idx();
    for (const Vec3& p : face_points(m, f)) ASSERT_EQ(p.z(), 0.0) << name;
  }
  EXPECT_NEAR(average_edge_length(m), edge_mm, 0.3 * edge_mm) << name;
}

Eigen::Vector3d box_size(const Mesh& m) {
  Vec3 lo = m.point(*m.vertices_begin()), hi = lo;
  for (auto v : m.vertices()) {
    lo = lo.cwiseMin(m.point(v));
    hi = hi.cwiseMax(m.point(v));
  }
  return hi - lo;
}

/// Area of the half-ellipsoid z ≥ 0 with semi-axes a, b, c, by the midpoint rule in (θ, φ).
double half_ellipsoid_area(double a, double b, double c) {
  const int n = 600;
  double sum = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double t = 0.5 * M_PI * (i + 0.5) / n, p = 2 * M_PI * (j + 0.5) / n;
      const double st = std::sin(t), ct = std::cos(t);
      sum += st * std::sqrt(c * c * b * b * st * st * std::cos(p) * std::cos(p) +
                            c * c * a * a * st * st * std::sin(p) * std::sin(p) +
                            a * a * b * b * ct * ct);
    }
  return sum * (0.5 * M_PI / n) * (2 * M_PI / n);
}

}  // namespace

// ---- Known sizes --------------------------------------------------------------------------------

TEST(Shapes, DiskHasAreaPiRSquaredAndOneBoundaryLoop) {
  const Mesh m = make_disk(60.0, {2.0, 0.3, 3});
  expect_flat(m, 1, 2.0, "disk");
  EXPECT_NEAR(surface_area(m), M_PI * 3600, 0.002 * M_PI * 3600);
  // The rim is not jittered: every boundary vertex lies on the circle.
  for (auto v : m.vertices())
    if (m.is_boundary(v)) {
      EXPECT_NEAR(m.point(v).norm(), 60.0, 1e-9);
    }
}

TEST(Shapes, SquareIsExactlyItsSide) {
  const Mesh m = make_square(100.0, {2.5, 0.3, 4});
  expect_flat(m, 1, 2.5 * 1.2, "square");  // the diagonals lengthen the mean edge
  EXPECT_NEAR(surface_area(m), 1e4, 1e-6);
  EXPECT_NEAR(box_size(m).x(), 100.0, 1e-12);
  EXPECT_NEAR(box_size(m).y(), 100.0, 1e-12);
}

TEST(Shapes, AnnulusHasTwoLoopsAndTheAreaBetweenItsRadii) {
  // 100 / 2 = 50 rings of 2 mm, so the inner radius 40 falls on a ring.
  const Mesh m = make_annulus(100.0, 40.0, {2.0, 0.2, 5});
  expect_flat(m, 2, 2.0, "annulus");
  const double exact = M_PI * (100.0 * 100.0 - 40.0 * 40.0);
  EXPECT_NEAR(surface_area(m), exact, 0.005 * exact);
  for (auto v : m.vertices()) EXPECT_GE(m.point(v).norm(), 40.0 - 0.2 * 2.0 - 1e-9);
}

TEST(Shapes, PlateWithHolesHasOneLoopPerHoleAndLosesTheirArea) {
  const std::vector<Hole> holes = {{50, 50, 12}, {150, 60, 15}, {100, 140, 18}, {40, 160, 10}};
  const double h = 2.5;
  const Mesh m = make_plate_with_holes(200.0, holes, {h, 0.2, 6});
  expect_flat(m, 1 + static_cast<int>(holes.size()), h * 1.2, "plate");
  // Holes are cut cell by cell: their area is right to about half a cell along their rims.
  double exact = 200.0 * 200.0, rims = 0;
  for (const Hole& hole : holes) {
    exact -= M_PI * hole.radius_mm * hole.radius_mm;
    rims += 2 * M_PI * hole.radius_mm;
  }
  EXPECT_NEAR(surface_area(m), exact, 0.5 * h * rims);
  EXPECT_EQ(make_plate_with_holes(200.0, {}, {h, 0.2, 6}).n_faces(),
            make_square(200.0, {h, 0.2, 6}).n_faces());
}

TEST(Shapes, LShapeIsThreeQuartersOfItsSquare) {
  const Mesh m = make_l_shape(200.0, {2.5, 0.25, 7});
  expect_flat(m, 1, 2.5 * 1.2, "L");
  // The inner sides' vertices are jittered like interior ones: their area moves a little.
  EXPECT_NEAR(surface_area(m), 30000.0, 0.003 * 30000.0);
  EXPECT_NEAR(box_size(m).x(), 200.0, 1e-9);
  EXPECT_NEAR(box_size(m).y(), 200.0, 1e-9);
}

TEST(Shapes, PeanutHasItsScaledDisksAreaAndNeck) {
  // y scaled by n + (1 − n)(x/R)²: area πR²(n + (1 − n)/4), a neck 2nR wide at x = 0.
  const double R = 80, n = 0.3;
  const Mesh peanut = make_peanut(R, n, {2.0, 0.25, 8});
  expect_flat(peanut, 1, 2.0, "peanut");
  const double exact = M_PI * R * R * (n + (1 - n) / 4);
  EXPECT_NEAR(surface_area(peanut), exact, 0.005 * exact);
  double neck = 0;
  for (auto v : peanut.vertices())
    if (std::abs(peanut.point(v).x()) < 2.0) neck = std::max(neck, std::abs(peanut.point(v).y()));
  EXPECT_NEAR(2 * neck, 2 * n * R, 0.5);
}

TEST(Shapes, TrefoilHasItsScaledDisksArea) {
  // Radius scaled by s(φ) = a + b·cos 3φ, a = (1 + n)/2, b = (1 − n)/2: area πR²(a² + b²/2).
  const double R = 80, n = 0.3;
  const Mesh trefoil = make_trefoil(R, n, {2.0, 0.25, 9});
  EXPECT_EQ(boundary_loop_count(trefoil), 1);
  EXPECT_EQ(euler_characteristic(trefoil), 1);
  const double a = (1 + n) / 2, b = (1 - n) / 2;
  const double exact = M_PI * R * R * (a * a + b * b / 2);
  EXPECT_NEAR(surface_area(trefoil), exact, 0.005 * exact);
  // The lobes' tips at φ = 0, 120°, 240° reach R; the necks between them n·R.
  double tip = 0, neck = R;
  for (auto v : trefoil.vertices()) {
    if (!trefoil.is_boundary(v)) continue;
    const Vec3 p = trefoil.point(v);
    const double phi = std::atan2(p.y(), p.x());
    if (std::abs(std::cos(3 * phi) - 1) < 1e-3) tip = std::max(tip, p.norm());
    if (std::abs(std::cos(3 * phi) + 1) < 1e-3) neck = std::min(neck, p.norm());
  }
  EXPECT_NEAR(tip, R, 0.05);
  EXPECT_NEAR(neck, n * R, 0.05);
}

// The rings round the centre are too coarse to follow the lobes (ring 1 has six vertices): scaled
// by s(φ) at their own vertices, 1–7 of their faces turned over (make_trefoil now fades the lobes
// out there). Every neck ratio and size the tests and benchmarks use, with and without jitter.
TEST(Shapes, TrefoilFacesAllFaceUp) {
  auto expect_up = [](const Mesh& m, const std::string& what) {
    for (auto f : m.faces()) ASSERT_GT(face_normal(m, f).z(), 0.0) << what << " face " << f.idx();
  };
  for (double n : {0.15, 0.3, 0.5})
    for (double jitter : {0.0, 0.25})
      for (std::uint64_t seed = 1; seed <= 6; ++seed)
        expect_up(make_trefoil(80, n, {2.0, jitter, seed}), "n " + std::to_string(n) + " jitter " +
                                                                std::to_string(jitter) + " seed " +
                                                                std::to_string(seed));
  expect_up(make_trefoil(100, 0.15, {2.5, 0.2, 7}), "decomposition");
  expect_up(make_trefoil(100, 0.15, {3.0, 0.2, 7}), "decomposition, coarse");
  expect_up(make_trefoil(80, 0.3, {3.0, 0.3, 2}), "decomposition, 0.3");
  expect_up(make_trefoil(40, 0.3, {2.0, 0.25, 1}), "small");
  expect_up(make_trefoil(130, 0.15, {1.45, 0.2, 7}), "benchmark");
}

TEST(Shapes, DumbbellIsTwoDisksAndItsNeck) {
  const double L = 50, d = 70, neck = 16, h = 2.0;
  const Mesh m = make_dumbbell(L, d, neck, {h, 0.2, 10});
  expect_flat(m, 1, h * 1.2, "dumbbell");
  // Two disks, plus the strip |y| < neck/2 where it lies outside both.
  double strip = 0;
  const int steps = 10000;
  for (int i = 0; i < steps; ++i) {
    const double y = -0.5 * neck + neck * (i + 0.5) / steps;
    strip += 2 * std::max(0.0, d - std::sqrt(L * L - y * y)) * neck / steps;
  }
  const double exact = 2 * M_PI * L * L + strip;
  EXPECT_NEAR(surface_area(m), exact, 0.5 * h * (4 * M_PI * L));
  EXPECT_NEAR(box_size(m).x(), 2 * (d + L), 2 * h);
  EXPECT_NEAR(box_size(m).y(), 2 * L, 2 * h);
}

TEST(Shapes, GridRegionAddsCellsWhereItWouldPinch) {
  // Two cells of a 2 × 2 grid meeting at one corner: the other two are added.
  const Mesh m = make_grid_region(
      0, 0, 20, 20, [](double x, double y) { return (x < 10) == (y < 10); }, {10.0, 0.0, 1});
  EXPECT_NEAR(surface_area(m), 400.0, 1e-9);
  EXPECT_EQ(boundary_loop_count(m), 1);
  // Without a pinch nothing is added.
  const Mesh half =
      make_grid_region(0, 0, 20, 20, [](double x, double) { return x < 10; }, {10.0, 0.0, 1});
  EXPECT_NEAR(surface_area(half), 200.0, 1e-9);
}

TEST(Shapes, DomeHasItsSemiAxesAndTheEllipsoidsArea) {
  const double a = 60, b = 90, c = 40;
  const Mesh m = make_dome(a, b, c, {2.0, 0.25, 11});
  EXPECT_EQ(boundary_loop_count(m), 1);
  EXPECT_EQ(euler_characteristic(m), 1);
  const Vec3 size = box_size(m);
  EXPECT_NEAR(size.x(), 2 * a, 0.01);
  EXPECT_NEAR(size.y(), 2 * b, 0.01);
  EXPECT_NEAR(size.z(), c, 1e-9);
  const double exact = half_ellipsoid_area(a, b, c);
  EXPECT_NEAR(surface_area(m), exact, 0.003 * exact);
  // Every vertex on the ellipsoid, every face facing out.
  for (auto v : m.vertices()) {
    const Vec3 p = m.point(v);
    EXPECT_NEAR(p.x() * p.x() / (a * a) + p.y() * p.y() / (b * b) + p.z() * p.z() / (c * c), 1.0,
                1e-12);
  }
  for (auto f : m.faces()) {
    const auto p = face_points(m, f);
    const Vec3 centre = (p[0] + p[1] + p[2]) / 3.0;
    const Vec3 gradient(centre.x() / (a * a), centre.y() / (b * b), centre.z() / (c * c));
    EXPECT_GT(face_normal(m, f).dot(gradient.normalized()), 0.9);
  }
  // A dome of three equal semi-axes is the hemisphere.
  expect_identical(make_dome(30, 30, 30, {2.0, 0.25, 11}), make_hemisphere(30, {2.0, 0.25, 11}),
                   "dome = hemisphere");
}

TEST(Shapes, DefaultDomeIsThePapersHelmetGrownByTheChannelDepth) {
  // Semi-axes 229.8/2 + 12.7 = 127.6, 316.6/2 + 12.7 = 171.0 and 157.0 + 12.7 = 169.7 mm
  // (docs/cli.md); edges of W/8 = 2.5 mm. (shapes.h says 254.6 × 341.6 × 169.7: its first two
  // figures are not the box of these semi-axes.)
  const Mesh m = make_default_dome();
  EXPECT_EQ(boundary_loop_count(m), 1);
  const Vec3 size = box_size(m);
  EXPECT_NEAR(size.x(), 255.2, 0.01);
  EXPECT_NEAR(size.y(), 342.0, 0.01);
  EXPECT_NEAR(size.z(), 169.7, 1e-9);
  // The zig-zag edges between rings are longer than those along them: the mean edge is 2.5–3 mm.
  EXPECT_GE(average_edge_length(m), 2.5);
  EXPECT_LE(average_edge_length(m), 3.0);
  EXPECT_NEAR(static_cast<double>(m.n_faces()), 53e3, 0.1 * 53e3);  // ≈ the paper's helmet mesh
}

// ---- Determinism --------------------------------------------------------------------------------

TEST(Shapes, SameOptionsSameMeshDifferentSeedDifferentMesh) {
  const ShapeOptions o{2.5, 0.3, 42}, other{2.5, 0.3, 43};
  const std::function<Mesh(const ShapeOptions&)> makers[] = {
      [](const ShapeOptions& s) { return make_disk(40, s); },
      [](const ShapeOptions& s) { return make_hemisphere(40, s); },
      [](const ShapeOptions& s) { return make_square(60, s); },
      [](const ShapeOptions& s) { return make_dome(30, 40, 20, s); },
      [](const ShapeOptions& s) { return make_peanut(40, 0.3, s); },
      [](const ShapeOptions& s) { return make_trefoil(40, 0.3, s); },
      [](const ShapeOptions& s) { return make_annulus(40, 15, s); },
      [](const ShapeOptions& s) { return make_l_shape(60, s); },
      [](const ShapeOptions& s) { return make_dumbbell(20, 30, 8, s); },
      [](const ShapeOptions& s) {
        return make_plate_with_holes(60, {{30, 30, 8}}, s);
      },
  };
  int i = 0;
  for (const auto& make : makers) {
    const std::string name = "generator " + std::to_string(i++);
    const Mesh a = make(o), b = make(o), c = make(other);
    expect_identical(a, b, name.c_str());
    bool differs = c.n_vertices() != a.n_vertices();
    for (auto v : a.vertices())
      differs = differs || (static_cast<size_t>(v.idx()) < c.n_vertices() &&
                            a.point(v) != c.point(c.vertex_handle(v.idx())));
    EXPECT_TRUE(differs) << name << ": the seed changes nothing";
  }
  // Without jitter the seed only turns the rings (and picks the grid's diagonals).
  EXPECT_NEAR(surface_area(make_disk(40, {2.5, 0.0, 1})),
              surface_area(make_disk(40, {2.5, 0.0, 2})), 1e-6);
}
