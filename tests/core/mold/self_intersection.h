#pragma once
// A brute-force-safe self-intersection test for the tests: faces binned in a uniform grid, then
// every pair of faces that share no vertex and share a cell is tested edge against triangle
// (Möller– Trumbore with the segment's bounds). Two non-coplanar triangles meet exactly when an
// edge of one crosses the other. Kept out of the product: it only checks what the product builds.

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool::fixtures {

inline bool segment_hits_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                                  const Vec3& c) {
  const Vec3 d = q - p, e1 = b - a, e2 = c - a;
  const Vec3 h = d.cross(e2);
  const double det = e1.dot(h);
  const double scale = e1.norm() * e2.norm() * d.norm();
  if (std::abs(det) <= 1e-12 * scale) return false;  // parallel (coplanar pairs are not tested)
  const Vec3 s = p - a;
  const double u = s.dot(h) / det;
  if (u < 0 || u > 1) return false;
  const Vec3 k = s.cross(e1);
  const double v = d.dot(k) / det;
  if (v < 0 || u + v > 1) return false;
  const double t = e2.dot(k) / det;
  return t > 0 && t < 1;
}

/// Number of pairs of faces sharing no vertex that intersect.
inline int self_intersections(const Mesh& m) {
  const int nf = static_cast<int>(m.n_faces());
  std::vector<std::array<int, 3>> corner(nf);
  std::vector<std::array<Vec3, 3>> pts(nf);
  double cell = 2.0 * average_edge_length(m);
  for (auto f : m.faces()) {
    int i = 0;
    for (auto v : m.fv_range(f)) {
      corner[f.idx()][i] = v.idx();
      pts[f.idx()][i++] = m.point(v);
    }
  }
  std::map<std::tuple<int, int, int>, std::vector<int>> grid;
  auto key = [&](const Vec3& p) {
    return std::make_tuple(static_cast<int>(std::floor(p.x() / cell)),
                           static_cast<int>(std::floor(p.y() / cell)),
                           static_cast<int>(std::floor(p.z() / cell)));
  };
  for (int f = 0; f < nf; ++f) {
    Vec3 lo = pts[f][0].cwiseMin(pts[f][1]).cwiseMin(pts[f][2]);
    Vec3 hi = pts[f][0].cwiseMax(pts[f][1]).cwiseMax(pts[f][2]);
    auto [x0, y0, z0] = key(lo);
    auto [x1, y1, z1] = key(hi);
    for (int x = x0; x <= x1; ++x)
      for (int y = y0; y <= y1; ++y)
        for (int z = z0; z <= z1; ++z) grid[{x, y, z}].push_back(f);
  }
  std::set<std::pair<int, int>> hits;
  for (const auto& [k, faces] : grid)
    for (size_t i = 0; i < faces.size(); ++i)
      for (size_t j = i + 1; j < faces.size(); ++j) {
        const int f = faces[i], g = faces[j];
        bool shared = false;
        for (int a : corner[f])
          for (int b : corner[g]) shared = shared || a == b;
        if (shared) continue;
        bool hit = false;
        for (int e = 0; e < 3 && !hit; ++e) {
          hit = segment_hits_triangle(pts[f][e], pts[f][(e + 1) % 3], pts[g][0], pts[g][1],
                                      pts[g][2]) ||
                segment_hits_triangle(pts[g][e], pts[g][(e + 1) % 3], pts[f][0], pts[f][1],
                                      pts[f][2]);
        }
        if (hit) hits.insert({std::min(f, g), std::max(f, g)});
      }
  return static_cast<int>(hits.size());
}

}  // namespace spiralcool::fixtures
