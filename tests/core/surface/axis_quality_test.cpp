#include "core/surface/axis_quality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace spiralcool;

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
