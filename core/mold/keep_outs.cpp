#include "core/mold/keep_outs.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "core/errors.h"
#include "core/mesh/submesh.h"

namespace spiralcool {

double distance_to_keep_out(const KeepOut& z, const Vec3& p) {
  if (z.kind == KeepOut::Kind::kBox) {
    const Vec3 d = (z.lo - p).cwiseMax(p - z.hi).cwiseMax(0.0);
    return d.norm();
  }
  // The cylinder round the half-line is closed by a flat disk at `at` (where the pin meets the
  // part), not a ball: the zone does not reach past the part's face into the other half.
  const Vec3 u = z.direction.normalized();
  const double t = (p - z.at).dot(u);
  const double radial = std::max(0.0, (p - z.at - t * u).norm() - 0.5 * z.diameter_mm);
  const double behind = std::max(0.0, -t);
  return std::hypot(radial, behind);
}

bool keep_out_in_half(const KeepOut& z, const Vec3& draw, int side) {
  if (z.kind == KeepOut::Kind::kBox) return true;
  const double along = z.direction.dot(draw);
  return along == 0.0 || (along > 0) == (side > 0);
}

namespace {

/// The surface without the faces `hits` marks: hits(k, corners) says whether zone k takes the face
/// with these corners; faces and area removed are counted, and each zone's faces.
KeepOutCut cut_faces(const Mesh& surface, size_t zones,
                     const std::function<bool(size_t, const std::array<Vec3, 3>&)>& hits) {
  KeepOutCut r;
  r.faces_per_zone.assign(zones, 0);
  std::vector<int> keep;
  for (auto f : surface.faces()) {
    const auto c = face_points(surface, f);
    bool removed = false;
    for (size_t k = 0; k < zones; ++k)
      if (hits(k, c)) ++r.faces_per_zone[k], removed = true;
    if (removed) {
      ++r.removed_faces;
      r.removed_area_mm2 += 0.5 * (c[1] - c[0]).cross(c[2] - c[0]).norm();
    } else {
      keep.push_back(f.idx());
    }
  }
  Submesh sub = extract_submesh(surface, keep);
  r.mesh = std::move(sub.mesh);
  r.source_face = std::move(sub.parent_face);
  return r;
}

}  // namespace

KeepOutCut cut_keep_outs(const Mesh& surface, const std::vector<KeepOut>& zones,
                         double tube_radius_mm, const KeepOutLayout& layout) {
  for (const KeepOut& z : zones) {
    if (z.kind == KeepOut::Kind::kCylinder) {
      if (!(z.direction.norm() > 0)) throw InputError(z.name + ": direction must not be zero");
      if (!(z.diameter_mm > 0)) throw InputError(z.name + ": diameter must be > 0");
    } else if (!(z.lo.array() < z.hi.array()).all()) {
      throw InputError(z.name + ": each box minimum must be below its maximum");
    }
    if (!(z.clearance_mm >= 0)) throw InputError(z.name + ": clearance must not be negative");
  }
  return cut_faces(surface, zones.size(), [&](size_t k, const std::array<Vec3, 3>& c) {
    // Distance is 1-Lipschitz: a point of the face lies within its longest edge of a corner.
    const double size =
        std::max({(c[1] - c[0]).norm(), (c[2] - c[1]).norm(), (c[0] - c[2]).norm()});
    double reach = zones[k].clearance_mm + tube_radius_mm;
    if (zones[k].kind == KeepOut::Kind::kCylinder)
      reach =
          std::max(reach, layout.bend_radius_mm - layout.margin_mm - 0.5 * zones[k].diameter_mm);
    reach += size;
    bool hit = false;
    for (const Vec3& p : c) hit = hit || distance_to_keep_out(zones[k], p) < reach;
    return hit;
  });
}

KeepOutCut widen_small_holes(const Mesh& surface, const KeepOutLayout& layout) {
  const double reach = layout.bend_radius_mm - layout.margin_mm;
  // Every loop but the longest (the surface's outside) whose edge lies within reach of its centre.
  const BoundaryLoops loops = boundary_loops(surface);
  std::vector<Vec3> centres;
  const int outside = loops.longest();
  for (int i = 0; reach > 0 && i < static_cast<int>(loops.vertices.size()); ++i) {
    if (i == outside) continue;
    const std::vector<int>& loop = loops.vertices[i];
    Vec3 c = Vec3::Zero();
    for (int v : loop)
      c += surface.point(surface.vertex_handle(v)) / static_cast<double>(loop.size());
    double radius = 0;
    for (int v : loop)
      radius = std::max(radius, (surface.point(surface.vertex_handle(v)) - c).norm());
    if (radius < reach) centres.push_back(c);
  }
  return cut_faces(surface, centres.size(), [&](size_t k, const std::array<Vec3, 3>& c) {
    bool hit = false;
    for (const Vec3& p : c) hit = hit || (p - centres[k]).norm() < reach;
    return hit;
  });
}

}  // namespace spiralcool
