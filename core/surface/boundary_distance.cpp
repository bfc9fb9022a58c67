#include "core/surface/boundary_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <string>

#include "core/errors.h"

namespace spiralcool {

namespace {

/// Monotone priority queue for Dijkstra with positive edge weights of at least `width` (Dinitz's
/// refinement of Dial's buckets): every node in the lowest non-empty bucket [i·w, (i+1)·w) is
/// already final, because any other path to it leaves a node of that bucket and adds at least w.
/// Buckets form a ring spanning the longest edge weight. A plain binary heap takes over when the
/// weights are so uneven that the ring would be huge (near-degenerate triangles).
class MonotoneQueue {
 public:
  MonotoneQueue(double min_weight, double max_weight) {
    if (min_weight > 0 && max_weight / min_weight < 1e5) {
      width_ = min_weight;
      ring_.resize(static_cast<std::size_t>(max_weight / min_weight) + 2);
    }
  }
  void push(double d, int node) {
    ++size_;
    if (ring_.empty()) {
      heap_.push({d, node});
      return;
    }
    const auto b = static_cast<std::size_t>(d / width_);
    ring_[b % ring_.size()].push_back(node);
  }
  bool empty() const { return size_ == 0; }
  /// Hands every entry of the lowest non-empty bucket (or the heap's top) to `visit`, in order.
  template <class Visit>
  void pop_batch(Visit&& visit) {
    if (ring_.empty()) {
      const auto top = heap_.top();
      heap_.pop();
      --size_;
      visit(top.node);
      return;
    }
    while (ring_[cursor_ % ring_.size()].empty()) ++cursor_;
    auto& bucket = ring_[cursor_ % ring_.size()];
    batch_.swap(bucket);
    size_ -= batch_.size();
    for (int node : batch_) visit(node);
    batch_.clear();
  }

 private:
  struct Entry {
    double d;
    int node;
    bool operator>(const Entry& o) const { return d > o.d || (d == o.d && node > o.node); }
  };
  double width_ = 0;
  std::size_t cursor_ = 0, size_ = 0;
  std::vector<std::vector<int>> ring_;
  std::vector<int> batch_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap_;
};

}  // namespace

BoundaryDistanceResult boundary_distance(const Mesh& mesh, const BoundaryDistanceOptions& options) {
  const int k = options.refine;
  if (k < 0 || k > 64)
    throw InputError("refine " + std::to_string(k) + " virtual nodes per edge: allowed 0 to 64");
  const int nv = static_cast<int>(mesh.n_vertices());
  const int ne = static_cast<int>(mesh.n_edges());
  const int nh = static_cast<int>(mesh.n_halfedges());
  const std::vector<char>* mask = options.face_mask;
  if (mask && mask->size() != mesh.n_faces())
    throw InputError("boundary_distance: face mask has " + std::to_string(mask->size()) +
                     " entries, the mesh " + std::to_string(mesh.n_faces()) + " faces");
  const std::vector<char>* sources = options.source_vertex;
  if (sources && sources->size() != mesh.n_vertices())
    throw InputError("boundary_distance: source flags for " + std::to_string(sources->size()) +
                     " vertices, the mesh has " + std::to_string(mesh.n_vertices()));

  // Flattened connectivity: the hot loop reads only these arrays.
  // For half-edge h: its face inside the (masked) surface or -1, the edges of next(h) and prev(h),
  // and the vertex opposite h in its face.
  std::vector<int> he_face(nh), he_next_edge(nh), he_prev_edge(nh), he_opp_vertex(nh);
  std::vector<int> edge_v0(ne), edge_v1(ne);
  for (int e = 0; e < ne; ++e) {
    auto h0 = mesh.halfedge_handle(mesh.edge_handle(e), 0);
    edge_v0[e] = mesh.from_vertex_handle(h0).idx();
    edge_v1[e] = mesh.to_vertex_handle(h0).idx();
  }
  for (int h = 0; h < nh; ++h) {
    auto hh = mesh.halfedge_handle(h);
    auto f = mesh.face_handle(hh);
    int fi = f.is_valid() ? f.idx() : -1;
    if (fi >= 0 && mask && !(*mask)[fi]) fi = -1;
    he_face[h] = fi;
    auto hn = mesh.next_halfedge_handle(hh);
    he_next_edge[h] = mesh.edge_handle(hn).idx();
    he_prev_edge[h] = mesh.edge_handle(mesh.prev_halfedge_handle(hh)).idx();
    he_opp_vertex[h] = mesh.to_vertex_handle(hn).idx();
  }
  // Outgoing half-edges per vertex (CSR), restricted to edges that touch the surface.
  std::vector<int> out_start(nv + 1, 0), out_he;
  out_he.reserve(nh);
  for (int v = 0; v < nv; ++v) {
    for (auto h : mesh.voh_range(mesh.vertex_handle(v))) {
      const int hi = h.idx();
      if (he_face[hi] >= 0 || he_face[hi ^ 1] >= 0) out_he.push_back(hi);
    }
    out_start[v + 1] = static_cast<int>(out_he.size());
  }

  // Node ids: vertex v → v; virtual node j (0..k-1, from edge_v0 towards edge_v1) on edge e →
  // nv + e·k + j.
  const std::size_t n_nodes = static_cast<std::size_t>(nv) + static_cast<std::size_t>(ne) * k;
  std::vector<Vec3> pos(n_nodes);
  for (int v = 0; v < nv; ++v) pos[v] = mesh.point(mesh.vertex_handle(v));
  for (int e = 0; e < ne; ++e) {
    const Vec3& a = pos[edge_v0[e]];
    const Vec3& b = pos[edge_v1[e]];
    for (int j = 0; j < k; ++j) {
      const double t = static_cast<double>(j + 1) / (k + 1);
      pos[nv + static_cast<std::size_t>(e) * k + j] = (1.0 - t) * a + t * b;
    }
  }

  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n_nodes, inf);
  std::vector<char> done(n_nodes, 0);
  // Bounds on the graph's edge weights size the queue's buckets. A node on one edge of a triangle
  // is at least (its distance to the shared corner) · sin(corner angle) from any node of another
  // edge, so with corner vectors a and b that gives |a × b| / ((k + 1) |b|) as a lower bound.
  double min_w = inf, max_w = 0;
  for (auto f : mesh.faces()) {
    const auto p = face_points(mesh, f);
    for (int c = 0; c < 3; ++c) {
      const Vec3 a = p[(c + 1) % 3] - p[c], b = p[(c + 2) % 3] - p[c];
      const double area2 = a.cross(b).norm();
      min_w = std::min({min_w, area2 / ((k + 1) * b.norm()), area2 / ((k + 1) * a.norm())});
      max_w = std::max(max_w, a.norm() + b.norm());
    }
  }
  MonotoneQueue heap(min_w, max_w);

