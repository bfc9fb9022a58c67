#include "core/surface/spiral.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/errors.h"
#include "core/format.h"
#include "core/surface/contours.h"

namespace spiralcool {

Vec3 barycentric_in_face(const Mesh& mesh, OpenMesh::FaceHandle f, const Vec3& p) {
  const auto c = face_points(mesh, f);
  // Ericson, Real-Time Collision Detection §3.4, then clamped onto the triangle.
  const Vec3 v0 = c[1] - c[0], v1 = c[2] - c[0], v2 = p - c[0];
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1);
  const double d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double den = d00 * d11 - d01 * d01;
  if (!(den > 0)) return Vec3(1, 0, 0);
  double b1 = (d11 * d20 - d01 * d21) / den, b2 = (d00 * d21 - d01 * d20) / den;
  Vec3 b(1.0 - b1 - b2, b1, b2);
  b = b.cwiseMax(0.0);
  return b / b.sum();
}

namespace {

constexpr double kOnEdge = 1e-12;  // barycentric coordinate below which a point is on an edge
/// A ghost within this share of the plane's scale of a corner is taken to pass through it.
constexpr double kGhostEps = 1e-12;
/// Without a dragger, a point is dragged towards one this far (mm) up the face's gradient.
constexpr double kGradientReachMm = 1e6;
/// A drag that has not reached its target after this many faces has lost its way.
constexpr int kMaxDragSteps = 4096;
/// The radius gauge's circle runs through points this share of a turn apart either side
/// (≈ 30°): wide enough that the BDM's ripples (a few hundredths of a mm) do not pass for
/// curvature.
constexpr size_t kTurnShareDivisor = 12;
/// The last, partial turn ends this many pitches below the peak value.
constexpr double kPeakStopPitches = 0.05;

/// Flattened face data and the dragging of §3.2.
class Surface {
 public:
  Surface(const Mesh& mesh, const std::vector<double>& bdm, const std::vector<char>* mask)
      : mesh_(mesh), bdm_(bdm), mask_(mask) {
    const int nf = static_cast<int>(mesh.n_faces());
    corners_.resize(nf);
    across_.assign(nf, {-1, -1, -1});
    for (auto f : mesh.faces()) {
      int i = 0;
      for (auto v : mesh.fv_range(f)) corners_[f.idx()][i++] = v.idx();
    }
    for (auto f : mesh.faces()) {
      if (mask && !(*mask)[f.idx()]) continue;
      for (auto h : mesh.fh_range(f)) {
        const int a = mesh.from_vertex_handle(h).idx();
        const int i = local(f.idx(), a);
        auto g = mesh.face_handle(mesh.opposite_halfedge_handle(h));
        if (g.is_valid() && (!mask || (*mask)[g.idx()])) across_[f.idx()][i] = g.idx();
      }
    }
  }

  const Vec3& point(int v) const { return mesh_.point(mesh_.vertex_handle(v)); }
  int local(int f, int v) const {
    const auto& c = corners_[f];
    return c[0] == v ? 0 : (c[1] == v ? 1 : 2);
  }
  double value(int f, const Vec3& b) const {
    const auto& c = corners_[f];
    return b[0] * bdm_[c[0]] + b[1] * bdm_[c[1]] + b[2] * bdm_[c[2]];
  }
  double value(const SurfacePoint& p) const { return value(p.face, p.barycentric); }

  struct Ghost {
    bool found = false;
    int edge = -1;  // local edge (edge, edge + 1)
    double lambda = 0;
    Vec3 position = Vec3::Zero();
    double score = 0;
  };

