#include "core/geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

using namespace spiralcool;

namespace {

/// Uniform in [lo, hi) from the raw 64-bit output, so the numbers are the same with every standard
/// library (the <random> distributions are not specified bit for bit).
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

Vec3 random_point(std::mt19937_64& rng, double half) {
  return {uniform(rng, -half, half), uniform(rng, -half, half), uniform(rng, -half, half)};
}

/// min over s of the distance from p1 + s·(q1 − p1) to segment p2q2, by ternary search: the
/// distance from a moving point to a convex set is convex in s, so this is an independent exact
/// reference.
double segment_distance_by_search(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  auto f = [&](double s) { return point_segment_distance(p1 + s * (q1 - p1), p2, q2); };
  double lo = 0, hi = 1;
  for (int i = 0; i < 200; ++i) {
    const double a = lo + (hi - lo) / 3, b = hi - (hi - lo) / 3;
    if (f(a) < f(b))
      hi = b;
    else
      lo = a;
  }
  return std::min({f(lo), f(0.0), f(1.0)});
}

/// Distance from p to triangle abc by another route than the Voronoi regions: the distance to the
/// plane when p's projection falls inside, otherwise the nearest of the three edges.
double triangle_distance_by_edges(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a).normalized();
  const Vec3 q = p - (p - a).dot(n) * n;
  const bool inside = (b - a).cross(q - a).dot(n) >= 0 && (c - b).cross(q - b).dot(n) >= 0 &&
                      (a - c).cross(q - c).dot(n) >= 0;
  if (inside) return std::abs((p - a).dot(n));
  return std::min({point_segment_distance(p, a, b), point_segment_distance(p, b, c),
                   point_segment_distance(p, c, a)});
}

}  // namespace

// ---- Lengths ------------------------------------------------------------------------------------

TEST(Geometry, ArcLengthsOfAKnownPolyline) {
  // Legs of 3, 4 and 12 mm (a 3-4-5 corner, then straight up).
  const std::vector<Vec3> p = {{0, 0, 0}, {3, 0, 0}, {3, 4, 0}, {3, 4, 12}};
  const std::vector<double> s = arc_lengths(p);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_DOUBLE_EQ(s[0], 0.0);
  EXPECT_DOUBLE_EQ(s[1], 3.0);
  EXPECT_DOUBLE_EQ(s[2], 7.0);
  EXPECT_DOUBLE_EQ(s[3], 19.0);
  EXPECT_DOUBLE_EQ(polyline_length(p), 19.0);
}

TEST(Geometry, PolylineOfFewerThanTwoPointsHasNoLength) {
  EXPECT_TRUE(arc_lengths({}).empty());
  EXPECT_EQ(polyline_length({}), 0.0);
  EXPECT_EQ(arc_lengths({Vec3(1, 2, 3)}), std::vector<double>{0.0});
  EXPECT_EQ(polyline_length({Vec3(1, 2, 3)}), 0.0);
}

TEST(Geometry, CircleLengthConvergesToTwoPiR) {
  const double R = 40;
  std::vector<Vec3> p;
  const int n = 2000;
  for (int i = 0; i <= n; ++i)
    p.emplace_back(R * std::cos(2 * M_PI * i / n), R * std::sin(2 * M_PI * i / n), 5.0);
  // An inscribed 2000-gon is shorter by about 2πR · (π/n)²/6.
  EXPECT_NEAR(polyline_length(p), 2 * M_PI * R, 2 * M_PI * R * 1e-6);
  EXPECT_LT(polyline_length(p), 2 * M_PI * R);
}

// ---- Point to segment and polyline --------------------------------------------------------------

TEST(Geometry, PointSegmentDistanceInsideAndBeyondEachEnd) {
  const Vec3 a(0, 0, 0), b(10, 0, 0);
  EXPECT_DOUBLE_EQ(point_segment_distance({4, 3, 0}, a, b), 3.0);   // over the interior
  EXPECT_DOUBLE_EQ(point_segment_distance({-3, 4, 0}, a, b), 5.0);  // beyond a: to a
  EXPECT_DOUBLE_EQ(point_segment_distance({13, 0, 4}, a, b), 5.0);  // beyond b: to b
  EXPECT_DOUBLE_EQ(point_segment_distance({7, 0, 0}, a, b), 0.0);   // on it
  EXPECT_DOUBLE_EQ(point_segment_distance({4, 3, 0}, b, a), 3.0);   // either direction
  EXPECT_DOUBLE_EQ(point_segment_distance({-3, 4, 0}, b, a), 5.0);
}

