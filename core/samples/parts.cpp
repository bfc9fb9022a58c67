#include "core/samples/parts.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <cmath>

#include "core/errors.h"
#include "core/mesh/mesh_io.h"

namespace spiralcool {

namespace {

/// Point of the half-ellipsoid z ≥ 0 with semi-axes a, b, c at polar angle θ (from +Z) and
/// azimuth φ.
Vec3 ellipsoid(double a, double b, double c, double theta, double phi) {
  return {a * std::sin(theta) * std::cos(phi), b * std::sin(theta) * std::sin(phi),
          c * std::cos(theta)};
}

}  // namespace

Mesh make_helmet_part() {
  // Outer half-ellipsoid of the paper's helmet envelope; the inner one a wall thickness smaller in
  // every semi-axis; both sampled on the same (θ, φ) grid and joined by a flat rim on z = 0.
  const double a = 229.8 / 2, b = 316.6 / 2, c = 157.0, wall = 2.5;
  const int nu = 240, nv = 72;  // azimuth and polar samples: edges of 3–4 mm
  std::vector<Vec3> p;
  std::vector<Face> f;
  auto ring = [&](double A, double B, double C) {
    const int pole = static_cast<int>(p.size());
    p.push_back({0, 0, C});
    for (int i = 1; i <= nv; ++i)
      for (int j = 0; j < nu; ++j)
        p.push_back(ellipsoid(A, B, C, 0.5 * M_PI * i / nv, 2 * M_PI * j / nu));
    return pole;
  };
  const int outer = ring(a, b, c), inner = ring(a - wall, b - wall, c - wall);
  auto id = [&](int base, int i, int j) { return base + 1 + (i - 1) * nu + (j % nu); };
  for (int j = 0; j < nu; ++j) {
    f.push_back({outer, id(outer, 1, j), id(outer, 1, j + 1)});
    f.push_back({inner, id(inner, 1, j + 1), id(inner, 1, j)});
  }
  for (int i = 1; i < nv; ++i)
    for (int j = 0; j < nu; ++j) {
      f.push_back({id(outer, i, j), id(outer, i + 1, j), id(outer, i + 1, j + 1)});
      f.push_back({id(outer, i, j), id(outer, i + 1, j + 1), id(outer, i, j + 1)});
      f.push_back({id(inner, i, j), id(inner, i + 1, j + 1), id(inner, i + 1, j)});
      f.push_back({id(inner, i, j), id(inner, i, j + 1), id(inner, i + 1, j + 1)});
    }
  for (int j = 0; j < nu; ++j) {  // the rim, facing −Z
    f.push_back({id(outer, nv, j), id(inner, nv, j), id(inner, nv, j + 1)});
    f.push_back({id(outer, nv, j), id(inner, nv, j + 1), id(outer, nv, j + 1)});
  }
  return make_mesh(p, f);
}

Mesh make_phone_cover_part() {
  // A box shell open towards −Z, as a level set: outer box minus inner box, plus ribs and bosses
  // hanging from the inside of the top; then extracted. Voxels of 0.5 mm put four across the wall.
  openvdb::initialize();
  using openvdb::FloatGrid;
  using BBox = openvdb::math::BBox<openvdb::Vec3s>;
  const double voxel = 0.5;
  const auto xform = openvdb::math::Transform::createLinearTransform(voxel);
  const float band = 3.0f;
  auto box = [&](float x0, float y0, float z0, float x1, float y1, float z1) {
    return openvdb::tools::createLevelSetBox<FloatGrid>(
        BBox(openvdb::Vec3s(x0, y0, z0), openvdb::Vec3s(x1, y1, z1)), *xform, band);
  };
  const float X = 219.4f / 2, Y = 69.68f / 2, Z = 45.76f, wall = 2.0f;
  FloatGrid::Ptr part = box(-X, -Y, 0, X, Y, Z);
  openvdb::tools::csgDifference(*part,
                                *box(-X + wall, -Y + wall, -1, X - wall, Y - wall, Z - wall));
  const float top = Z - wall + 0.5f;  // ribs and bosses reach into the top wall
  for (float x : {-40.0f, 40.0f})     // two cross ribs, 2 mm thick, 30 mm deep
    openvdb::tools::csgUnion(*part, *box(x - 1, -Y + 1, top - 30, x + 1, Y - 1, top));
  for (float x : {-80.0f, 80.0f})  // four square bosses, 8 mm across, 25 mm deep
    for (float y : {-18.0f, 18.0f})
      openvdb::tools::csgUnion(*part, *box(x - 4, y - 4, top - 25, x + 4, y + 4, top));
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  // Adaptivity merges the flat faces' voxels into larger polygons.
  openvdb::tools::volumeToMesh(*part, points, triangles, quads, 0.0, 0.3);
  std::vector<Vec3> p;
  for (const auto& q : points) p.emplace_back(q.x(), q.y(), q.z());
  std::vector<std::vector<int>> faces;
  for (const auto& t : triangles)
    faces.push_back({static_cast<int>(t[2]), static_cast<int>(t[1]), static_cast<int>(t[0])});
  for (const auto& q : quads) {
    faces.push_back({static_cast<int>(q[3]), static_cast<int>(q[2]), static_cast<int>(q[1])});
    faces.push_back({static_cast<int>(q[3]), static_cast<int>(q[1]), static_cast<int>(q[0])});
  }
  return mesh_from_soup(std::move(p), std::move(faces), "phone-cover").mesh;
}

std::vector<std::string> embedded_part_names() {
  return {"helmet", "phone-cover"};
}

Mesh make_embedded_part(const std::string& name) {
  if (name == "helmet") return make_helmet_part();
  if (name == "phone-cover") return make_phone_cover_part();
  throw InputError(name + ": not a file and not an embedded part (helmet, phone-cover)");
}

}  // namespace spiralcool
