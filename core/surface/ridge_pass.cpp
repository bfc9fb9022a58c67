#include "core/surface/ridge_pass.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include "core/geometry.h"

namespace spiralcool {

namespace {

/// Dijkstra over the vertices inside (at least the margin in) from `source`, each edge weighted
/// by `weight`; the previous vertex of each on its path.
struct Paths {
  std::vector<double> cost;
  std::vector<int> previous;
};

Paths shortest_paths(const Mesh& mesh, const std::vector<char>& inside, int source,
                     const std::function<double(int, int)>& weight) {
  const size_t n = mesh.n_vertices();
  Paths p{std::vector<double>(n, std::numeric_limits<double>::infinity()), std::vector<int>(n, -1)};
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  p.cost[source] = 0;
  heap.emplace(0.0, source);
  while (!heap.empty()) {
    const auto [c, v] = heap.top();
    heap.pop();
    if (c > p.cost[v]) continue;
    for (auto w : mesh.vv_range(mesh.vertex_handle(v))) {
      if (!inside[w.idx()]) continue;
      const double cw = c + weight(v, w.idx());
      if (cw < p.cost[w.idx()]) {
        p.cost[w.idx()] = cw;
        p.previous[w.idx()] = v;
        heap.emplace(cw, w.idx());
      }
    }
  }
  return p;
}

/// The inside vertex of largest finite cost (lowest index on a tie).
int farthest(const Paths& p) {
  int best = -1;
  for (size_t v = 0; v < p.cost.size(); ++v)
    if (std::isfinite(p.cost[v]) && (best < 0 || p.cost[v] > p.cost[best]))
      best = static_cast<int>(v);
  return best;
}

/// A vertex as a point of one of its faces.
SurfacePoint at_vertex(const Mesh& mesh, int v) {
  const auto vh = mesh.vertex_handle(v);
  SurfacePoint s;
  s.position = mesh.point(vh);
  for (auto f : mesh.vf_range(vh)) {
    s.face = f.idx();
    int c = 0;
    for (auto u : mesh.fv_range(f)) {
      s.barycentric[c] = u == vh ? 1.0 : 0.0;
      ++c;
    }
    break;
  }
  return s;
}

}  // namespace

SpiralResult ridge_pass(const Mesh& mesh, const std::vector<double>& bdm, const SpiralOptions& o) {
  SpiralResult r;
  r.end = SpiralEnd::kNoContour;
  const double m = o.margin(), W = o.pitch_mm;
  std::vector<char> inside(mesh.n_vertices(), 0);
  int peak = -1;
  for (auto v : mesh.vertices()) {
    const double b = bdm[v.idx()];
    if (!(std::isfinite(b) && b >= m)) continue;
    if (o.face_mask) {
      bool in_mask = false;
      for (auto f : mesh.vf_range(v)) in_mask = in_mask || (*o.face_mask)[f.idx()];
      if (!in_mask) continue;
    }
    inside[v.idx()] = 1;
    if (peak < 0 || b > bdm[peak]) peak = v.idx();
  }
  if (peak < 0) return r;
  auto length = [&](int a, int b) {
    return (mesh.point(mesh.vertex_handle(a)) - mesh.point(mesh.vertex_handle(b))).norm();
  };
  // The ends: farthest along the surface from the peak, then farthest from that end.
  const int a = farthest(shortest_paths(mesh, inside, peak, length));
  const int b = farthest(shortest_paths(mesh, inside, a, length));
  if (a < 0 || b < 0 || a == b) return r;
  // Along the crest: an edge low on the map costs far more than one on the ridge.
  const Paths crest = shortest_paths(mesh, inside, a, [&](int u, int v) {
    const double mid = 0.5 * (bdm[u] + bdm[v]);
    return length(u, v) / (mid * mid);
  });
  std::vector<int> path;
  for (int v = b; v >= 0; v = crest.previous[v]) path.push_back(v);
  if (path.back() != a) return r;
  std::reverse(path.begin(), path.end());
  for (int v : path) {
    r.points.push_back(at_vertex(mesh, v));
    r.bdm.push_back(bdm[v]);
  }
  for (size_t i = 1; i < r.points.size(); ++i)
    r.length_mm += (r.points[i].position - r.points[i - 1].position).norm();
  if (!(r.length_mm > 2.0 * W)) return SpiralResult();
  r.turn_start = {0};
  r.end = SpiralEnd::kRidge;
  r.end_value_mm = bdm[peak];
  r.area_inside_mm2 = 0;  // the pass runs the region's length: nothing lies inside it
  return r;
}

}  // namespace spiralcool