TEST(Geometry, PointSegmentDistanceToADegenerateSegmentIsToItsPoint) {
  const Vec3 a(1, 1, 1);
  EXPECT_DOUBLE_EQ(point_segment_distance({1, 1, 4}, a, a), 3.0);
  EXPECT_DOUBLE_EQ(point_segment_distance(a, a, a), 0.0);
}

TEST(Geometry, PointPolylineDistanceIsTheNearestSegment) {
  const std::vector<Vec3> l = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}};
  EXPECT_DOUBLE_EQ(point_polyline_distance({5, 2, 0}, l), 2.0);
  EXPECT_DOUBLE_EQ(point_polyline_distance({12, 5, 0}, l), 2.0);
  EXPECT_DOUBLE_EQ(point_polyline_distance({13, 14, 0}, l), 5.0);  // beyond the last point
  EXPECT_TRUE(std::isinf(point_polyline_distance({0, 0, 0}, {})));
  EXPECT_TRUE(std::isinf(point_polyline_distance({0, 0, 0}, {Vec3(0, 0, 0)})));
}

// ---- Segment to segment -------------------------------------------------------------------------

TEST(Geometry, CrossingSegmentsAreZeroApart) {
  EXPECT_NEAR(segment_distance({-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}), 0.0, 1e-15);
  // Touching at an end point.
  EXPECT_NEAR(segment_distance({0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 5, 0}), 0.0, 1e-15);
}

TEST(Geometry, SkewSegmentsAreTheirCommonPerpendicularApart) {
  // Along x at z = 0 and along y at z = 5: the common perpendicular is the z axis.
  EXPECT_NEAR(segment_distance({-1, 0, 0}, {1, 0, 0}, {0, -1, 5}, {0, 1, 5}), 5.0, 1e-12);
  // The same lines, but the second segment stops short of the perpendicular's foot: to its end.
  EXPECT_NEAR(segment_distance({-1, 0, 0}, {1, 0, 0}, {0, 3, 4}, {0, 9, 4}), 5.0, 1e-12);
}

TEST(Geometry, ParallelAndCollinearSegments) {
  // Parallel and overlapping: the lines' distance.
  EXPECT_NEAR(segment_distance({0, 0, 0}, {10, 0, 0}, {2, 3, 0}, {8, 3, 0}), 3.0, 1e-12);
  EXPECT_NEAR(segment_distance({0, 0, 0}, {10, 0, 0}, {8, 3, 0}, {2, 3, 0}), 3.0, 1e-12);
  // Parallel and end to end: from end to end (a 3-4-5 triangle).
  EXPECT_NEAR(segment_distance({0, 0, 0}, {10, 0, 0}, {13, 4, 0}, {20, 4, 0}), 5.0, 1e-12);
  EXPECT_NEAR(segment_distance({13, 4, 0}, {20, 4, 0}, {0, 0, 0}, {10, 0, 0}), 5.0, 1e-12);
  // Collinear with a gap.
  EXPECT_NEAR(segment_distance({0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {5, 0, 0}), 2.0, 1e-12);
}

TEST(Geometry, SegmentDistanceWithPointsForSegments) {
  EXPECT_NEAR(segment_distance({0, 0, 0}, {0, 0, 0}, {3, 4, 0}, {3, 4, 0}), 5.0, 1e-12);
  EXPECT_NEAR(segment_distance({5, 2, 0}, {5, 2, 0}, {0, 0, 0}, {10, 0, 0}), 2.0, 1e-12);
  EXPECT_NEAR(segment_distance({0, 0, 0}, {10, 0, 0}, {-3, 4, 0}, {-3, 4, 0}), 5.0, 1e-12);
}

TEST(Geometry, SegmentDistanceAgreesWithASearchAndIsSymmetric) {
  std::mt19937_64 rng(20240611);
  for (int i = 0; i < 500; ++i) {
    const Vec3 p1 = random_point(rng, 10), q1 = random_point(rng, 10);
    const Vec3 p2 = random_point(rng, 10), q2 = random_point(rng, 10);
    const double d = segment_distance(p1, q1, p2, q2);
    EXPECT_NEAR(d, segment_distance_by_search(p1, q1, p2, q2), 1e-9) << i;
    EXPECT_NEAR(d, segment_distance(p2, q2, p1, q1), 1e-12) << i;
    EXPECT_NEAR(d, segment_distance(q1, p1, q2, p2), 1e-12) << i;
  }
}

// ---- Point to triangle --------------------------------------------------------------------------

TEST(Geometry, ClosestPointOnTriangleInEachVoronoiRegion) {
  const Vec3 a(0, 0, 0), b(4, 0, 0), c(0, 4, 0);
  struct Case {
    const char* region;
    Vec3 p, expected;
  };
  const Case cases[] = {
      {"vertex a", {-1, -1, 2}, a},           {"vertex b", {6, -0.5, 1}, b},
      {"vertex c", {-0.5, 7, -1}, c},         {"edge ab", {1.5, -2, 3}, {1.5, 0, 0}},
      {"edge ac", {-1, 2.5, 0}, {0, 2.5, 0}}, {"edge bc", {3, 3, 5}, {2, 2, 0}},
      {"face", {1, 1.5, -7}, {1, 1.5, 0}},
  };
  for (const Case& k : cases) {
    const Vec3 q = closest_point_on_triangle(k.p, a, b, c);
    EXPECT_NEAR((q - k.expected).norm(), 0.0, 1e-12) << k.region;
    EXPECT_NEAR(point_triangle_distance(k.p, a, b, c), (k.p - k.expected).norm(), 1e-12)
        << k.region;
    // The answer does not depend on the order of the corners.
    EXPECT_NEAR((closest_point_on_triangle(k.p, c, a, b) - k.expected).norm(), 0.0, 1e-12)
        << k.region;
    EXPECT_NEAR((closest_point_on_triangle(k.p, a, c, b) - k.expected).norm(), 0.0, 1e-12)
        << k.region;
  }
}

TEST(Geometry, PointTriangleDistanceAgreesWithThePlaneAndEdgeRoute) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 a = random_point(rng, 5), b = random_point(rng, 5), c = random_point(rng, 5);
    if ((b - a).cross(c - a).norm() < 1e-3) continue;
    const Vec3 p = random_point(rng, 10);
    EXPECT_NEAR(point_triangle_distance(p, a, b, c), triangle_distance_by_edges(p, a, b, c), 1e-9)
        << i;
  }
}

