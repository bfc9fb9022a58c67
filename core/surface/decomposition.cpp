#include "core/surface/decomposition.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <queue>
#include <string>

#include "core/errors.h"
#include "core/format.h"
#include "core/mesh/face_front.h"
#include "core/surface/boundary_distance.h"
#include "core/surface/contours.h"
#include "core/surface/ring_path.h"

namespace spiralcool {

namespace {

struct Pending {
  std::vector<int> faces;  // parent faces, ascending
  std::vector<int> cuts;   // parent edges
  int depth = 0;
  double split_bdm = 0;
  int split_loops = 0;
  int holes_cut = 0;
};

/// The BDM of a pending region's submesh: the surface's own, when the region is the whole
/// surface uncut (same vertices, same order), else computed afresh.
BoundaryDistanceResult region_bdm(const Mesh& mesh, const Submesh& sub, const Pending& r,
                                  const DecompositionOptions& o) {
  const bool whole =
      r.depth == 0 && r.cuts.empty() && o.surface_bdm && sub.mesh.n_vertices() == mesh.n_vertices();
  if (!whole) {
    BoundaryDistanceOptions bo;
    bo.refine = o.refine;
    return boundary_distance(sub.mesh, bo);
  }
  BoundaryDistanceResult bdm;
  bdm.distance = *o.surface_bdm;
  bdm.has_boundary = true;
  for (double v : bdm.distance)
    if (std::isfinite(v)) bdm.max_distance = std::max(bdm.max_distance, v);
  return bdm;
}

/// The levels the decomposition tests: offset + i·ω, islands lower than min_height_fraction·ω
/// ignored.
OmegaSimpleOptions level_options(const DecompositionOptions& o) {
  OmegaSimpleOptions so;
  so.min_height_mm = o.min_height_fraction * o.omega_mm;
  so.offset = o.offset_mm.value_or(0.5 * o.omega_mm);
  return so;
}

/// A finished region's figures from its pending entry and its BDM (its mesh is already set).
void describe_leaf(Region& leaf, const Pending& r, BoundaryDistanceResult bdm) {
  leaf.bdm = std::move(bdm.distance);
  leaf.max_bdm_mm = bdm.max_distance;
  leaf.faces = r.faces;
  leaf.cut_edges = r.cuts;
  leaf.depth = r.depth;
  leaf.split_bdm_mm = r.split_bdm;
  leaf.split_loops = r.split_loops;
  leaf.holes_cut = r.holes_cut;
  leaf.area_mm2 = surface_area(leaf.mesh.mesh);
}

/// Records the split of region r into `clusters` pieces (label per face of its submesh, whose
/// parent faces are parent_face) and queues the pieces, one generation deeper.
void queue_split(const Pending& r, const std::vector<int>& parent_face,
                 const std::vector<int>& label, int clusters, const OmegaSimpleResult& topo,
                 DecompositionResult& result, std::deque<Pending>& work) {
  result.splits.push_back({r.depth, static_cast<int>(r.faces.size()), topo.first_split_value,
                           topo.loops_at_split, clusters});
  std::vector<Pending> parts(clusters);
  for (size_t i = 0; i < label.size(); ++i) parts[label[i]].faces.push_back(parent_face[i]);
  for (auto& p : parts) {
    std::sort(p.faces.begin(), p.faces.end());
    p.cuts = r.cuts;
    p.depth = r.depth + 1;
    p.split_bdm = topo.first_split_value;
    p.split_loops = topo.loops_at_split;
    work.push_back(std::move(p));
  }
}

/// Parent edge joining two parent vertices (they are adjacent in the parent by construction).
int parent_edge(const Mesh& parent, int a, int b) {
  auto h = parent.find_halfedge(parent.vertex_handle(a), parent.vertex_handle(b));
  return h.is_valid() ? parent.edge_handle(h).idx() : -1;
}

/// Edges of the parent that cut the region's boundary loops into one: shortest paths (by edge
/// length) from the longest loop to each other loop in turn, merging the loop reached each time.
std::vector<int> hole_cuts(const Mesh& parent, const Submesh& s) {
  const Mesh& m = s.mesh;
  const BoundaryLoops boundary = boundary_loops(m);
  std::vector<int> loop_of(m.n_vertices(), -1);
  for (size_t id = 0; id < boundary.vertices.size(); ++id)
    for (int v : boundary.vertices[id]) loop_of[v] = static_cast<int>(id);
  const int loops = static_cast<int>(boundary.vertices.size());
  std::vector<int> cuts;
  if (loops < 2) return cuts;
  std::vector<char> joined(loops, 0);
  joined[boundary.longest()] = 1;
  const double inf = std::numeric_limits<double>::infinity();
  for (int round = 1; round < loops; ++round) {
    std::vector<double> dist(m.n_vertices(), inf);
    std::vector<int> pred(m.n_vertices(), -1);
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
    for (auto v : m.vertices())
      if (loop_of[v.idx()] >= 0 && joined[loop_of[v.idx()]]) {
        dist[v.idx()] = 0;
        heap.push({0.0, v.idx()});
      }
    int reached = -1;
    while (!heap.empty()) {
      auto [d, u] = heap.top();
      heap.pop();
      if (d > dist[u]) continue;
      if (loop_of[u] >= 0 && !joined[loop_of[u]]) {
        reached = u;
        break;
      }
      for (auto h : m.voh_range(m.vertex_handle(u))) {
        const int w = m.to_vertex_handle(h).idx();
        const double nd = d + m.calc_edge_length(h);
        if (nd < dist[w]) {
          dist[w] = nd;
          pred[w] = u;
          heap.push({nd, w});
        }
      }
    }
    if (reached < 0) break;  // the loops lie on separate pieces: nothing to cut
    for (int v = reached; pred[v] >= 0; v = pred[v]) {
      const int e = parent_edge(parent, s.parent_vertex[v], s.parent_vertex[pred[v]]);
      if (e >= 0) cuts.push_back(e);
    }
    joined[loop_of[reached]] = 1;
  }
  return cuts;
}

std::vector<int> faces_to_clusters(const Mesh& m, const std::vector<int>& cluster,
                                   int smoothing_passes, int& clusters);

/// Splits region mesh `m` (BDM `bdm`, first multi-loop level `level`) into seed clusters. Returns
/// per-face cluster labels (0 … clusters−1) or an empty vector when the seeds form one cluster.
std::vector<int> split_by_seeds(const Mesh& m, const std::vector<double>& bdm, double level,
                                double min_height, int smoothing_passes, int& clusters) {
  // Seeds and their clusters: vertices above the level, flooded along edges. Clusters whose peak
  // does not rise min_height above the level are ripples of the discrete map, not regions.
  const SuperlevelPieces pieces = superlevel_pieces(m, bdm, level);
  std::vector<int> significant(pieces.count(), -1);
  clusters = 0;
  for (int p = 0; p < pieces.count(); ++p)
    if (pieces.peak[p] >= level + min_height) significant[p] = clusters++;
  std::vector<int> cluster(m.n_vertices(), -1);
  for (size_t v = 0; v < cluster.size(); ++v)
    if (pieces.piece[v] >= 0) cluster[v] = significant[pieces.piece[v]];
  if (clusters < 2) return {};
  return faces_to_clusters(m, cluster, smoothing_passes, clusters);
}

/// Per-face labels from per-vertex clusters (−1: none): multi-source Dijkstra on the dual graph
/// from the faces around each cluster, boundaries smoothed, every region made one piece.
std::vector<int> faces_to_clusters(const Mesh& m, const std::vector<int>& cluster,
                                   int smoothing_passes, int& clusters) {
  const int nf = static_cast<int>(m.n_faces());
  // Multi-source Dijkstra on the dual graph from the faces around each cluster.
  std::vector<int> seed(nf, -1);
  for (auto f : m.faces())
    for (auto v : m.fv_range(f))
      if (cluster[v.idx()] >= 0) {
        // A face cannot touch two clusters: its corners are pairwise joined by edges.
        seed[f.idx()] = cluster[v.idx()];
        break;
      }
  std::vector<int> label = face_front(m, seed).label;
  // Faces in pieces that no seed reaches (possible only on a disconnected region) join cluster 0.
  for (int& l : label)
    if (l < 0) l = 0;

  // Smoothing: move a face to a neighbouring region when the boundary gets shorter, that is when it
  // shares more edge length with that region than with its own. Each move strictly shortens the
  // boundary, so the passes end; their number is bounded as well.
  std::vector<int> size(clusters, 0);
  for (int l : label) ++size[l];
  for (int pass = 0; pass < smoothing_passes; ++pass) {
    bool moved = false;
    for (auto f : m.faces()) {
      const int own = label[f.idx()];
      if (size[own] <= 1) continue;
      std::map<int, double> shared;
      for (auto h : m.fh_range(f)) {
        auto g = m.face_handle(m.opposite_halfedge_handle(h));
        if (g.is_valid()) shared[label[g.idx()]] += m.calc_edge_length(h);
      }
      int best = own;
      for (const auto& [l, len] : shared)
        if (l != own && len > shared[own] + 1e-12 && (best == own || len > shared[best])) best = l;
      if (best != own) {
        label[f.idx()] = best;
        --size[own];
        ++size[best];
        moved = true;
      }
    }
    if (!moved) break;
  }

  // Each region keeps its largest edge-connected piece; smaller pieces go to the neighbouring
  // region they share the longest boundary with. Repeated until every region is one piece.
  for (int round = 0; round < nf; ++round) {
    std::vector<int> piece(nf, -1);
    std::vector<int> piece_label, piece_size;
    for (int f0 = 0; f0 < nf; ++f0) {
      if (piece[f0] >= 0) continue;
      const int id = static_cast<int>(piece_label.size());
      piece_label.push_back(label[f0]);
      piece_size.push_back(0);
      std::deque<int> queue{f0};
      piece[f0] = id;
      while (!queue.empty()) {
        const int f = queue.front();
        queue.pop_front();
        ++piece_size[id];
        for (auto g : m.ff_range(m.face_handle(f)))
          if (piece[g.idx()] < 0 && label[g.idx()] == label[f]) {
            piece[g.idx()] = id;
            queue.push_back(g.idx());
          }
      }
    }
    std::vector<int> largest(clusters, -1);
    for (int p = 0; p < static_cast<int>(piece_label.size()); ++p) {
      int& best = largest[piece_label[p]];
      if (best < 0 || piece_size[p] > piece_size[best]) best = p;
    }
    bool changed = false;
    for (int p = 0; p < static_cast<int>(piece_label.size()); ++p) {
      if (largest[piece_label[p]] == p) continue;
      std::map<int, double> shared;
      for (int f = 0; f < nf; ++f) {
        if (piece[f] != p) continue;
        for (auto h : m.fh_range(m.face_handle(f))) {
          auto g = m.face_handle(m.opposite_halfedge_handle(h));
          if (g.is_valid() && piece[g.idx()] != p) shared[label[g.idx()]] += m.calc_edge_length(h);
        }
      }
      if (shared.empty()) continue;  // an isolated piece of the surface: leave it
      int best = shared.begin()->first;
      for (const auto& [l, len] : shared)
        if (len > shared[best]) best = l;
      for (int f = 0; f < nf; ++f)
        if (piece[f] == p) label[f] = best;
      changed = true;
    }
    if (!changed) break;
  }
  // Clusters may have lost every face to the connectivity repair only if they were a single piece
  // smaller than another piece of the same label, which cannot happen; count what is left anyway.
  std::vector<int> renumber(clusters, -1);
  int used = 0;
  for (int& l : label) {
    if (renumber[l] < 0) renumber[l] = used++;
    l = renumber[l];
  }
  clusters = used;
  return clusters >= 2 ? label : std::vector<int>{};
}

}  // namespace

DecompositionResult decompose(const Mesh& mesh, const DecompositionOptions& o) {
  if (!(o.omega_mm > 0) || !std::isfinite(o.omega_mm))
    throw InputError("decomposition: ω = " + short_number(o.omega_mm) + " mm; must be > 0");
  DecompositionResult result;
  result.face_region.assign(mesh.n_faces(), 0);
  std::deque<Pending> work;
  {
    Pending all;
    all.faces.resize(mesh.n_faces());
    for (int f = 0; f < static_cast<int>(mesh.n_faces()); ++f) all.faces[f] = f;
    work.push_back(std::move(all));
  }
  int regions_made = 1;
  std::vector<Region> leaves;
  while (!work.empty()) {
    Pending r = std::move(work.front());
    work.pop_front();
    Region leaf;
    leaf.mesh = extract_submesh(mesh, r.faces, r.cuts);
    const int loops = boundary_loop_count(leaf.mesh.mesh);
    if (o.ring_holes && loops > 1) {
      // Holes, before any cut: split where the levels do (§4.2 — the borders then run through the
      // narrow gaps between the holes and the boundary); a region with one hole whose levels are
      // rings round it is left uncut. What is left with holes is cut below.
      BoundaryDistanceResult bdm = region_bdm(mesh, leaf.mesh, r, o);
      const OmegaSimpleOptions so = level_options(o);
      const auto topo = omega_simple(leaf.mesh.mesh, bdm.distance, o.omega_mm, so);
      if (!topo.simple && r.depth < o.max_depth && regions_made < o.max_regions) {
        int clusters = 0;
        const auto label = split_by_seeds(leaf.mesh.mesh, bdm.distance, topo.first_split_value,
                                          so.min_height_mm, o.smoothing_passes, clusters);
        if (!label.empty()) {
          queue_split(r, leaf.mesh.parent_face, label, clusters, topo, result, work);
          regions_made += clusters - 1;
          continue;
        }
      }
      SpiralOptions ro;
      ro.pitch_mm = o.omega_mm;
      ro.margin_mm = so.offset;
      ro.min_island_height_mm = so.min_height_mm;
      if (topo.simple && loops == 2 && ring_simple(leaf.mesh.mesh, bdm.distance, ro)) {
        describe_leaf(leaf, r, std::move(bdm));
        leaf.omega_simple = true;
        leaf.rings = true;
        leaves.push_back(std::move(leaf));
        continue;
      }
    }
    if (o.cut_holes && boundary_loop_count(leaf.mesh.mesh) > 1) {
      const auto cuts = hole_cuts(mesh, leaf.mesh);
      r.holes_cut = boundary_loop_count(leaf.mesh.mesh) - 1;
      result.holes_cut += r.holes_cut;
      r.cuts.insert(r.cuts.end(), cuts.begin(), cuts.end());
      std::sort(r.cuts.begin(), r.cuts.end());
      r.cuts.erase(std::unique(r.cuts.begin(), r.cuts.end()), r.cuts.end());
      leaf.mesh = extract_submesh(mesh, r.faces, r.cuts);
    }
    BoundaryDistanceResult bdm = region_bdm(mesh, leaf.mesh, r, o);
    if (!bdm.has_boundary)
      throw InputError("the surface is closed (no boundary loop); a working surface must be open");
    const OmegaSimpleOptions so = level_options(o);
    const auto topo = omega_simple(leaf.mesh.mesh, bdm.distance, o.omega_mm, so);
    describe_leaf(leaf, r, bdm);
    if (topo.simple) {
      leaf.omega_simple = true;
      leaves.push_back(std::move(leaf));
      continue;
    }
    if (r.depth >= o.max_depth || regions_made >= o.max_regions) {
      result.bound_hit = true;
      leaf.note = "splitting bound reached";
      leaves.push_back(std::move(leaf));
      continue;
    }
    int clusters = 0;
    const auto label = split_by_seeds(leaf.mesh.mesh, bdm.distance, topo.first_split_value,
                                      so.min_height_mm, o.smoothing_passes, clusters);
    if (label.empty()) {
      leaf.note = "the level at " + std::to_string(topo.first_split_value) + " mm has " +
                  std::to_string(topo.loops_at_split) + " pieces but they form one seed cluster";
      leaves.push_back(std::move(leaf));
      continue;
    }
    queue_split(r, leaf.mesh.parent_face, label, clusters, topo, result, work);
    regions_made += clusters - 1;
  }
  std::sort(leaves.begin(), leaves.end(),
            [](const Region& a, const Region& b) { return a.faces.front() < b.faces.front(); });
  for (size_t i = 0; i < leaves.size(); ++i) {
    leaves[i].id = static_cast<int>(i) + 1;
    for (int f : leaves[i].faces) result.face_region[f] = leaves[i].id;
  }
  result.regions = std::move(leaves);
  return result;
}

}  // namespace spiralcool
