#include "core/surface/axis_quality.h"

#include <gtest/gtest.h>

#include "core/check.h"

#include <cmath>
#include <limits>
#include <vector>

#include "core/samples/shapes.h"

using namespace spiralcool;

namespace {

const double kW = 20;

/// The Archimedean spiral r = 40 + W·φ/2π over four turns (r from 40 to 120 mm) in z = 0, a point
/// every 0.01 rad (0.4 to 1.2 mm apart).
std::vector<Vec3> archimedean_spiral() {
  std::vector<Vec3> p;
  for (double phi = 0; phi <= 8 * M_PI; phi += 0.01) {
    const double r = 40 + kW * phi / (2 * M_PI);
    p.emplace_back(r * std::cos(phi), r * std::sin(phi), 0.0);
  }
  return p;
}

/// Its BDM on a flat disk of radius R: R − r.
std::vector<double> disk_bdm(const std::vector<Vec3>& p, double R) {
  std::vector<double> d;
  for (const Vec3& q : p) d.push_back(R - q.head<2>().norm());
  return d;
}

/// A square spiral of pitch W: legs W, W, 2W, 2W, 3W, 3W, … turning left at each corner, so every
/// leg runs W from the one two legs before it and from the turn inside it.
std::vector<Vec3> square_spiral(double w, int legs) {
  std::vector<Vec3> p = {Vec3::Zero()};
  const Vec3 dir[] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  for (int i = 0; i < legs; ++i) p.push_back(p.back() + w * (i / 2 + 1) * dir[i % 4]);
  return p;
}

std::vector<Vec3> circle(double rho, int n, bool closed) {
  std::vector<Vec3> p;
  for (int i = 0; i < n + (closed ? 1 : 0); ++i)
    p.emplace_back(rho * std::cos(2 * M_PI * i / n), rho * std::sin(2 * M_PI * i / n), 0.0);
  return p;
}

/// BDM of a flat disk's vertices: R − r.
std::vector<double> vertex_bdm(const Mesh& disk, double R) {
  std::vector<double> d(disk.n_vertices());
  for (auto v : disk.vertices()) d[v.idx()] = R - disk.point(v).head<2>().norm();
  return d;
}

}  // namespace

// ---- Spacing ------------------------------------------------------------------------------------

// Across the channel the neighbouring turn of r = a + Wφ/2π is W·cos ψ away, tan ψ = W/(2πr) the
// spiral's slope: within W/100 of W from r = 40 on.
TEST(AxisQuality, ArchimedeanSpiralIsSpacedByItsPitch) {
  const auto axis = archimedean_spiral();
  const auto bdm = disk_bdm(axis, 150);
  const auto spacing = neighbour_spacing(axis, bdm, kW);
  ASSERT_EQ(spacing.size(), axis.size());
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (size_t i = 0; i < axis.size(); ++i) {
    ASSERT_TRUE(std::isfinite(spacing[i])) << i;  // every point has a turn beside it
    const double r = axis[i].head<2>().norm();
    const double across = kW * std::cos(std::atan(kW / (2 * M_PI * r)));
    EXPECT_NEAR(spacing[i], across, kW / 200) << i;  // the measure errs by at most W/100
    EXPECT_NEAR(spacing[i], kW, kW / 100) << i;
    lo = std::min(lo, spacing[i]);
    hi = std::max(hi, spacing[i]);
  }
  ::testing::Test::RecordProperty("spacing_mm", std::to_string(lo) + " - " + std::to_string(hi));
  EXPECT_NEAR(spacing_share_within(axis, spacing, kW, 0.10), 1.0, 1e-12);
  EXPECT_NEAR(neighbour_share(axis, spacing), 1.0, 1e-12);
  // Held to another pitch, none of it is within 10 %.
  EXPECT_NEAR(spacing_share_within(axis, spacing, 1.5 * kW, 0.10), 0.0, 1e-12);
}

TEST(AxisQuality, TurnsTwiceThePitchApartAreNoNeighbours) {
  // Every other turn of a spiral of pitch 2W: the BDM steps by 2W, outside W/2 … 3W/2.
  const auto axis = archimedean_spiral();
  std::vector<double> bdm = disk_bdm(axis, 150);
  for (double& b : bdm) b *= 2;
  const auto spacing = neighbour_spacing(axis, bdm, kW);
  for (double s : spacing) EXPECT_TRUE(std::isinf(s)) << s;
  EXPECT_EQ(neighbour_share(axis, spacing), 0.0);
  EXPECT_EQ(spacing_share_within(axis, spacing, kW, 0.1), 1.0);  // nothing to be uneven
}

TEST(AxisQuality, SharesWeighTheLengthOfTheAxis) {
  // Four points 1, 1 and 2 mm apart; the last point alone has no neighbour, the first is 30 % off.
  const std::vector<Vec3> axis = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {4, 0, 0}};
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> spacing = {26, 20, 21, inf};
  // Length with a neighbour: 1 + 1 + 2·½ = 3 of 4; within 10 % of 20: ½ + 1 + 2·½ = 2.5 of 3.
  EXPECT_NEAR(neighbour_share(axis, spacing), 0.75, 1e-12);
  EXPECT_NEAR(spacing_share_within(axis, spacing, 20, 0.10), 2.5 / 3, 1e-12);
}