// ---- Circumradius -------------------------------------------------------------------------------

TEST(Geometry, CircumradiusOfThreePointsOnACircleIsItsRadius) {
  // A circle of radius 7 about (1, 2, 3) in a tilted plane.
  const double R = 7;
  const Vec3 centre(1, 2, 3);
  const Vec3 u = Vec3(1, 1, 0).normalized(), v = Vec3(-1, 1, 2).normalized();
  auto on = [&](double t) { return Vec3(centre + R * (std::cos(t) * u + std::sin(t) * v)); };
  for (double t0 : {0.0, 1.0, 2.5})
    for (double gap : {0.01, 0.3, 2.0})
      EXPECT_NEAR(circumradius(on(t0), on(t0 + gap), on(t0 + 2.3 * gap)), R, 1e-6 * R)
          << t0 << " " << gap;
  // Equilateral triangle of side s: R = s / √3.
  EXPECT_NEAR(circumradius({0, 0, 0}, {6, 0, 0}, {3, 3 * std::sqrt(3.0), 0}), 6 / std::sqrt(3.0),
              1e-12);
}

TEST(Geometry, CircumradiusOfCollinearOrRepeatedPointsIsInfinite) {
  EXPECT_TRUE(std::isinf(circumradius({0, 0, 0}, {1, 1, 1}, {3, 3, 3})));
  EXPECT_TRUE(std::isinf(circumradius({0, 0, 0}, {5, 0, 0}, {-2, 0, 0})));  // not in order
  EXPECT_TRUE(std::isinf(circumradius({1, 2, 3}, {1, 2, 3}, {4, 5, 6})));
  EXPECT_TRUE(std::isinf(circumradius({1, 2, 3}, {1, 2, 3}, {1, 2, 3})));
}

// ---- CellGrid -----------------------------------------------------------------------------------

TEST(CellGrid, KeysFloorTowardsMinusInfinityFromTheOrigin) {
  const CellGrid g(10.0);
  EXPECT_EQ(g.key({5, 5, 5}), (CellGrid::Key{0, 0, 0}));
  EXPECT_EQ(g.key({-0.001, 0, 10}), (CellGrid::Key{-1, 0, 1}));
  EXPECT_EQ(g.key({-10, -10.5, 29.9}), (CellGrid::Key{-1, -2, 2}));
  const CellGrid shifted(10.0, Vec3(5, 5, 5));
  EXPECT_EQ(shifted.key({5, 5, 5}), (CellGrid::Key{0, 0, 0}));
  EXPECT_EQ(shifted.key({4.9, 15, 25}), (CellGrid::Key{-1, 1, 2}));
  EXPECT_EQ(shifted.cell_mm(), 10.0);
}

