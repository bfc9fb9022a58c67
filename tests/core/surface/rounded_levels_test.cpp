#include "core/surface/rounded_levels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/geometry.h"
#include "core/samples/shapes.h"
#include "core/surface/boundary_distance.h"
#include "core/surface/contours.h"

using namespace spiralcool;

namespace {

/// Tightest circle through contour points chord_mm either side along a closed loop, resampled
/// every millimetre (contour points sit where edges are crossed, unevenly).
double tightest_circle(const ContourLoop& loop, double chord_mm) {
  std::vector<Vec3> p;
  for (const auto& c : loop.points) p.push_back(c.position);
  p.push_back(p.front());
  const std::vector<double> s = arc_lengths(p);
  const size_t n = static_cast<size_t>(s.back());
  std::vector<Vec3> even(n);
  size_t seg = 1;
  for (size_t j = 0; j < n; ++j) {
    const double t = s.back() * static_cast<double>(j) / static_cast<double>(n);
    while (s[seg] < t) ++seg;
    const double f = (t - s[seg - 1]) / std::max(1e-12, s[seg] - s[seg - 1]);
    even[j] = p[seg - 1] + f * (p[seg] - p[seg - 1]);
  }
  const size_t q = static_cast<size_t>(chord_mm);
  double r = INFINITY;
  for (size_t i = 0; i < n; ++i)
    r = std::min(r, circumradius(even[(i + n - q) % n], even[i], even[(i + q) % n]));
  return r;
}

}  // namespace

// On a disk the BDM is R_d − r exactly: a ball of radius ρ round a point holds values from
// d − ρ to d + ρ (the ball reaching the centre or the rim cuts it off).
TEST(RoundedLevels, BallFiltersOfADisksDistanceAreItsValueLessAndMoreTheRadius) {
  const Mesh disk = make_disk(100.0, {2.5, 0.2, 3});
  const auto bdm = boundary_distance(disk).distance;
  const double rho = 20.0;
  const auto lo = ball_min(disk, bdm, rho);
  const auto hi = ball_max(disk, bdm, rho);
  const double peak = *std::max_element(bdm.begin(), bdm.end());
  int checked = 0;
  for (auto v : disk.vertices()) {
    const double d = bdm[v.idx()];
    EXPECT_LE(lo[v.idx()], d + 1e-12);
    EXPECT_GE(hi[v.idx()], d - 1e-12);
    if (d < rho + 5 || d > peak - rho - 5) continue;
    ++checked;
    // Within about an edge length (2.5 mm): the ball's farthest vertex lies up to that short of R.
    EXPECT_NEAR(lo[v.idx()], d - rho, 3.0) << "vertex " << v.idx();
    EXPECT_NEAR(hi[v.idx()], d + rho, 3.0) << "vertex " << v.idx();
  }
  EXPECT_GT(checked, 500);
}

// A disk's levels are circles: those at least R round are left as they are, and the rounded
// map peaks (1 − share)·R below the BDM's peak.
TEST(RoundedLevels, LeavesRoundLevelsWhereTheyAreAndLowersThePeak) {
  const Mesh disk = make_disk(100.0, {2.5, 0.2, 5});
  const auto bdm = boundary_distance(disk).distance;
  RoundedLevelsOptions o;
  o.radius_mm = 36.0;
  const RoundedLevels r = rounded_levels(disk, bdm, o);
  for (auto v : disk.vertices()) {
    // Within a tenth of R of the rim the uneven balls of the graph lower it by up to that.
    const double d = bdm[v.idx()];
    if (d > 0.1 * o.radius_mm && d < 100 - 36 - 8) {
      EXPECT_NEAR(r.field[v.idx()], d, 1.0);
    }
  }
  const double peak = *std::max_element(bdm.begin(), bdm.end());
  EXPECT_NEAR(r.max_mm, peak - (1 - o.bdm_share) * o.radius_mm, 2.5);
  // Without a radius the map is the BDM.
  EXPECT_EQ(rounded_levels(disk, bdm, {}).field, bdm);
}

// A square's levels are squares, their corners sharp; rounded, every level is no tighter than
// about R (less the BDM's share), and its sides stay where the BDM puts them.
TEST(RoundedLevels, RoundsASquaresCornersToTheRadiusAndKeepsItsSides) {
  const Mesh square = make_square(200.0, {2.5, 0.2, 11});
  const auto bdm = boundary_distance(square).distance;
  RoundedLevelsOptions o;
  o.radius_mm = 36.0;
  const RoundedLevels r = rounded_levels(square, bdm, o);
  for (double level : {10.0, 30.0, 50.0}) {
    const ContourLevel plain = contour(square, bdm, level);
    const ContourLevel round = contour(square, r.field, level);
    ASSERT_EQ(plain.loops.size(), 1u);
    ASSERT_EQ(round.loops.size(), 1u) << level;
    EXPECT_LT(tightest_circle(plain.loops[0], 30.0), 25.0) << level;
    EXPECT_GT(tightest_circle(round.loops[0], 30.0), 0.8 * o.radius_mm) << level;
    // Mid-side (x = 100 ± 5, the lower side) the level is where the BDM has it: y = level.
    for (const auto& p : round.loops[0].points) {
      if (std::abs(p.position.x() - 100) < 5 && p.position.y() < 100) {
        EXPECT_NEAR(p.position.y(), level, 1.5) << level;
      }
    }
    // The corner is cut by the fillet: the level's nearest point to the square's corner lies
    // about (√2 − 1)·R farther in than the sharp level's.
    double nearest = INFINITY;
    for (const auto& p : round.loops[0].points)
      nearest = std::min(nearest, p.position.head<2>().norm());
    EXPECT_NEAR(nearest, level * std::sqrt(2.0) + (std::sqrt(2.0) - 1) * 0.9 * o.radius_mm,
                0.25 * o.radius_mm)
        << level;
  }
  // Level 70: a square of side 60 has no room for a disk of radius 36; the rounded map has none.
  EXPECT_TRUE(contour(square, r.field, 70.0).loops.empty());
}