  BoundaryDistanceResult result;
  result.graph_nodes = n_nodes;
  // Sources: every node on a boundary edge of the (masked) surface.
  for (int e = 0; e < ne; ++e) {
    const bool in0 = he_face[2 * e] >= 0, in1 = he_face[2 * e + 1] >= 0;
    if (in0 == in1) continue;
    result.has_boundary = true;
    const int ids[2] = {edge_v0[e], edge_v1[e]};
    if (sources && !((*sources)[ids[0]] && (*sources)[ids[1]])) continue;
    for (int v : ids)
      if (dist[v] != 0.0) {
        dist[v] = 0.0;
        heap.push(0.0, v);
      }
    for (int j = 0; j < k; ++j) {
      const int node = nv + e * k + j;
      dist[node] = 0.0;
      heap.push(0.0, node);
    }
  }

  std::size_t relaxations = 0;
  auto relax = [&](int from, int to) {
    ++relaxations;
    if (done[to]) return;
    const double d = dist[from] + (pos[from] - pos[to]).norm();
    if (d < dist[to]) {
      dist[to] = d;
      heap.push(d, to);
    }
  };
  // All k virtual nodes of edge e, and (when with_ends) its two vertices.
  auto relax_edge_nodes = [&](int from, int e) {
    const int base = nv + e * k;
    for (int j = 0; j < k; ++j) relax(from, base + j);
  };
  // Neighbours inside the face of half-edge h, for a node lying on h's edge: the nodes of the other
  // two edges and the opposite corner.
  auto relax_face_of = [&](int from, int h) {
    if (he_face[h] < 0) return;
    relax_edge_nodes(from, he_next_edge[h]);
    relax_edge_nodes(from, he_prev_edge[h]);
    relax(from, he_opp_vertex[h]);
  };

  auto settle = [&](int u) {
    if (done[u]) return;
    done[u] = 1;
    if (u < nv) {
      for (int s = out_start[u]; s < out_start[u + 1]; ++s) {
        const int h = out_he[s];
        const int e = h >> 1;
        // Along the edge: the virtual node next to u, or the far vertex when k = 0.
        if (k == 0)
          relax(u, edge_v0[e] == u ? edge_v1[e] : edge_v0[e]);
        else
          relax(u, nv + e * k + (edge_v0[e] == u ? 0 : k - 1));
        // Inside the face of h (h leaves u): the nodes on the edge opposite u.
        if (he_face[h] >= 0) relax_edge_nodes(u, he_next_edge[h]);
      }
    } else {
      const int e = (u - nv) / k;
      const int j = (u - nv) % k;
      relax(u, j == 0 ? edge_v0[e] : u - 1);
      relax(u, j == k - 1 ? edge_v1[e] : u + 1);
      relax_face_of(u, 2 * e);
      relax_face_of(u, 2 * e + 1);
    }
  };
  while (!heap.empty()) heap.pop_batch(settle);

  result.relaxations = relaxations;
  result.distance.assign(dist.begin(), dist.begin() + nv);
  for (int v = 0; v < nv; ++v) {
    // A vertex that touches no face of the surface is not part of it.
    if (out_start[v] == out_start[v + 1]) result.distance[v] = inf;
    if (std::isfinite(result.distance[v]))
      result.max_distance = std::max(result.max_distance, result.distance[v]);
  }
  return result;
}

double interpolate(const Mesh& mesh, const std::vector<double>& field, OpenMesh::FaceHandle f,
                   const Vec3& barycentric) {
  double value = 0.0;
  int i = 0;
  for (auto v : mesh.fv_range(f)) value += barycentric[i++] * field[v.idx()];
  return value;
}

}  // namespace spiralcool
