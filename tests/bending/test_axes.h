#pragma once
/// \file test_axes.h
/// Axes with known curvature for the bending tests.

#include <cmath>
#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool::test {

/// Archimedean spiral r = a + b·θ in z = 0, sampled about every `step` mm.
inline std::vector<Vec3> archimedes(double a, double b, double turns, double step) {
  std::vector<Vec3> p;
  for (double t = 0; t <= turns * 2 * M_PI;) {
    const double r = a + b * t;
    p.emplace_back(r * std::cos(t), r * std::sin(t), 0.0);
    t += step / std::hypot(r, b);
  }
  return p;
}

}  // namespace spiralcool::test
