#include "core/surface/winding_spiral.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <string>
#include <utility>

#include "core/errors.h"
#include "core/format.h"
#include "core/surface/contours.h"

namespace spiralcool {

double WindingField::at(const Mesh& mesh, int face, int corner) const {
  int i = 0;
  for (auto v : mesh.fv_range(mesh.face_handle(face)))
    if (i++ == corner) return theta[v.idx()] + ((corner_jump[face] >> corner) & 1);
  return 0.0;
}

namespace {

std::array<int, 3> corners_of(const Mesh& mesh, OpenMesh::FaceHandle f) {
  std::array<int, 3> c{};
  int i = 0;
  for (auto v : mesh.fv_range(f)) c[i++] = v.idx();
  return c;
}

/// Gradients of the three hat functions of a face (zero for a degenerate face), and its area.
struct FaceGradients {
  std::array<Vec3, 3> grad;
  double area = 0;
};

FaceGradients face_gradients(const Mesh& mesh, const std::array<int, 3>& c) {
  FaceGradients g;
  const Vec3 x[3] = {mesh.point(mesh.vertex_handle(c[0])), mesh.point(mesh.vertex_handle(c[1])),
                     mesh.point(mesh.vertex_handle(c[2]))};
  const Vec3 n = (x[1] - x[0]).cross(x[2] - x[0]);
  const double twice = n.norm();
  for (auto& v : g.grad) v = Vec3::Zero();
  if (!(twice > 0)) return g;
  const Vec3 nh = n / twice;
  for (int i = 0; i < 3; ++i) g.grad[i] = nh.cross(x[(i + 2) % 3] - x[(i + 1) % 3]) / twice;
  g.area = 0.5 * twice;
  return g;
}

/// The middle of the map's ridge: of the vertices within `plateau` of u's maximum, the one halfway
/// along the longest path inside them (two breadth-first sweeps by edge length), so that on a long
/// ridge θ winds round its middle rather than round one end.
int ridge_middle(const Mesh& mesh, const std::vector<double>& u, double plateau) {
  const int nv = static_cast<int>(mesh.n_vertices());
  int top = -1;
  for (int v = 0; v < nv; ++v)
    if (!mesh.is_boundary(mesh.vertex_handle(v)) && (top < 0 || u[v] > u[top])) top = v;
  if (top < 0) return -1;
  std::vector<char> in(nv, 0);
  for (int v = 0; v < nv; ++v)
    in[v] = !mesh.is_boundary(mesh.vertex_handle(v)) && u[v] >= u[top] - plateau;
  // Dijkstra within the plateau's piece that holds the top.
  auto sweep = [&](int from, std::vector<int>& pred) {
    std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
    pred.assign(nv, -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    dist[from] = 0;
    queue.push({0.0, from});
    int far = from;
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > dist[v]) continue;
      if (d > dist[far] || (d == dist[far] && v < far)) far = v;
      for (auto q : mesh.vv_range(mesh.vertex_handle(v))) {
        if (!in[q.idx()]) continue;
        const double nd = d + (mesh.point(q) - mesh.point(mesh.vertex_handle(v))).norm();
        if (nd < dist[q.idx()]) {
          dist[q.idx()] = nd;
          pred[q.idx()] = v;
          queue.push({nd, q.idx()});
        }
      }
    }
    return std::make_pair(far, dist[far]);
  };
  std::vector<int> pred;
  const int end1 = sweep(top, pred).first;
  const auto [end2, length] = sweep(end1, pred);
  int v = end2;
  double walked = 0;
  while (pred[v] >= 0 && walked < 0.5 * length) {
    walked += (mesh.point(mesh.vertex_handle(v)) - mesh.point(mesh.vertex_handle(pred[v]))).norm();
    v = pred[v];
  }
  return v;
}

}  // namespace

WindingField winding_field(const Mesh& mesh, const std::vector<double>& u,
                           const WindingFieldOptions& o) {
  return std::move(winding_fields(mesh, u, o, {o.climb_mm}).front());
}