  /// Intersection of face f's edges with the plane through p spanned by the direction to the
  /// dragger and the face normal, on the dragger's side (the ghost of §3.2).
  Ghost ghost(int f, const Vec3& p, const Vec3& dragger) const {
    const auto& c = corners_[f];
    const Vec3 a = point(c[0]), b = point(c[1]), d = point(c[2]);
    const Vec3 n = (b - a).cross(d - a);
    const Vec3 dir = dragger - p;
    const Vec3 m = dir.cross(n);
    Ghost best;
    const double eps = kGhostEps * dir.norm() * std::sqrt(n.norm());
    if (m.squaredNorm() == 0.0) return best;
    const Vec3 P[3] = {a, b, d};
    for (int i = 0; i < 3; ++i) {
      const Vec3& u = P[i];
      const Vec3& w = P[(i + 1) % 3];
      const double su = m.dot(u - p), sw = m.dot(w - p);
      if ((su > 0 && sw > 0) || (su < 0 && sw < 0) || su == sw) continue;
      const double lambda = std::clamp(su / (su - sw), 0.0, 1.0);
      const Vec3 q = u + lambda * (w - u);
      const double score = (q - p).dot(dir);
      if (score > eps && score > best.score) {
        best.found = true;
        best.edge = i;
        best.lambda = lambda;
        best.position = q;
        best.score = score;
      }
    }
    return best;
  }

  /// Faces that hold point p of face f besides f itself: the neighbour across the edge it lies on,
  /// or the whole fan of the corner it sits at.
  std::vector<int> faces_sharing(const SurfacePoint& p) const {
    std::vector<int> out;
    const auto& b = p.barycentric;
    for (int i = 0; i < 3; ++i) {
      if (b[i] >= 1.0 - kOnEdge) {
        for (auto f : mesh_.vf_range(mesh_.vertex_handle(corners_[p.face][i])))
          if (f.idx() != p.face && inside(f.idx())) out.push_back(f.idx());
        return out;
      }
    }
    for (int i = 0; i < 3; ++i)
      if (b[i] <= kOnEdge) {
        const int g = across_[p.face][(i + 1) % 3];
        if (g >= 0) out.push_back(g);
      }
    return out;
  }

  bool inside(int f) const { return !mask_ || (*mask_)[f]; }

  /// Drags p across the surface towards `dragger` until the BDM reaches `target` (Eq. 6–8).
  /// Returns false when the walk leaves the surface or runs out of steps; p is then the last
  /// position reached.
  bool drag(SurfacePoint& p, const Vec3& dragger, double target) const {
    return walk(p, &dragger, target);
  }

  /// Steepest ascent of the BDM from p until it reaches `target`: the fallback where the straight
  /// way to the dragger runs into the boundary (a cut, a concave edge). Inside an ω-simple region
  /// the BDM rises towards its peak along this path, and the boundary (BDM 0) is never met.
  bool ascend(SurfacePoint& p, double target) const { return walk(p, nullptr, target); }

  /// Gradient of the BDM in face f (constant: the map is linear there), in the face's plane.
  Vec3 gradient(int f) const {
    const auto& c = corners_[f];
    const Vec3 a = point(c[0]), b = point(c[1]), d = point(c[2]);
    const Vec3 n2 = (b - a).cross(d - a);  // twice the area times the unit normal
    const double area2 = n2.squaredNorm();
    if (area2 <= 0) return Vec3::Zero();
    // ∇φ_i = n × e_i / (2A), e_i the edge opposite corner i, counter-clockwise.
    return (bdm_[c[0]] * n2.cross(d - b) + bdm_[c[1]] * n2.cross(a - d) +
            bdm_[c[2]] * n2.cross(b - a)) /
           area2;
  }

