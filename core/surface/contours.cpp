#include "core/surface/contours.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/errors.h"
#include "core/format.h"

namespace spiralcool {

double ContourLoop::length() const {
  double len = 0;
  for (size_t i = 1; i < points.size(); ++i)
    len += (points[i].position - points[i - 1].position).norm();
  if (closed && points.size() > 1) len += (points.front().position - points.back().position).norm();
  return len;
}

namespace {

/// Walks the level set edge by edge. A crossed face has exactly one half-edge going from below to
/// above (the contour leaves the face there, keeping the higher side on its left) and one going
/// from above to below (where it enters).
class Tracer {
 public:
  Tracer(const Mesh& mesh, const std::vector<double>& field, double value,
         const std::vector<char>* mask)
      : mesh_(mesh), field_(field), value_(value), mask_(mask) {}

  bool above(OpenMesh::VertexHandle v) const { return field_[v.idx()] >= value_; }
  bool inside(OpenMesh::FaceHandle f) const {
    return f.is_valid() && (!mask_ || (*mask_)[f.idx()]);
  }
  bool crossed(OpenMesh::EdgeHandle e) const {
    auto h = mesh_.halfedge_handle(e, 0);
    if (above(mesh_.from_vertex_handle(h)) == above(mesh_.to_vertex_handle(h))) return false;
    return inside(mesh_.face_handle(h)) ||
           inside(mesh_.face_handle(mesh_.opposite_halfedge_handle(h)));
  }
  /// The half-edge of face(h_in) through which the contour leaves, given the one it entered by.
  OpenMesh::HalfedgeHandle exit_of(OpenMesh::HalfedgeHandle h_in) const {
    auto h = mesh_.next_halfedge_handle(h_in);
    if (!above(mesh_.from_vertex_handle(h)) && above(mesh_.to_vertex_handle(h))) return h;
    return mesh_.next_halfedge_handle(h);
  }
  /// The half-edge of face(h_out) through which the contour entered, given the one it leaves by.
  OpenMesh::HalfedgeHandle entry_of(OpenMesh::HalfedgeHandle h_out) const {
    auto h = mesh_.prev_halfedge_handle(h_out);
    if (above(mesh_.from_vertex_handle(h)) && !above(mesh_.to_vertex_handle(h))) return h;
    return mesh_.prev_halfedge_handle(h);
  }
  ContourPoint point_on(OpenMesh::HalfedgeHandle h, OpenMesh::FaceHandle next_face) const {
    auto e = mesh_.edge_handle(h);
    auto h0 = mesh_.halfedge_handle(e, 0);
    auto a = mesh_.from_vertex_handle(h0), b = mesh_.to_vertex_handle(h0);
    const double da = field_[a.idx()], db = field_[b.idx()];
    ContourPoint p;
    p.edge = e.idx();
    p.t = std::clamp((value_ - da) / (db - da), 0.0, 1.0);
    // Exact vertex positions when the level passes through a vertex, so duplicates compare equal.
    if (p.t == 0.0)
      p.position = mesh_.point(a);
    else if (p.t == 1.0)
      p.position = mesh_.point(b);
    else
      p.position = (1.0 - p.t) * mesh_.point(a) + p.t * mesh_.point(b);
    p.face = next_face.is_valid() ? next_face.idx() : -1;
    return p;
  }

  /// Traces the piece through crossed edge e, marking its edges in `visited`. With `points`
  /// non-null the points are collected, in order.
  bool trace(OpenMesh::EdgeHandle e, std::vector<char>& visited,
             std::vector<ContourPoint>* points) const {
    // An entry half-edge of e: from above to below, in a face inside the surface.
    auto h = mesh_.halfedge_handle(e, 0);
    if (!above(mesh_.from_vertex_handle(h))) h = mesh_.opposite_halfedge_handle(h);
    // Walk forwards; a closed loop comes back to h. An open piece runs into the boundary, and is
    // then walked again from its other end so that its points come out in order.
    auto cur = h;
    bool closed = false;
    for (;;) {
      auto f = mesh_.face_handle(cur);
      if (!inside(f)) break;
      auto next = mesh_.opposite_halfedge_handle(exit_of(cur));
      if (next == h) {
        closed = true;
        break;
      }
      cur = next;
    }
    auto start = h;
    if (!closed) {
      for (;;) {
        auto hf = mesh_.opposite_halfedge_handle(start);  // exit half-edge of the previous face
        if (!inside(mesh_.face_handle(hf))) break;
        start = entry_of(hf);
      }
    }
    cur = start;
    for (;;) {
      visited[mesh_.edge_handle(cur).idx()] = 1;
      auto f = mesh_.face_handle(cur);
      const bool in = inside(f);
      if (points) points->push_back(point_on(cur, in ? f : OpenMesh::FaceHandle()));
      if (!in) break;
      auto next = mesh_.opposite_halfedge_handle(exit_of(cur));
      if (next == start) break;
      cur = next;
    }
    return closed;
  }