std::vector<WindingField> winding_fields(const Mesh& mesh, const std::vector<double>& u,
                                         const WindingFieldOptions& o,
                                         const std::vector<double>& climbs_mm) {
  if (u.size() != mesh.n_vertices())
    throw InputError("winding field: the BDM has " + std::to_string(u.size()) + " values for " +
                     std::to_string(mesh.n_vertices()) + " vertices");
  WindingField w;
  const int nv = static_cast<int>(mesh.n_vertices());
  const int nf = static_cast<int>(mesh.n_faces());
  w.theta.assign(nv, 0.0);
  w.corner_jump.assign(nf, 0);
  w.peak = ridge_middle(mesh, u, o.plateau_mm.value_or(1.0));
  if (w.peak < 0) throw InputError("winding field: the surface has no interior vertex");
  // The seam runs down u's steepest edges, close to a gradient line, so that θ's jump lies across
  // the contours' direction, where θ varies anyway.
  w.seam.push_back(w.peak);
  while (!mesh.is_boundary(mesh.vertex_handle(w.seam.back()))) {
    const int v = w.seam.back();
    const Vec3& p = mesh.point(mesh.vertex_handle(v));
    int next = -1;
    double best = 0;
    for (auto q : mesh.vv_range(mesh.vertex_handle(v))) {
      const double slope = (u[v] - u[q.idx()]) / std::max((mesh.point(q) - p).norm(), 1e-300);
      if (slope > best || (slope == best && next >= 0 && q.idx() < next)) {
        best = slope;
        next = q.idx();
      }
    }
    if (next < 0 || w.seam.size() > mesh.n_vertices())
      throw DesignError("winding field: no descent from the peak to the boundary");
    w.seam.push_back(next);
  }
  std::reverse(w.seam.begin(), w.seam.end());  // boundary first
  const int start = w.seam.front();
  // Corners left of the seam: round each seam vertex counter-clockwise from the edge ahead to the
  // edge behind (or to the boundary at the first vertex).
  for (size_t k = 0; k + 1 < w.seam.size(); ++k) {
    const auto v = mesh.vertex_handle(w.seam[k]);
    auto h = mesh.find_halfedge(v, mesh.vertex_handle(w.seam[k + 1]));
    const int behind = k > 0 ? w.seam[k - 1] : -1;
    for (size_t guard = 0; guard <= mesh.valence(v); ++guard) {
      const auto f = mesh.face_handle(h);
      if (!f.is_valid()) break;
      const auto c = corners_of(mesh, f);
      for (int i = 0; i < 3; ++i)
        if (c[i] == w.seam[k]) w.corner_jump[f.idx()] |= static_cast<std::uint8_t>(1u << i);
      h = mesh.opposite_halfedge_handle(mesh.prev_halfedge_handle(h));
      if (mesh.to_vertex_handle(h).idx() == behind) break;
    }
  }

  // Fixed boundary: θ is the arc-length fraction from the seam's foot, counter-clockwise (the
  // faces' orientation), so the outermost turn climbs evenly as §3's first turn does; with a climb
  // length it stays 0 round the boundary and climbs to 1 over the last stretch. Boundary halfedges
  // run clockwise: collect the loop, then walk it backwards.
  const size_t nk = climbs_mm.size();
  std::vector<char> fixed(nv, 0);
  fixed[start] = 1;  // θ = 0 there in either case
  std::vector<std::vector<double>> given(nk, std::vector<double>(nv, 0.0));
  if (o.fix_boundary) {
    std::vector<int> loop;
    std::vector<double> step;
    const auto h0 = mesh.halfedge_handle(mesh.vertex_handle(start));
    auto h = h0;
    do {
      loop.push_back(mesh.from_vertex_handle(h).idx());
      step.push_back(mesh.calc_edge_length(h));
      h = mesh.next_halfedge_handle(h);
    } while (h != h0 && loop.size() <= mesh.n_vertices());
    double total = 0;
    for (double d : step) total += d;
    double s = 0;
    for (size_t i = loop.size() - 1; i > 0; --i) {
      s += step[i];
      fixed[loop[i]] = 1;
      for (size_t k = 0; k < nk; ++k) {
        const double climb = climbs_mm[k] > 0 ? std::min(climbs_mm[k], total) : total;
        given[k][loop[i]] = std::max(0.0, (s - (total - climb)) / climb);
      }
    }
  }
  // Unknowns: every vertex not fixed, but the peak. One matrix; a right-hand side per climb.
  std::vector<int> index(nv, -1);
  int n = 0;
  for (int v = 0; v < nv; ++v)
    if (!fixed[v] && v != w.peak) index[v] = n++;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd rhs =
      Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(std::max<size_t>(nk, 1)));
  for (auto f : mesh.faces()) {
    const auto c = corners_of(mesh, f);
    if (c[0] == w.peak || c[1] == w.peak || c[2] == w.peak) continue;
    const FaceGradients g = face_gradients(mesh, c);
    if (!(g.area > 0)) continue;
    Vec3 gu = Vec3::Zero();
    for (int i = 0; i < 3; ++i) gu += u[c[i]] * g.grad[i];
    const double len = gu.norm();
    const Vec3 gh = len > 0 ? Vec3(gu / len) : Vec3::Zero();
    double S[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        S[i][j] = g.area *
                  (g.grad[i].dot(gh) * g.grad[j].dot(gh) + o.smoothness * g.grad[i].dot(g.grad[j]));
    for (int i = 0; i < 3; ++i) {
      if (index[c[i]] < 0) continue;
      for (int j = 0; j < 3; ++j) {
        const double jump = (w.corner_jump[f.idx()] >> j) & 1;
        for (size_t k = 0; k < nk; ++k)
          rhs(index[c[i]], k) -= S[i][j] * (jump + (fixed[c[j]] ? given[k][c[j]] : 0.0));
        if (index[c[j]] >= 0) triplets.emplace_back(index[c[i]], index[c[j]], S[i][j]);
      }
    }
  }
  Eigen::SparseMatrix<double> M(n, n);
  M.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(M);
  if (solver.info() != Eigen::Success)
    throw DesignError("winding field: the system could not be factored");
  std::vector<WindingField> fields(nk, w);
  for (size_t k = 0; k < nk; ++k) {
    const Eigen::VectorXd x = solver.solve(rhs.col(static_cast<Eigen::Index>(k)));
    fields[k].theta = given[k];
    for (int v = 0; v < nv; ++v)
      if (index[v] >= 0) fields[k].theta[v] = x[index[v]];
  }
  return fields;
}

