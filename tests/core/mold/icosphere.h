#pragma once
// A closed sphere for the mould tests: an icosahedron subdivided `level` times, every vertex put
// back on the sphere. Outward-oriented; 20·4^level faces, edges of about 1.1·R / 2^level. Every
// vertex lies exactly on the sphere and every face inside it by at most its sagitta.

#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool::fixtures {

inline Mesh icosphere(double radius_mm, int level, const Vec3& centre = Vec3::Zero()) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> p = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& q : p) q.normalize();
  std::vector<Face> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                         {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                         {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                         {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      p.push_back((0.5 * (p[a] + p[b])).normalized());
      return mid[key] = static_cast<int>(p.size()) - 1;
    };
    std::vector<Face> next;
    next.reserve(4 * f.size());
    for (const Face& x : f) {
      const int ab = midpoint(x[0], x[1]), bc = midpoint(x[1], x[2]), ca = midpoint(x[2], x[0]);
      next.push_back({x[0], ab, ca});
      next.push_back({x[1], bc, ab});
      next.push_back({x[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    f = std::move(next);
  }
  for (Vec3& q : p) q = centre + radius_mm * q;
  return make_mesh(p, f, "icosphere");
}

}  // namespace spiralcool::fixtures