 private:
  /// Moves p face by face along the plane towards `dragger` (or, without one, up the gradient of
  /// each face) until its BDM reaches `target` (Eq. 6–8). Returns false when the walk leaves the
  /// surface or runs out of steps; p is then the last position reached.
  bool walk(SurfacePoint& p, const Vec3* dragger_or_null, double target) const {
    int previous = -1;
    const double reach = kGradientReachMm;
    for (int step = 0; step < kMaxDragSteps; ++step) {
      const double vp = value(p);
      if (vp >= target) return true;
      const Vec3 dragger = dragger_or_null
                               ? *dragger_or_null
                               : Vec3(p.position + reach * gradient(p.face).normalized());
      if (!dragger_or_null && gradient(p.face).squaredNorm() == 0) return false;
      Ghost g = ghost(p.face, p.position, dragger);
      if (!g.found) {
        // The way to the dragger leaves this face through the edge or corner p lies on: go on in
        // the face sharing p where the plane leads furthest.
        int best_face = -1;
        Ghost best;
        for (int f : faces_sharing(p)) {
          if (f == previous) continue;
          const Vec3 towards = dragger_or_null
                                   ? *dragger_or_null
                                   : Vec3(p.position + reach * gradient(f).normalized());
          Ghost h = ghost(f, p.position, towards);
          if (h.found && h.score > best.score) {
            best = h;
            best_face = f;
          }
        }
        if (best_face < 0) return false;
        previous = p.face;
        p.face = best_face;
        p.barycentric = barycentric_in_face(mesh_, mesh_.face_handle(best_face), p.position);
        g = best;
      }
      const auto& c = corners_[p.face];
      Vec3 bg = Vec3::Zero();
      bg[g.edge] = 1.0 - g.lambda;
      bg[(g.edge + 1) % 3] = g.lambda;
      const double vg = value(p.face, bg);
      if (vg > vp) {
        const double t = (target - vp) / (vg - vp);  // Eq. 8
        if (t <= 1.0) {
          p.barycentric = (1.0 - t) * p.barycentric + t * bg;  // Eq. 6
          p.position = (1.0 - t) * p.position + t * g.position;
          return true;
        }
      }
      // Not in this face: step onto the ghost's edge and into the face beyond it.
      const int next = across_[p.face][g.edge];
      p.barycentric = bg;
      p.position = g.position;
      if (next < 0) return false;
      const int va = c[g.edge], vb = c[(g.edge + 1) % 3];
      Vec3 bn = Vec3::Zero();
      bn[local(next, va)] = 1.0 - g.lambda;
      bn[local(next, vb)] = g.lambda;
      previous = p.face;
      p.face = next;
      p.barycentric = bn;
    }
    return false;
  }

 private:
  const Mesh& mesh_;
  const std::vector<double>& bdm_;
  const std::vector<char>* mask_;
  std::vector<std::array<int, 3>> corners_;
  std::vector<std::array<int, 3>> across_;  // face beyond local edge (i, i+1), or -1
};

/// A closed contour with cumulative arc length, for uniform sampling.
struct Loop {
  const ContourLoop* loop = nullptr;
  std::vector<double> s;  // arc length at each point; s.back() = total length
  double length() const { return s.back(); }
};

Loop make_loop(const ContourLoop& c) {
  Loop l;
  l.loop = &c;
  const auto& p = c.points;
  l.s.resize(p.size() + 1, 0.0);
  for (size_t i = 0; i < p.size(); ++i)
    l.s[i + 1] = l.s[i] + (p[(i + 1) % p.size()].position - p[i].position).norm();
  return l;
}

/// The point at arc length u (taken modulo the length) as a surface point.
SurfacePoint sample(const Mesh& mesh, const Loop& l, double u) {
  const double len = l.length();
  u = std::fmod(u, len);
  if (u < 0) u += len;
  const auto& p = l.loop->points;
  size_t i = std::upper_bound(l.s.begin(), l.s.end(), u) - l.s.begin();
  i = std::min(std::max<size_t>(i, 1), p.size()) - 1;
  const double seg = l.s[i + 1] - l.s[i];
  const double t = seg > 0 ? (u - l.s[i]) / seg : 0.0;
  SurfacePoint sp;
  sp.position = (1.0 - t) * p[i].position + t * p[(i + 1) % p.size()].position;
  sp.face = p[i].face;  // the segment from point i to point i+1 lies in this face
  sp.barycentric = barycentric_in_face(mesh, mesh.face_handle(sp.face), sp.position);
  return sp;
}

/// Arc length of the point of the loop closest to q.
double closest_arc_length(const Loop& l, const Vec3& q) {
  const auto& p = l.loop->points;
  double best = std::numeric_limits<double>::infinity(), best_u = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec3& a = p[i].position;
    const Vec3& b = p[(i + 1) % p.size()].position;
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (a + t * ab - q).squaredNorm();
    if (d < best) {
      best = d;
      best_u = l.s[i] + t * (l.s[i + 1] - l.s[i]);
    }
  }
  return best_u;
}