namespace {

/// Corners of face f and the level function u − P·θ at them, with the seam's jump.
void level_at(const Mesh& mesh, const std::vector<double>& u, const WindingField& w, double P,
              OpenMesh::FaceHandle f, std::array<int, 3>& c, std::array<double, 3>& val) {
  c = corners_of(mesh, f);
  for (int i = 0; i < 3; ++i)
    val[i] = u[c[i]] - P * (w.theta[c[i]] + ((w.corner_jump[f.idx()] >> i) & 1));
}

}  // namespace

std::optional<SeamPoint> seam_point(const Mesh& mesh, const std::vector<double>& u,
                                    const WindingField& w, double pitch, bool by_level,
                                    double value) {
  for (size_t k = 0; k + 1 < w.seam.size(); ++k) {
    const int a = w.seam[k], b = w.seam[k + 1];
    const auto h = mesh.find_halfedge(mesh.vertex_handle(a), mesh.vertex_handle(b));
    const auto right = mesh.face_handle(mesh.opposite_halfedge_handle(h));
    if (!right.is_valid()) continue;
    std::array<int, 3> c{};
    std::array<double, 3> val{};
    level_at(mesh, u, w, pitch, right, c, val);
    double ua = 0, ub = 0, va = 0, vb = 0;  // u and the level u − P·θ at the edge's ends
    for (int i = 0; i < 3; ++i) {
      if (c[i] == a) ua = u[a], va = val[i];
      if (c[i] == b) ub = u[b], vb = val[i];
    }
    const double fa = by_level ? va : ua, fb = by_level ? vb : ub;
    if (fa < value && fb >= value) {
      SeamPoint p;
      p.edge = k;
      p.lambda = (value - fa) / (fb - fa);
      p.level = va + p.lambda * (vb - va);
      return p;
    }
  }
  return std::nullopt;
}