 private:
  const Mesh& mesh_;
  const std::vector<double>& field_;
  double value_;
  const std::vector<char>* mask_;
};

void merge_coincident(ContourLoop& loop) {
  auto& p = loop.points;
  std::vector<ContourPoint> out;
  out.reserve(p.size());
  for (const auto& q : p) {
    if (!out.empty() && out.back().position == q.position)
      out.back() = q;  // keep the later one: its face leads on
    else
      out.push_back(q);
  }
  while (loop.closed && out.size() > 1 && out.back().position == out.front().position)
    out.pop_back();
  p.swap(out);
}

}  // namespace

ContourLevel contour(const Mesh& mesh, const std::vector<double>& field, double value,
                     const std::vector<char>* face_mask) {
  Tracer tracer(mesh, field, value, face_mask);
  ContourLevel level;
  level.value = value;
  std::vector<char> visited(mesh.n_edges(), 0);
  for (auto e : mesh.edges()) {
    if (visited[e.idx()] || !tracer.crossed(e)) continue;
    ContourLoop loop;
    loop.closed = tracer.trace(e, visited, &loop.points);
    merge_coincident(loop);
    level.loops.push_back(std::move(loop));
  }
  return level;
}

int contour_loop_count(const Mesh& mesh, const std::vector<double>& field, double value,
                       const std::vector<char>* face_mask) {
  Tracer tracer(mesh, field, value, face_mask);
  std::vector<char> visited(mesh.n_edges(), 0);
  int loops = 0;
  for (auto e : mesh.edges()) {
    if (visited[e.idx()] || !tracer.crossed(e)) continue;
    tracer.trace(e, visited, nullptr);
    ++loops;
  }
  return loops;
}

int SuperlevelPieces::count_at_least(double level, double height) const {
  int n = 0;
  for (double p : peak) n += p >= level + height;
  return n;
}

SuperlevelPieces superlevel_pieces(const Mesh& mesh, const std::vector<double>& field, double level,
                                   const std::vector<char>* face_mask) {
  SuperlevelPieces s;
  const int nv = static_cast<int>(mesh.n_vertices());
  s.piece.assign(nv, -1);
  // With a mask, only vertices of inside faces take part, joined by edges of inside faces.
  std::vector<char> member(nv, face_mask ? 0 : 1);
  if (face_mask)
    for (auto f : mesh.faces())
      if ((*face_mask)[f.idx()])
        for (auto v : mesh.fv_range(f)) member[v.idx()] = 1;
  auto edge_inside = [&](OpenMesh::HalfedgeHandle h) {
    if (!face_mask) return true;
    auto f = mesh.face_handle(h), g = mesh.face_handle(mesh.opposite_halfedge_handle(h));
    return (f.is_valid() && (*face_mask)[f.idx()]) || (g.is_valid() && (*face_mask)[g.idx()]);
  };
  std::vector<int> stack;
  for (int v0 = 0; v0 < nv; ++v0) {
    if (!member[v0] || !(field[v0] > level) || s.piece[v0] >= 0) continue;
    const int id = s.count();
    s.peak.push_back(field[v0]);
    s.piece[v0] = id;
    stack.assign(1, v0);
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      s.peak[id] = std::max(s.peak[id], field[u]);
      for (auto h : mesh.voh_range(mesh.vertex_handle(u))) {
        const int w = mesh.to_vertex_handle(h).idx();
        if (member[w] && field[w] > level && s.piece[w] < 0 && edge_inside(h)) {
          s.piece[w] = id;
          stack.push_back(w);
        }
      }
    }
  }
  return s;
}

OmegaSimpleResult omega_simple(const Mesh& mesh, const std::vector<double>& field, double omega,
                               const OmegaSimpleOptions& o) {
  if (!(omega > 0) || !std::isfinite(omega))
    throw InputError("omega_simple: level spacing " + short_number(omega) + " mm; must be > 0");
  double max_value = -std::numeric_limits<double>::infinity();
  for (auto f : mesh.faces()) {
    if (o.face_mask && !(*o.face_mask)[f.idx()]) continue;
    for (auto v : mesh.fv_range(f))
      if (std::isfinite(field[v.idx()])) max_value = std::max(max_value, field[v.idx()]);
  }
  OmegaSimpleResult r;
  // With an offset the first level is the offset itself (the spiral's outermost contour).
  for (int i = o.offset > 0 ? 0 : 1; o.offset + i * omega < max_value; ++i) {
    const double value = o.offset + i * omega;
    const int loops = o.min_height_mm > 0 ? superlevel_pieces(mesh, field, value, o.face_mask)
                                                .count_at_least(value, o.min_height_mm)
                                          : contour_loop_count(mesh, field, value, o.face_mask);
    ++r.levels_checked;
    if (loops > 1) {
      r.simple = false;
      r.first_split_level = i;
      r.first_split_value = value;
      r.loops_at_split = loops;
      break;
    }
  }
  return r;
}

double area_above(const Mesh& mesh, const std::vector<double>& field, double value,
                  const std::vector<char>* face_mask) {
  double area = 0;
  for (auto f : mesh.faces()) {
    if (face_mask && !(*face_mask)[f.idx()]) continue;
    const auto p = face_points(mesh, f);
    const double a = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    std::array<double, 3> d;
    int i = 0;
    for (auto v : mesh.fv_range(f)) d[i++] = field[v.idx()];
    std::sort(d.begin(), d.end());
    if (value <= d[0]) {
      area += a;
    } else if (value >= d[2]) {
      continue;
    } else if (value >= d[1]) {  // only the corner with d[2] sticks out: a similar triangle
      area += a * (d[2] - value) * (d[2] - value) / ((d[2] - d[0]) * (d[2] - d[1]));
    } else {  // only the corner with d[0] is cut off
      area += a * (1.0 - (value - d[0]) * (value - d[0]) / ((d[1] - d[0]) * (d[2] - d[0])));
    }
  }
  return area;
}

}  // namespace spiralcool