// ---- Self-distance ------------------------------------------------------------------------------

TEST(AxisQuality, SquareSpiralKeepsItsPitchFromItself) {
  const auto axis = square_spiral(kW, 17);
  EXPECT_NEAR(min_nonadjacent_distance(axis), kW, 1e-12);
  // A hairpin: out along y = 0, back along y = 7.
  EXPECT_NEAR(min_nonadjacent_distance({{0, 0, 0}, {100, 0, 0}, {100, 7, 0}, {0, 7, 0}}), 7.0,
              1e-12);
}

TEST(AxisQuality, ACrossingAxisIsZeroFromItself) {
  // Out along x, up, back across its own first leg.
  const std::vector<Vec3> crossing = {
      {0, 0, 0}, {50, 0, 0}, {50, 20, 0}, {25, 20, 0}, {25, -20, 0}};
  EXPECT_EQ(min_nonadjacent_distance(crossing), 0.0);
  // Passing over it 3 mm above instead.
  const std::vector<Vec3> over = {{0, 0, 0}, {50, 0, 0}, {50, 20, 3}, {25, 20, 3}, {25, -20, 3}};
  EXPECT_NEAR(min_nonadjacent_distance(over), 3.0, 1e-12);
}

TEST(AxisQuality, AFinelySampledAxisReportsItsLongestSegmentAsTheFloor) {
  // Turns W apart, but segments two apart along the axis are only a segment apart: the measure is
  // exact below the longest segment and reports that length as its floor.
  const auto axis = archimedean_spiral();
  double longest = 0;
  for (size_t i = 0; i + 1 < axis.size(); ++i)
    longest = std::max(longest, (axis[i + 1] - axis[i]).norm());
  const double d = min_nonadjacent_distance(axis);
  EXPECT_GT(d, 0.0);
  EXPECT_LE(d, longest);
}

TEST(AxisQuality, FewerThanThreeSegmentsHaveNoNonAdjacentPair) {
  EXPECT_TRUE(std::isinf(min_nonadjacent_distance({})));
  EXPECT_TRUE(std::isinf(min_nonadjacent_distance({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}})));
}

TEST(AxisQuality, TurnGapOfALoopThatClosesIsZero) {
  // The ends of a closed circle are 2πρ apart along it and at the same place.
  EXPECT_NEAR(min_turn_gap(circle(30, 400, true), 60), 0.0, 1e-12);
  // Open by one step, the gap is that step.
  const auto open = circle(30, 400, false);
  EXPECT_NEAR(min_turn_gap(open, 60), (open.front() - open.back()).norm(), 1e-12);
  EXPECT_TRUE(std::isinf(min_turn_gap({Vec3::Zero()}, 10)));
}

// ---- Coverage -----------------------------------------------------------------------------------

// A ring of radius ρ covers, within c, the band ρ − c … ρ + c: area π((ρ + c)² − (ρ − c)²) = 4πρc.
TEST(AxisQuality, RingCoversItsBand) {
  const double R = 100, rho = 50, c = 10;
  const Mesh disk = make_disk(R, {2.0, 0.25, 3});
  CoverageOptions o;
  o.radius_mm = c;
  o.min_boundary_mm = 0;
  o.resolution_mm = 0.5;
  const auto cov = coverage(disk, vertex_bdm(disk, R), {circle(rho, 2000, true)}, o);
  const double band = 4 * M_PI * rho * c;
  ::testing::Test::RecordProperty("covered_mm2", std::to_string(cov.covered_area_mm2));
  ::testing::Test::RecordProperty("eligible_mm2", std::to_string(cov.eligible_area_mm2));
  EXPECT_NEAR(cov.covered_area_mm2, band, 0.002 * band);
  // Every point inside the rim is eligible: the disk's own (inscribed) area.
  EXPECT_NEAR(cov.eligible_area_mm2, surface_area(disk), 1e-6 * surface_area(disk));
  EXPECT_NEAR(cov.eligible_area_mm2, M_PI * R * R, 0.002 * M_PI * R * R);
  EXPECT_NEAR(cov.share(), band / (M_PI * R * R), 0.005);
}

TEST(AxisQuality, OnlyAreaFartherThanTheMarginIsEligible) {
  const double R = 100, margin = 30;
  const Mesh disk = make_disk(R, {2.0, 0.25, 4});
  CoverageOptions o;
  o.radius_mm = 10;
  o.min_boundary_mm = margin;
  o.resolution_mm = 1.0;
  const auto bdm = vertex_bdm(disk, R);
  const auto cov = coverage(disk, bdm, {circle(50, 2000, true)}, o);
  const double inner = M_PI * (R - margin) * (R - margin);
  EXPECT_NEAR(cov.eligible_area_mm2, inner, 0.005 * inner);
  EXPECT_NEAR(cov.covered_area_mm2, 4 * M_PI * 50 * 10, 0.005 * 4 * M_PI * 50 * 10);
  // A ring at ρ = 75 covers 65 … 85, of which only 65 … 70 lies farther than the margin from the
  // rim.
  const auto outer = coverage(disk, bdm, {circle(75, 2000, true)}, o);
  const double eligible_band = M_PI * (70.0 * 70.0 - 65.0 * 65.0);
  EXPECT_NEAR(outer.covered_area_mm2, eligible_band, 0.02 * eligible_band);
}