LevelTrace trace_level(const Mesh& mesh, const std::vector<double>& u, const WindingField& w,
                       double pitch, const SeamPoint& from, bool forward, double stop_above,
                       double stop_below) {
  LevelTrace t;
  const int a = w.seam[from.edge], b = w.seam[from.edge + 1];
  const auto hab = mesh.find_halfedge(mesh.vertex_handle(a), mesh.vertex_handle(b));
  // Forwards the curve starts in the face right of the seam, where θ has its seam value;
  // backwards in the face left of it, where the same point lies a pitch lower.
  auto f = mesh.face_handle(forward ? mesh.opposite_halfedge_handle(hab) : hab);
  if (!f.is_valid()) return t;
  std::array<int, 3> c{};
  std::array<double, 3> val{};
  level_at(mesh, u, w, pitch, f, c, val);
  const double merge = 0.05 * average_edge_length(mesh);
  auto push = [&](OpenMesh::FaceHandle face, const Vec3& p, double value) {
    // A crossing next to a vertex lands within a hair of the previous one: keep one of them.
    if (!t.points.empty() && (t.points.back().position - p).norm() < merge) return;
    SurfacePoint sp;
    sp.face = face.idx();
    sp.position = p;
    sp.barycentric = barycentric_in_face(mesh, face, p);
    t.points.push_back(sp);
    t.bdm.push_back(value);
  };
  const Vec3 pa = mesh.point(mesh.vertex_handle(a)), pb = mesh.point(mesh.vertex_handle(b));
  push(f, pa + from.lambda * (pb - pa), u[a] + from.lambda * (u[b] - u[a]));
  double level = from.level - (forward ? 0.0 : pitch);
  int entry_a = a, entry_b = b;  // the edge the curve came in through
  double top = 0;
  for (double x : u) top = std::max(top, x);
  const size_t max_steps = static_cast<size_t>(mesh.n_faces() * (top / pitch + 3.0)) + 16;
  for (size_t step = 0; step < max_steps; ++step) {
    // Leave the face through the other edge whose ends lie on either side of the level (a corner
    // exactly on it counts as above, so one such edge always exists when the entry edge is one).
    int ex = -1, ey = -1;
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      const bool entry =
          (c[i] == entry_a && c[j] == entry_b) || (c[i] == entry_b && c[j] == entry_a);
      if (!entry && (val[i] >= level) != (val[j] >= level)) {
        ex = i;
        ey = j;
      }
    }
    if (ex < 0) {
      ++t.failures;
      break;
    }
    const double s = (level - val[ex]) / (val[ey] - val[ex]);
    const Vec3 px = mesh.point(mesh.vertex_handle(c[ex])),
               py = mesh.point(mesh.vertex_handle(c[ey]));
    const double value = u[c[ex]] + s * (u[c[ey]] - u[c[ex]]);
    if (value <= stop_below && !t.points.empty()) {
      // Backwards: end exactly where the curve comes down to stop_below.
      const Vec3 q = t.points.back().position, p = px + s * (py - px);
      const double vq = t.bdm.back();
      const double k = vq > value ? (vq - stop_below) / (vq - value) : 1.0;
      push(f, q + k * (p - q), stop_below);
      t.reached_stop = true;
      break;
    }
    push(f, px + s * (py - px), value);
    if (value >= stop_above) {
      t.reached_stop = true;
      break;
    }
    const auto h = mesh.find_halfedge(mesh.vertex_handle(c[ex]), mesh.vertex_handle(c[ey]));
    const auto g = mesh.face_handle(mesh.opposite_halfedge_handle(h));
    if (!g.is_valid()) break;  // the boundary: the field gives no further turn
    std::array<int, 3> cg{};
    std::array<double, 3> vg{};
    level_at(mesh, u, w, pitch, g, cg, vg);
    if (cg[0] == w.peak || cg[1] == w.peak || cg[2] == w.peak) {
      t.reached_stop = true;
      break;
    }
    int gx = 0, gy = 0;
    for (int i = 0; i < 3; ++i) {
      if (cg[i] == c[ex]) gx = i;
      if (cg[i] == c[ey]) gy = i;
    }
    const double next = vg[gx] + s * (vg[gy] - vg[gx]);
    // Crossing the seam changes the level by a pitch: a turn ends there.
    if (std::abs(next - level) > 0.5 * pitch)
      t.seam_crossings.push_back(static_cast<int>(t.points.size() - 1));
    level = next;
    entry_a = c[ex];
    entry_b = c[ey];
    f = g;
    c = cg;
    val = vg;
  }
  return t;
}