/// The turn fraction along a contour: a non-decreasing map from arc length measured from the
/// turn's start (0 … length) to the fraction of the turn (0 … 1), as knots with linear pieces.
struct TurnParam {
  std::vector<double> u, phi;
  double at(double x) const {
    const size_t k = std::upper_bound(u.begin(), u.end(), x) - u.begin();
    if (k == 0) return phi.front();
    if (k >= u.size()) return phi.back();
    const double du = u[k] - u[k - 1];
    return du > 0 ? phi[k - 1] + (phi[k] - phi[k - 1]) * (x - u[k - 1]) / du : phi[k];
  }
  double arc_of(double f) const {  // the first arc length with fraction f
    const size_t k = std::lower_bound(phi.begin(), phi.end(), f) - phi.begin();
    if (k == 0) return u.front();
    if (k >= phi.size()) return u.back();
    const double dp = phi[k] - phi[k - 1];
    return dp > 0 ? u[k - 1] + (u[k] - u[k - 1]) * (f - phi[k - 1]) / dp : u[k - 1];
  }
};

TurnParam arc_length_param(const Loop& l) {
  return {{0.0, l.length()}, {0.0, 1.0}};
}

/// The fractions of the inner contour `inner` (start at arc length u_in) carried over from the
/// outer contour `outer` (start u_out, fractions `param`) by closest points: a point of the inner
/// contour takes the fraction of the outer point across from it, so neighbouring turns stay a pitch
/// apart where the contours are parallel, whatever their shapes (§3.1's arc-length samples only do
/// so on contours that are scaled copies of each other).
TurnParam carried_param(const Loop& outer, double u_out, const TurnParam& param, const Loop& inner,
                        double u_in) {
  const auto& q = inner.loop->points;
  const double L_in = inner.length(), L_out = outer.length();
  std::vector<std::pair<double, double>> knots;
  knots.reserve(q.size() + 2);
  for (size_t k = 0; k < q.size(); ++k) {
    double rel = std::fmod(inner.s[k] - u_in, L_in);
    if (rel < 0) rel += L_in;
    double v = std::fmod(closest_arc_length(outer, q[k].position) - u_out, L_out);
    if (v < 0) v += L_out;
    double f = param.at(v);
    // Fractions near the start seam belong to the end of the turn on the far side, and back.
    if (rel > 0.5 * L_in && f < 0.25) f += 1.0;
    if (rel < 0.5 * L_in && f > 0.75) f -= 1.0;
    knots.emplace_back(rel, std::clamp(f, 0.0, 1.0));
  }
  std::sort(knots.begin(), knots.end());
  TurnParam t;
  t.u.push_back(0.0);
  t.phi.push_back(0.0);
  for (const auto& [rel, f] : knots) {
    t.u.push_back(rel);
    t.phi.push_back(std::max(t.phi.back(), f));
  }
  t.u.push_back(L_in);
  t.phi.push_back(1.0);
  return t;
}