namespace {

/// Indices 0 … 5 in cells (0,0,0) ×2, (1,0,0), (−1,0,0), (2,0,0), (1,1,1) of 10 mm cells.
CellGrid sample_grid() {
  CellGrid g(10.0);
  g.insert({5, 5, 5}, 0);
  g.insert({15, 5, 5}, 1);
  g.insert({-5, 5, 5}, 2);
  g.insert({25, 5, 5}, 3);
  g.insert({9, 1, 2}, 4);
  g.insert({15, 15, 15}, 5);
  return g;
}

std::vector<size_t> ring(const CellGrid& g, const Vec3& p, int r) {
  std::vector<size_t> seen;
  const bool stopped = g.visit_ring(p, r, [&](const std::vector<size_t>& cell) {
    seen.insert(seen.end(), cell.begin(), cell.end());
    return false;
  });
  EXPECT_FALSE(stopped);
  return seen;
}

}  // namespace

TEST(CellGrid, VisitRingFindsExactlyTheCellsAtThatChebyshevDistanceInOrder) {
  const CellGrid g = sample_grid();
  const Vec3 p(1, 1, 1);  // cell (0, 0, 0)
  EXPECT_EQ(ring(g, p, 0), (std::vector<size_t>{0, 4}));
  // Ring 1, in x, then y, then z order: (−1,0,0), (1,0,0), (1,1,1).
  EXPECT_EQ(ring(g, p, 1), (std::vector<size_t>{2, 1, 5}));
  EXPECT_EQ(ring(g, p, 2), (std::vector<size_t>{3}));
  EXPECT_TRUE(ring(g, p, 3).empty());
  // From cell (2, 0, 0): (1,0,0) and (1,1,1) are at distance 1, (0,0,0) at 2, (−1,0,0) at 3.
  EXPECT_EQ(ring(g, {25, 5, 5}, 0), (std::vector<size_t>{3}));
  EXPECT_EQ(ring(g, {25, 5, 5}, 1), (std::vector<size_t>{1, 5}));
  EXPECT_EQ(ring(g, {25, 5, 5}, 2), (std::vector<size_t>{0, 4}));
  EXPECT_EQ(ring(g, {25, 5, 5}, 3), (std::vector<size_t>{2}));
}

TEST(CellGrid, VisitNearCoversTheTwentySevenCellsInOrder) {
  const CellGrid g = sample_grid();
  std::vector<size_t> seen;
  EXPECT_FALSE(g.visit_near({1, 1, 1}, [&](const std::vector<size_t>& cell) {
    seen.insert(seen.end(), cell.begin(), cell.end());
    return false;
  }));
  EXPECT_EQ(seen, (std::vector<size_t>{2, 0, 4, 1, 5}));  // index 3 is two cells away
  // A point in an empty region visits nothing.
  int calls = 0;
  EXPECT_FALSE(g.visit_near({500, 500, 500}, [&](const std::vector<size_t>&) {
    ++calls;
    return false;
  }));
  EXPECT_EQ(calls, 0);
}

TEST(CellGrid, VisitsStopAtTheFirstCellThatSaysSo) {
  const CellGrid g = sample_grid();
  int calls = 0;
  EXPECT_TRUE(g.visit_near({1, 1, 1}, [&](const std::vector<size_t>& cell) {
    ++calls;
    return cell.front() == 0;  // the second non-empty cell
  }));
  EXPECT_EQ(calls, 2);
  calls = 0;
  EXPECT_TRUE(g.visit_ring({1, 1, 1}, 1, [&](const std::vector<size_t>&) {
    ++calls;
    return true;
  }));
  EXPECT_EQ(calls, 1);
}

TEST(CellGrid, InsertBoxFillsEveryCellTheBoxTouches) {
  CellGrid g(10.0);
  g.insert_box({-1, -1, -1}, {11, 1, 1}, 7);  // cells x −1 … 1, y −1 … 0, z −1 … 0
  int cells = 0;
  g.visit_near({5, 5, 5}, [&](const std::vector<size_t>& cell) {
    EXPECT_EQ(cell, std::vector<size_t>{7});
    ++cells;
    return false;
  });
  EXPECT_EQ(cells, 12);
  EXPECT_TRUE(ring(g, {5, 5, 5}, 2).empty());
  EXPECT_EQ(ring(g, {15, 5, 5}, 0), std::vector<size_t>{7});
  EXPECT_TRUE(ring(g, {25, 5, 5}, 0).empty());
}
