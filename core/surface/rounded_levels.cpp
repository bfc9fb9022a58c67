#include "core/surface/rounded_levels.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace spiralcool {

namespace {

/// The mesh's vertices and their neighbours along edges (CSR).
struct VertexGraph {
  std::vector<int> start;  // the neighbours of v are to[start[v] .. start[v + 1])
  std::vector<int> to;
  std::vector<Vec3> point;
};

VertexGraph vertex_graph(const Mesh& mesh) {
  const int n = static_cast<int>(mesh.n_vertices());
  VertexGraph g;
  g.start.assign(n + 1, 0);
  g.point.resize(n);
  for (auto v : mesh.vertices()) {
    g.point[v.idx()] = mesh.point(v);
    std::vector<int> around;
    for (auto w : mesh.vv_range(v)) around.push_back(w.idx());
    std::sort(around.begin(), around.end());
    g.start[v.idx() + 1] = g.start[v.idx()] + static_cast<int>(around.size());
    g.to.insert(g.to.end(), around.begin(), around.end());
  }
  return g;
}

/// ball_max on a built graph. The ball round x is every vertex within straight distance R of x
/// that the surface joins to x inside that distance (a walk along edges that never leaves the
/// ball): on the surface that is the geodesic disk as long as R is small against the surface's
/// radii, and it never leaps a gap to a part of the surface that only passes near. Each vertex
/// gathers its own ball, so the values are the same on any number of threads.
std::vector<double> ball_max_on(const VertexGraph& g, const std::vector<double>& field,
                                double radius) {
  const int n = static_cast<int>(field.size());
  std::vector<double> out(field);
  const double r2 = radius * radius;
  tbb::enumerable_thread_specific<std::pair<std::vector<int>, std::vector<int>>> scratch(
      [n] { return std::make_pair(std::vector<int>(n, -1), std::vector<int>()); });
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 64), [&](const tbb::blocked_range<int>& range) {
    auto& [seen, queue] = scratch.local();
    for (int x = range.begin(); x < range.end(); ++x) {
      if (!std::isfinite(field[x])) continue;
      double best = field[x];
      queue.assign(1, x);
      seen[x] = x;
      for (size_t q = 0; q < queue.size(); ++q) {
        const int z = queue[q];
        best = std::max(best, field[z]);
        for (int e = g.start[z]; e < g.start[z + 1]; ++e) {
          const int w = g.to[e];
          if (seen[w] == x || !std::isfinite(field[w])) continue;
          if ((g.point[w] - g.point[x]).squaredNorm() > r2) continue;
          seen[w] = x;
          queue.push_back(w);
        }
      }
      out[x] = best;
    }
  });
  return out;
}

std::vector<double> negated(std::vector<double> f) {
  for (double& x : f) x = -x;
  return f;
}

}  // namespace

std::vector<double> ball_max(const Mesh& mesh, const std::vector<double>& field, double radius_mm) {
  return ball_max_on(vertex_graph(mesh), field, radius_mm);
}

std::vector<double> ball_min(const Mesh& mesh, const std::vector<double>& field, double radius_mm) {
  return negated(ball_max_on(vertex_graph(mesh), negated(field), radius_mm));
}

RoundedLevels rounded_levels(const Mesh& mesh, const std::vector<double>& bdm,
                             const RoundedLevelsOptions& o) {
  RoundedLevels out;
  if (!(o.radius_mm > 0)) {
    out.field = bdm;
  } else {
    const VertexGraph g = vertex_graph(mesh);
    out.field = ball_max_on(g, negated(ball_max_on(g, negated(bdm), o.radius_mm)), o.radius_mm);
    // The opening is flat where a disk of radius R fits round the peak: a share of the BDM
    // keeps one peak, where a spiral's last turn can head, and leaves the levels as they are
    // wherever the opening did not move them.
    for (size_t v = 0; v < bdm.size(); ++v)
      if (std::isfinite(bdm[v]))
        out.field[v] = (1.0 - o.bdm_share) * out.field[v] + o.bdm_share * bdm[v];
  }
  for (size_t v = 0; v < bdm.size(); ++v) {
    if (!std::isfinite(out.field[v])) continue;
    out.max_mm = std::max(out.max_mm, out.field[v]);
  }
  return out;
}

}  // namespace spiralcool