SpiralResult winding_spiral(const Mesh& mesh, const std::vector<double>& u, const SpiralOptions& o,
                            const WindingFieldOptions& fo) {
  if (!(o.pitch_mm > 0)) throw InputError("pitch " + short_number(o.pitch_mm) + " mm: must be > 0");
  const double W = o.pitch_mm;
  WindingFieldOptions field_options = fo;
  if (!field_options.plateau_mm) field_options.plateau_mm = 0.25 * W;
  const WindingField field = winding_field(mesh, u, field_options);
  return winding_spiral(mesh, u, field, o);
}

SpiralResult winding_spiral(const Mesh& mesh, const std::vector<double>& u,
                            const WindingField& field, const SpiralOptions& o) {
  if (!(o.pitch_mm > 0)) throw InputError("pitch " + short_number(o.pitch_mm) + " mm: must be > 0");
  const double W = o.pitch_mm;
  const double m = o.margin();

  SpiralResult r;
  const double peak = *std::max_element(u.begin(), u.end());
  r.end = SpiralEnd::kNoContour;
  r.end_value_mm = m;
  const auto inlet = peak > m ? seam_point(mesh, u, field, W, false, m) : std::nullopt;
  if (!inlet) {
    r.area_inside_mm2 = area_above(mesh, u, m);
    return r;
  }
  LevelTrace t = trace_level(mesh, u, field, W, *inlet, true, peak - 0.05 * W, -1.0);
  r.points = std::move(t.points);
  r.bdm = std::move(t.bdm);
  r.drag_failures = t.failures;
  r.turn_start.push_back(0);
  for (int i : t.seam_crossings) r.turn_start.push_back(i);
  r.end = SpiralEnd::kPeak;
  if (!o.finish_at_peak && r.turn_start.size() > 1) {
    // End on the last seam crossing, as the paper's spiral ends on its innermost contour.
    const size_t last = r.turn_start.back();
    r.points.resize(last + 1);
    r.bdm.resize(last + 1);
    r.turn_start.pop_back();
    r.end = SpiralEnd::kInnermostContour;
  }

  // A turn tighter than the minimum radius is kept up to where its radius (over ±30°) first falls
  // below the limit, and the spiral ends there.
  r.min_turn_radius_mm = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < r.turn_start.size(); ++k) {
    const size_t from = r.turn_start[k];
    const size_t to = k + 1 < r.turn_start.size() ? r.turn_start[k + 1] + 1 : r.points.size();
    const double radius = min_circle_radius(r.points, from, to);
    if (o.bend_radius_mm > 0 && radius < o.bend_radius_mm) {
      const size_t q = std::max<size_t>(1, (to - from) / 12);
      const size_t tight = first_tighter_than(r.points, from, to, q, o.bend_radius_mm);
      const size_t keep = tight > from + q ? tight : from + 1;
      r.points.resize(keep);
      r.bdm.resize(keep);
      r.turn_start.resize(keep > from + 1 ? k + 1 : k);
      if (keep > from + 1)
        r.min_turn_radius_mm =
            std::min(r.min_turn_radius_mm, min_circle_radius(r.points, from, keep));
      r.end = SpiralEnd::kMinRadius;
      break;
    }
    if (std::isfinite(radius)) r.min_turn_radius_mm = std::min(r.min_turn_radius_mm, radius);
  }
  if (!std::isfinite(r.min_turn_radius_mm)) r.min_turn_radius_mm = 0;
  if (r.turn_start.empty()) {
    r.points.clear();
    r.bdm.clear();
  }
  for (size_t i = 1; i < r.points.size(); ++i)
    r.length_mm += (r.points[i].position - r.points[i - 1].position).norm();
  r.end_value_mm = r.bdm.empty() ? m : r.bdm.back();
  r.area_inside_mm2 = area_above(mesh, u, r.end_value_mm);
  return r;
}

}  // namespace spiralcool