/// The contour levels C_i = m + i·W that exist, each a single closed loop (extra loops round BDM
/// ripples dropped). \throw DesignError for a level with real branches or one that is not closed.
std::vector<ContourLevel> spiral_levels(const Mesh& mesh, const std::vector<double>& bdm,
                                        const SpiralOptions& o) {
  const double W = o.pitch_mm;
  const double m = o.margin();
  std::vector<ContourLevel> levels;
  for (int i = 0;; ++i) {
    ContourLevel level = contour(mesh, bdm, m + i * W, o.face_mask);
    if (level.loops.empty()) break;
    if (level.loops.size() > 1) {
      // Extra loops around islands that rise less than min_island_height above the level are
      // ripples of the discrete map (see OmegaSimpleOptions): keep the longest loop. Islands that
      // rise higher are real branches, which only a decomposition can give their own spirals.
      const double height = o.min_island_height();
      const int real = superlevel_pieces(mesh, bdm, level.value, o.face_mask)
                           .count_at_least(level.value, height);
      if (real > 1 && (o.end_at_branch || o.end_at_open_level)) {
        bool open = false;
        for (const ContourLoop& l : level.loops) open = open || !l.closed;
        if (o.end_at_branch || open) break;
      }
      if (real > 1)
        throw DesignError("the contour at boundary distance " + short_number(level.value) +
                          " mm (level " + std::to_string(i) + ") has " + std::to_string(real) +
                          " loops; a single spiral needs one loop per level");
      auto longest = std::max_element(
          level.loops.begin(), level.loops.end(),
          [](const ContourLoop& a, const ContourLoop& b) { return a.length() < b.length(); });
      ContourLoop keep = std::move(*longest);
      level.loops.clear();
      level.loops.push_back(std::move(keep));
    }
    if (!level.loops[0].closed && o.end_at_open_level) break;
    if (!level.loops[0].closed)
      throw DesignError("the contour at boundary distance " + short_number(level.value) +
                        " mm reaches the boundary; the boundary-distance field is not a BDM");
    levels.push_back(std::move(level));
  }
  return levels;
}

/// Arc length along C_0 of the inlet s0: nearest options.start_near, else the contour point of
/// largest x (then y, then z); a Fermat spiral's second arm starts half a contour past the first.
double inlet_position(const ContourLevel& c0, const Loop& loop, const SpiralOptions& o) {
  double u0 = 0;
  const auto& pts = c0.loops[0].points;
  if (o.start_near) {
    u0 = closest_arc_length(loop, *o.start_near);
  } else {
    size_t best = 0;
    for (size_t i = 1; i < pts.size(); ++i) {
      const Vec3 &a = pts[i].position, &b = pts[best].position;
      if (a.x() > b.x() || (a.x() == b.x() && (a.y() > b.y() || (a.y() == b.y() && a.z() > b.z()))))
        best = i;
    }
    u0 = loop.s[best];
  }
  if (o.opposite_of && !o.opposite_of->empty())
    u0 = closest_arc_length(loop, (*o.opposite_of)[0]) + 0.5 * loop.length();
  return u0;
}

/// The vertex of highest BDM among the faces allowed (the lowest index among equals).
int peak_vertex(const Mesh& mesh, const std::vector<double>& bdm,
                const std::vector<char>* face_mask) {
  int peak = -1;
  for (auto f : mesh.faces()) {
    if (face_mask && !(*face_mask)[f.idx()]) continue;
    for (auto v : mesh.fv_range(f))
      if (peak < 0 || bdm[v.idx()] > bdm[peak] || (bdm[v.idx()] == bdm[peak] && v.idx() < peak))
        peak = v.idx();
  }
  return peak;
}

}  // namespace

std::vector<Vec3> positions(const std::vector<SurfacePoint>& points) {
  std::vector<Vec3> p;
  p.reserve(points.size());
  for (const auto& q : points) p.push_back(q.position);
  return p;
}

double min_circle_radius(const std::vector<SurfacePoint>& pts, size_t from, size_t to) {
  const size_t n = to - from;
  const size_t q = std::max<size_t>(1, n / kTurnShareDivisor);
  double r_min = std::numeric_limits<double>::infinity();
  for (size_t j = from + q; j + q < to; ++j) {
    r_min =
        std::min(r_min, circumradius(pts[j - q].position, pts[j].position, pts[j + q].position));
  }
  return r_min;
}

size_t first_tighter_than(const std::vector<SurfacePoint>& pts, size_t from, size_t to, size_t q,
                          double bend_radius_mm) {
  for (size_t j = from + q; j + q < to; ++j)
    if (min_circle_radius(pts, j - q, j + q + 1) < bend_radius_mm) return j;
  return to;
}

