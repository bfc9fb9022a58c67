#include "core/mold/offset_surface.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/VolumeToMesh.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/format.h"
#include "core/geometry.h"
#include "core/mesh/closest_point.h"
#include "core/mesh/mesh_io.h"

namespace spiralcool {

namespace {

/// The extraction places each vertex at the mean of its voxel's edge crossings, which cuts the
/// offset's creases (up to half a voxel inside concave corners of the part). Each vertex is moved
/// along the line from its closest point on the part to exactly `distance` from it, in two
/// passes; a move that would turn one of its faces over is halved, and given up after three tries.
void project_to_offset(const Mesh& part, double distance, OffsetResult& r) {
  const ClosestPointQuery query(part);
  Mesh& m = r.mesh;
  std::vector<Vec3> normal0(m.n_faces());
  for (auto f : m.faces()) normal0[f.idx()] = face_normal(m, f);
  auto faces_ok = [&](OpenMesh::VertexHandle v) {
    for (auto f : m.vf_range(v))
      if (face_normal(m, f).dot(normal0[f.idx()]) <= 0.1) return false;
    return true;
  };
  // Targets in parallel (read only, so the result does not depend on the thread count), then the
  // moves in vertex order.
  const int nv = static_cast<int>(m.n_vertices());
  std::vector<Vec3> target(nv);
  for (int pass = 0; pass < 2; ++pass) {
    tbb::parallel_for(tbb::blocked_range<int>(0, nv), [&](const tbb::blocked_range<int>& range) {
      for (int i = range.begin(); i != range.end(); ++i) {
        const Vec3 p = m.point(m.vertex_handle(i));
        const auto hit = query.closest(p);
        target[i] =
            hit.distance > 1e-9 ? Vec3(hit.point + (p - hit.point) * (distance / hit.distance)) : p;
      }
    });
    for (auto v : m.vertices()) {
      const Vec3 p = m.point(v);
      Vec3 step = target[v.idx()] - p;
      for (int tries = 0; tries < 3; ++tries, step *= 0.5) {
        m.set_point(v, p + step);
        if (faces_ok(v)) break;
        m.set_point(v, p);
      }
    }
  }
}

/// Edges much shorter than a voxel come from crossings next to a voxel corner and make slivers:
/// collapse each into its midpoint, in edge order, where OpenMesh allows it without changing the
/// topology.
int collapse_short_edges(Mesh& m, double shortest) {
  m.request_vertex_status();
  m.request_edge_status();
  m.request_face_status();
  int collapsed = 0;
  for (size_t e = 0; e < m.n_edges(); ++e) {
    const auto eh = m.edge_handle(static_cast<int>(e));
    if (m.status(eh).deleted()) continue;
    const auto h = m.halfedge_handle(eh, 0);
    if (!(m.calc_edge_length(eh) < shortest) || !m.is_collapse_ok(h)) continue;
    const Vec3 mid = 0.5 * (m.point(m.from_vertex_handle(h)) + m.point(m.to_vertex_handle(h)));
    const auto keep = m.to_vertex_handle(h);
    m.collapse(h);
    m.set_point(keep, mid);
    ++collapsed;
  }
  m.garbage_collection();
  m.release_face_status();
  m.release_edge_status();
  m.release_vertex_status();
  return collapsed;
}

}  // namespace

OffsetResult offset_surface(const Mesh& part, const OffsetOptions& o) {
  if (!(o.distance_mm > 0) || !std::isfinite(o.distance_mm))
    throw InputError("offset distance: " + short_number(o.distance_mm) + " mm; must be > 0");
  if (!(o.voxel_mm > 0) || !(o.voxel_mm <= 0.5 * o.distance_mm))
    throw InputError("voxel size: " + short_number(o.voxel_mm) +
                     " mm; must be > 0 and at most half the offset distance");
  if (part.n_faces() == 0) throw InputError("the part has no faces");
  openvdb::initialize();

  OffsetResult r;
  r.voxel_mm = o.voxel_mm;
  r.signed_distance = boundary_loop_count(part) == 0;
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> no_quads;
  points.reserve(part.n_vertices());
  for (auto v : part.vertices()) {
    const Vec3& p = part.point(v);
    points.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                        static_cast<float>(p.z()));
  }
  for (auto f : part.faces()) {
    openvdb::Vec3I t;
    int i = 0;
    for (auto v : part.fv_range(f)) t[i++] = static_cast<openvdb::Index32>(v.idx());
    triangles.push_back(t);
  }
  const auto xform = openvdb::math::Transform::createLinearTransform(o.voxel_mm);
  // The band reaches past the iso-surface by three voxels, enough for the extraction's gradient.
  const float band = static_cast<float>(o.distance_mm / o.voxel_mm + 3.0);
  openvdb::FloatGrid::Ptr grid;
  if (r.signed_distance) {
    grid = openvdb::tools::meshToSignedDistanceField<openvdb::FloatGrid>(*xform, points, triangles,
                                                                         no_quads, band, 3.0f);
  } else {
    grid = openvdb::tools::meshToUnsignedDistanceField<openvdb::FloatGrid>(
        *xform, points, triangles, no_quads, band);
  }
  r.active_voxels = grid->activeVoxelCount();

  std::vector<openvdb::Vec3s> out_points;
  std::vector<openvdb::Vec3I> out_triangles;
  std::vector<openvdb::Vec4I> out_quads;
  openvdb::tools::volumeToMesh(*grid, out_points, out_triangles, out_quads, o.distance_mm, 0.0);
  if (out_points.empty())
    throw DesignError("the offset at " + short_number(o.distance_mm) + " mm is empty");

  std::vector<Vec3> pts;
  pts.reserve(out_points.size());
  for (const auto& p : out_points) pts.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::vector<int>> faces;
  faces.reserve(out_triangles.size() + 2 * out_quads.size());
  // OpenVDB orients its faces against the field's gradient; reversed, they face away from the
  // part.
  for (const auto& t : out_triangles)
    faces.push_back({static_cast<int>(t[2]), static_cast<int>(t[1]), static_cast<int>(t[0])});
  for (const auto& q : out_quads) {
    const int a = static_cast<int>(q[3]), b = static_cast<int>(q[2]), c = static_cast<int>(q[1]),
              d = static_cast<int>(q[0]);
    // The shorter diagonal gives the better pair of triangles.
    if ((pts[a] - pts[c]).squaredNorm() <= (pts[b] - pts[d]).squaredNorm()) {
      faces.push_back({a, b, c});
      faces.push_back({a, c, d});
    } else {
      faces.push_back({a, b, d});
      faces.push_back({b, c, d});
    }
    ++r.split_quads;
  }
  // OpenVDB's output is indexed and, for a level set, manifold: built directly. Only if OpenMesh
  // refuses a face does it go through the repairs meant for user files (welding, orientation).
  try {
    std::vector<Face> tris;
    tris.reserve(faces.size());
    for (const auto& f : faces) tris.push_back({f[0], f[1], f[2]});
    r.mesh = make_mesh(pts, tris, "offset surface");
  } catch (const InputError&) {
    try {
      r.mesh = mesh_from_soup(std::move(pts), std::move(faces), "offset surface").mesh;
    } catch (const InputError& e) {
      throw DesignError(std::string("the offset surface is not a clean mesh: ") + e.what());
    }
  }
  r.collapsed_edges = collapse_short_edges(r.mesh, 0.25 * o.voxel_mm);
  project_to_offset(part, o.distance_mm, r);
  return r;
}

}  // namespace spiralcool