TEST(AxisQuality, AFaceMaskRestrictsTheMeasure) {
  const double R = 100;
  const Mesh disk = make_disk(R, {2.0, 0.25, 5});
  std::vector<char> right(disk.n_faces(), 0);
  for (auto f : disk.faces()) {
    const auto p = face_points(disk, f);
    right[f.idx()] = (p[0] + p[1] + p[2]).x() > 0;
  }
  CoverageOptions o;
  o.radius_mm = 10;
  o.min_boundary_mm = 0;
  o.resolution_mm = 1.0;
  const auto bdm = vertex_bdm(disk, R);
  const auto axes = std::vector<std::vector<Vec3>>{circle(50, 2000, true)};
  const auto all = coverage(disk, bdm, axes, o);
  o.face_mask = &right;
  const auto half = coverage(disk, bdm, axes, o);
  EXPECT_NEAR(half.eligible_area_mm2, 0.5 * all.eligible_area_mm2, 0.01 * all.eligible_area_mm2);
  EXPECT_NEAR(half.covered_area_mm2, 0.5 * all.covered_area_mm2, 0.01 * all.covered_area_mm2);
}

TEST(AxisQuality, NoAxisCoversNothingAndNothingEligibleCountsAsCovered) {
  const Mesh disk = make_disk(50, {2.5, 0.25, 6});
  const auto bdm = vertex_bdm(disk, 50);
  CoverageOptions o;
  const auto none = coverage(disk, bdm, {}, o);
  EXPECT_GT(none.eligible_area_mm2, 0.0);
  EXPECT_EQ(none.covered_area_mm2, 0.0);
  EXPECT_EQ(none.share(), 0.0);
  o.min_boundary_mm = 60;  // beyond the disk's deepest point
  const auto nothing = coverage(disk, bdm, {circle(20, 200, true)}, o);
  EXPECT_EQ(nothing.eligible_area_mm2, 0.0);
  EXPECT_EQ(nothing.share(), 1.0);
}

// ---- Turn gap -----------------------------------------------------------------------------------

// Neighbouring turns of an Archimedean spiral r = a + W·φ/2π are W apart (to within the slope's
// cos): that is the gap min_turn_gap finds, and points on one turn do not count.
TEST(AxisQuality, TurnGapOfAnArchimedeanSpiralIsItsPitch) {
  std::vector<Vec3> p;
  const double W = 20;
  for (double phi = 0; phi < 2 * M_PI * 4; phi += 0.01) {
    const double r = 60 + W * phi / (2 * M_PI);
    p.emplace_back(r * std::cos(phi), r * std::sin(phi), 0.0);
  }
  EXPECT_NEAR(min_turn_gap(p, 3 * W), W, 0.1);
  // On a straight line, points farther apart along it than the separation are that far apart.
  std::vector<Vec3> line;
  for (int i = 0; i <= 200; ++i) line.emplace_back(i, 0, 0);
  EXPECT_NEAR(min_turn_gap(line, 60), 61.0, 1e-9);
}

// Two turns of a spiral whose pitch shrinks to 6 mm on its way in: the separation (points more than
// 3·W apart along the axis) finds the 6 mm, and the check held to W/2 fails; the turns a pitch
// apart pass it.
TEST(AxisQuality, TwoTurnsTooCloseFailTheSeparationCheck) {
  const double W = 20;
  std::vector<Vec3> p;
  for (double phi = 0; phi < 2 * M_PI * 3; phi += 0.01) {
    const double pitch = phi < 2 * M_PI ? W : 6.0;  // the second turn in comes 6 mm inside
    const double r =
        120 - (phi < 2 * M_PI ? W * phi : W * 2 * M_PI + pitch * (phi - 2 * M_PI)) / (2 * M_PI);
    p.emplace_back(r * std::cos(phi), r * std::sin(phi), 0.0);
  }
  const double gap = min_turn_gap(p, 3 * W);
  EXPECT_NEAR(gap, 6.0, 0.2);
  EXPECT_FALSE(Check::at_least("turn_separation_mm", gap, 0.5 * W).pass);
  std::vector<Vec3> even;
  for (double phi = 0; phi < 2 * M_PI * 3; phi += 0.01) {
    const double r = 120 - W * phi / (2 * M_PI);
    even.emplace_back(r * std::cos(phi), r * std::sin(phi), 0.0);
  }
  EXPECT_TRUE(Check::at_least("turn_separation_mm", min_turn_gap(even, 3 * W), 0.5 * W).pass);
}