SpiralResult spiral(const Mesh& mesh, const std::vector<double>& bdm, const SpiralOptions& o) {
  if (!(o.pitch_mm > 0)) throw InputError("pitch " + short_number(o.pitch_mm) + " mm: must be > 0");
  if (bdm.size() != mesh.n_vertices())
    throw InputError("spiral: the BDM has " + std::to_string(bdm.size()) + " values for " +
                     std::to_string(mesh.n_vertices()) + " vertices");
  const double W = o.pitch_mm;
  const double m = o.margin();
  const double l_avg = average_edge_length(mesh);

  const std::vector<ContourLevel> levels = spiral_levels(mesh, bdm, o);

  SpiralResult r;
  r.min_turn_radius_mm = std::numeric_limits<double>::infinity();
  if (levels.empty()) {
    r.end = SpiralEnd::kNoContour;
    r.area_inside_mm2 = area_above(mesh, bdm, m, o.face_mask);
    r.end_value_mm = m;
    r.min_turn_radius_mm = 0;
    return r;
  }
  std::vector<Loop> loops;
  for (const auto& level : levels) loops.push_back(make_loop(level.loops[0]));

  Surface surface(mesh, bdm, o.face_mask);
  double u0 = inlet_position(levels[0], loops[0], o);  // s0: the inlet on C_0

  r.end = SpiralEnd::kInnermostContour;
  TurnParam param = arc_length_param(loops[0]);  // fractions of the current turn's contour
  for (size_t i = 0; i + 1 < loops.size(); ++i) {
    const Loop& ci = loops[i];
    const Loop& cn = loops[i + 1];
    const SurfacePoint s0 = sample(mesh, ci, u0);
    const double u0r = o.opposite_of && o.opposite_of->size() > i + 1
                           ? closest_arc_length(cn, (*o.opposite_of)[i + 1]) + 0.5 * cn.length()
                           : closest_arc_length(cn, s0.position);
    const TurnParam next =
        o.align_turns ? carried_param(ci, u0, param, cn, u0r) : arc_length_param(cn);
    const int n = std::max(o.min_samples_per_turn,
                           static_cast<int>(std::ceil(ci.length() / std::max(l_avg, 1e-300))));
    const size_t first = r.points.size();
    for (int j = 0; j < n; ++j) {
      // Sample j of C_i (uniform in arc length) at turn fraction f is dragged towards the point of
      // C_(i+1) with the same fraction, until its BDM is m + (i + f)·W.
      const double u = ci.length() * j / n;
      const double f = j == 0 ? 0.0 : param.at(u);
      SurfacePoint p = j == 0 ? s0 : sample(mesh, ci, u0 + u);
      const SurfacePoint dragger = sample(mesh, cn, u0r + next.arc_of(f));
      const double target = m + (i + f) * W;
      if (!surface.drag(p, dragger.position, target)) {
        // The straight way to the dragger ran into the boundary: climb the map instead, from the
        // sample's own place.
        p = j == 0 ? s0 : sample(mesh, ci, u0 + u);
        if (!surface.ascend(p, target)) ++r.drag_failures;
      }
      r.points.push_back(p);
      r.bdm.push_back(j == 0 ? levels[i].value : surface.value(p));
    }
    const double radius = min_circle_radius(r.points, first, r.points.size());
    if (o.bend_radius_mm > 0 && radius < o.bend_radius_mm) {
      // Too tight to bend: keep the turn up to where its radius (over ±30°) first falls below the
      // limit, and end there.
      const size_t q = std::max<size_t>(1, (r.points.size() - first) / kTurnShareDivisor);
      const size_t tight =
          first_tighter_than(r.points, first, r.points.size(), q, o.bend_radius_mm);
      const size_t keep = tight > first + q ? tight : first + 1;
      r.points.resize(keep);
      r.bdm.resize(keep);
      r.end = SpiralEnd::kMinRadius;
      if (keep > first + 1) {
        r.turn_start.push_back(static_cast<int>(first));
        r.min_turn_radius_mm =
            std::min(r.min_turn_radius_mm, min_circle_radius(r.points, first, keep));
      }
      r.end_value_mm = r.bdm.back();
      break;
    }
    r.turn_start.push_back(static_cast<int>(first));
    r.min_turn_radius_mm = std::min(r.min_turn_radius_mm, radius);
    u0 = u0r;
    param = next;
    if (i + 2 == loops.size()) {
      // The last contour: the spiral ends on it, where the next turn would have started.
      r.points.push_back(sample(mesh, cn, u0r));
      r.bdm.push_back(levels[i + 1].value);
      r.end_value_mm = levels[i + 1].value;
    }
  }
  // The peak of the map: where a last, partial turn heads once the contours run out.
  const int peak = peak_vertex(mesh, bdm, o.face_mask);
  const double stop = kPeakStopPitches * W;
  const Vec3 peak_point = mesh.point(mesh.vertex_handle(peak));
  const Loop& last = loops.back();
  const double last_value = levels.back().value;
  const int n_last = std::max(o.min_samples_per_turn,
                              static_cast<int>(std::ceil(last.length() / std::max(l_avg, 1e-300))));

  if (loops.size() == 1) {
    // Only C_0 exists: no full turn fits. The axis follows C_0 once round, stopping W short of its
    // start so that inlet and outlet stay a pitch apart; a loop shorter than 2·W holds no channel.
    if (last.length() > 2.0 * W) {
      r.ring = true;
      r.turn_start.push_back(0);
      const int n = static_cast<int>(std::ceil(n_last * (last.length() - W) / last.length()));
      for (int j = 0; j <= n; ++j) {
        r.points.push_back(sample(mesh, last, u0 + (last.length() - W) * j / n));
        r.bdm.push_back(last_value);
      }
      r.min_turn_radius_mm = min_circle_radius(r.points, 0, r.points.size());
      r.end_value_mm = last_value;
      if (o.bend_radius_mm > 0 && r.min_turn_radius_mm < o.bend_radius_mm) {
        r = SpiralResult();
        r.end = SpiralEnd::kMinRadius;
      }
    } else {
      r.end = SpiralEnd::kNoContour;
    }
    if (r.points.empty()) r.end_value_mm = m;
  } else if (o.finish_at_peak && r.end == SpiralEnd::kInnermostContour &&
             bdm[peak] - last_value > stop) {
    // A last, partial turn from the innermost contour towards the peak, at the same pitch, so the
    // middle of the region is covered too: sample j of the innermost contour is dragged towards the
    // peak until its BDM reaches that contour's value + (j/n)·W, and the turn ends below the peak,
    // where a drag fails, or before its radius falls below min_radius.
    const size_t first = r.points.size() - 1;  // the spiral's end point is the turn's sample 0
    for (int j = 1; j < n_last; ++j) {
      const double u = last.length() * j / n_last;
      const double target = last_value + param.at(u) * W;
      if (target > bdm[peak] - stop) break;
      SurfacePoint p = sample(mesh, last, u0 + u);
      if (!surface.drag(p, peak_point, target)) break;
      r.points.push_back(p);
      r.bdm.push_back(surface.value(p));
    }
    const size_t q = std::max<size_t>(1, n_last / kTurnShareDivisor);
    const size_t built = r.points.size();
    const size_t keep = o.bend_radius_mm > 0
                            ? first_tighter_than(r.points, first, built, q, o.bend_radius_mm)
                            : built;
    r.points.resize(keep);
    r.bdm.resize(keep);
    if (keep > first + 1) {
      r.turn_start.push_back(static_cast<int>(first));
      const double radius = min_circle_radius(r.points, first, keep);
      if (std::isfinite(radius)) r.min_turn_radius_mm = std::min(r.min_turn_radius_mm, radius);
      r.end = keep < built ? SpiralEnd::kMinRadius : SpiralEnd::kPeak;
      r.end_value_mm = r.bdm.back();
    }
  }
  if (!std::isfinite(r.min_turn_radius_mm)) r.min_turn_radius_mm = 0;
  for (size_t i = 1; i < r.points.size(); ++i)
    r.length_mm += (r.points[i].position - r.points[i - 1].position).norm();
  r.area_inside_mm2 = area_above(mesh, bdm, r.end_value_mm, o.face_mask);
  return r;
}

}  // namespace spiralcool
