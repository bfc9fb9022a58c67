#include "core/samples/parts.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/SignedFloodFill.h>
#include <openvdb/tools/VolumeToMesh.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <utility>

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

/// The zero crossing of a level set (negative inside) as a closed, outward triangle mesh: OpenVDB's
/// dual contouring, its quads split along one diagonal. Adaptivity (0–1) merges the voxels of flat
/// regions into larger polygons. `what` names the part in errors.
Mesh level_set_mesh(const openvdb::FloatGrid& grid, double adaptivity, const std::string& what) {
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  openvdb::tools::volumeToMesh(grid, points, triangles, quads, 0.0, adaptivity);
  std::vector<Vec3> p;
  for (const auto& q : points) p.emplace_back(q.x(), q.y(), q.z());
  std::vector<std::vector<int>> faces;
  for (const auto& t : triangles)
    faces.push_back({static_cast<int>(t[2]), static_cast<int>(t[1]), static_cast<int>(t[0])});
  for (const auto& q : quads) {
    faces.push_back({static_cast<int>(q[3]), static_cast<int>(q[2]), static_cast<int>(q[1])});
    faces.push_back({static_cast<int>(q[3]), static_cast<int>(q[1]), static_cast<int>(q[0])});
  }
  return mesh_from_soup(std::move(p), std::move(faces), what).mesh;
}

/// A solid given by a distance function: negative inside, and changing by at most `lipschitz` mm
/// per mm (1 for an exact signed distance and for the min and max of exact ones).
using Distance = std::function<double(const Vec3&)>;

/// Samples `distance` at the centres of voxels of `voxel_mm` into a narrow-band level set (three
/// voxels either side) covering the box [lo, hi] that holds the solid. Leaf blocks of 8³ voxels
/// whose centre lies farther from the surface than the block's reach are skipped, so only the band
/// is evaluated; the blocks are sampled side by side, each into its own slot, and joined in order,
/// so the grid does not depend on the thread count.
openvdb::FloatGrid::Ptr sample_level_set(const Distance& distance, const Vec3& lo, const Vec3& hi,
                                         double voxel_mm, double lipschitz = 1.0) {
  using openvdb::Coord;
  using Leaf = openvdb::FloatGrid::TreeType::LeafNodeType;
  openvdb::initialize();
  const float band = static_cast<float>(3.0 * voxel_mm);
  auto grid = openvdb::FloatGrid::create(band);
  // Voxel centres at ((i + ½) v, (j + ½) v, k v). A distance of exactly zero at a voxel centre on a
  // round or slanted face puts several cells' vertices on one point, and welding them opens the
  // surface: so the walls and round holes at whole or half millimetres in x and y pass between
  // voxel centres. Horizontal faces may pass through them (a zero on a face square to the grid is
  // harmless), and so the parting plane z = 0 comes out exact.
  auto xform = openvdb::math::Transform::createLinearTransform(voxel_mm);
  xform->postTranslate(openvdb::Vec3d(0.5 * voxel_mm, 0.5 * voxel_mm, 0));
  grid->setTransform(xform);
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  const int dim = static_cast<int>(Leaf::DIM);
  auto first = [&](double x) {  // the leaf origin at or below x, less a band
    return static_cast<int>(std::floor((x - 2 * band) / voxel_mm)) & ~(dim - 1);
  };
  auto last = [&](double x) { return static_cast<int>(std::ceil((x + 2 * band) / voxel_mm)); };
  std::vector<Coord> origins;
  for (int i = first(lo.x()); i <= last(hi.x()); i += dim)
    for (int j = first(lo.y()); j <= last(hi.y()); j += dim)
      for (int k = first(lo.z()); k <= last(hi.z()); k += dim) origins.emplace_back(i, j, k);
  // A point of a block lies at most L·(half its diagonal) nearer the surface than the block's
  // centre: a block whose centre is farther than that plus the band has no voxel in the band.
  auto reach = [&](int cells) {
    return lipschitz * 0.5 * cells * std::sqrt(3.0) * voxel_mm + band;
  };
  auto at = [&](double i, double j, double k) {  // the world point of index coordinates (i, j, k)
    return Vec3(voxel_mm * (i + 0.5), voxel_mm * (j + 0.5), voxel_mm * k);
  };
  std::vector<std::unique_ptr<Leaf>> leaves(origins.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, origins.size(), 16), [&](const auto& range) {
    for (size_t b = range.begin(); b != range.end(); ++b) {
      const Coord& o = origins[b];
      const double h = 0.5 * (dim - 1);
      if (std::abs(distance(at(o.x() + h, o.y() + h, o.z() + h))) > reach(dim - 1)) continue;
      auto leaf = std::make_unique<Leaf>(o, band, false);
      bool near = false;
      for (int i = 0; i < dim; i += 2)  // cubes of 2³ voxels, likewise
        for (int j = 0; j < dim; j += 2)
          for (int k = 0; k < dim; k += 2) {
            const double d = distance(at(o.x() + i + 0.5, o.y() + j + 0.5, o.z() + k + 0.5));
            const bool far = std::abs(d) > reach(1);
            for (int c = 0; c < 8; ++c) {
              const Coord ijk = o + Coord(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2));
              const openvdb::Index n = Leaf::coordToOffset(ijk);
              const float v = far ? static_cast<float>(d)
                                  : static_cast<float>(distance(at(ijk.x(), ijk.y(), ijk.z())));
              if (std::abs(v) < band) {
                leaf->setValueOn(n, v);
                near = true;
              } else {
                leaf->setValueOff(n, v < 0 ? -band : band);
              }
            }
          }
      if (near) leaves[b] = std::move(leaf);
    }
  });
  for (auto& leaf : leaves)
    if (leaf) grid->tree().addLeaf(leaf.release());
  // The blocks not sampled take the sign of their neighbours: inside the solid, −band.
  openvdb::tools::signedFloodFill(grid->tree());
  return grid;
}

/// Signed distance to the box [lo, hi] with every edge rounded to the radius r (0: sharp edges);
/// exact inside and out.
double box_distance(const Vec3& p, const Vec3& lo, const Vec3& hi, double r = 0) {
  const Vec3 q = (p - 0.5 * (lo + hi)).cwiseAbs() - (0.5 * (hi - lo) - Vec3::Constant(r));
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0) - r;
}

/// Distance from p to the vertical line through (x, y). (Not std::hypot, which guards against
/// overflow at a cost: these distances are taken millions of times.)
double axis_distance(const Vec3& p, double x, double y) {
  return std::sqrt((p.x() - x) * (p.x() - x) + (p.y() - y) * (p.y() - y));
}

/// Signed distance to the upright cylinder of radius r round (x, y) between heights z0 and z1.
double cylinder_distance(const Vec3& p, double x, double y, double r, double z0, double z1) {
  const Eigen::Vector2d q(axis_distance(p, x, y) - r,
                          std::abs(p.z() - 0.5 * (z0 + z1)) - 0.5 * (z1 - z0));
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

/// The wall of thickness t just inside the surface of a solid at signed distance d: exact when d
/// is (its inner surface is the solid's inward offset by t).
double shell(double d, double t) {
  return std::abs(d + 0.5 * t) - 0.5 * t;
}

/// A convex polygon in the plane, corners counter-clockwise.
struct ConvexPolygon {
  std::vector<Eigen::Vector2d> corners;

  /// Exact signed distance (negative inside).
  double distance(const Eigen::Vector2d& p) const {
    double d = std::numeric_limits<double>::infinity();
    bool inside = true;
    for (size_t i = 0; i < corners.size(); ++i) {
      const Eigen::Vector2d a = corners[i], e = corners[(i + 1) % corners.size()] - a;
      const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
      d = std::min(d, (p - a - t * e).norm());
      if (e.x() * (p - a).y() - e.y() * (p - a).x() < 0) inside = false;
    }
    return inside ? -d : d;
  }

  /// The polygon whose edges lie r inside these: its distance less r is this polygon with every
  /// corner rounded to the radius r.
  ConvexPolygon inset(double r) const {
    const size_t n = corners.size();
    std::vector<Eigen::Vector2d> a(n), e(n);
    for (size_t i = 0; i < n; ++i) {
      e[i] = (corners[(i + 1) % n] - corners[i]).normalized();
      a[i] = corners[i] + r * Eigen::Vector2d(-e[i].y(), e[i].x());
    }
    ConvexPolygon out;
    for (size_t i = 0; i < n; ++i) {  // corner i: where the lines of edges i − 1 and i meet
      const size_t h = (i + n - 1) % n;
      const double cross = e[h].x() * e[i].y() - e[h].y() * e[i].x();
      const Eigen::Vector2d d = a[i] - a[h];
      const double s = (d.x() * e[i].y() - d.y() * e[i].x()) / cross;
      out.corners.push_back(a[h] + s * e[h]);
    }
    return out;
  }
};

/// The outside of a rectangular housing and its wall (mm).
struct Housing {
  double x_mm = 0, y_mm = 0, z_mm = 0, wall_mm = 0;
  double fillet_mm = 0;  ///< radius of the outer edges (0: sharp); the inner ones fillet − wall
};

/// A rectangular housing X × Y × Z standing on z = 0, wall t, open towards −Z, its outer edges
/// rounded to `fillet` (0: sharp) and its inner ones to fillet − t. The box reaches below z = 0,
/// so the plane z = 0 cuts its walls square.
double housing_distance(const Vec3& p, const Housing& h) {
  const double below = h.fillet_mm + 5;
  const double outer = box_distance(p, Vec3(-0.5 * h.x_mm, -0.5 * h.y_mm, -below),
                                    Vec3(0.5 * h.x_mm, 0.5 * h.y_mm, h.z_mm), h.fillet_mm);
  return std::max(shell(outer, h.wall_mm), -p.z());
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
  return level_set_mesh(*part, 0.3, "phone-cover");
}

// ---- The suite of sample parts (docs/sample-parts.md) -------------------------------------------
// Each is a distance function sampled into a level set and extracted: the shells on 0.5 mm voxels
// (five across a 2.5 mm wall) at adaptivity 0.02, which merges the flat faces' voxels but keeps
// every face within about 0.1 mm of the surface (at 0.3, as the phone cover, round holes and
// fillets were off by up to 0.3 mm); the solid blob on 1 mm voxels at 0.0005 (its gently curved
// faces merge far more readily: at 0.1 it kept 6k triangles). Each part has 50–75k triangles.

namespace {

constexpr double kShellVoxelMm = 0.5, kShellAdaptivity = 0.02;
constexpr double kBlobVoxelMm = 1.0, kBlobAdaptivity = 0.0005;

const Housing kBox{160, 110, 45, 2.5, 0};

/// A part within the outside box of the housing h.
Mesh housing_part(const Distance& distance, const Housing& h, const std::string& what) {
  const Vec3 lo(-0.5 * h.x_mm, -0.5 * h.y_mm, 0), hi(0.5 * h.x_mm, 0.5 * h.y_mm, h.z_mm);
  return level_set_mesh(*sample_level_set(distance, lo, hi, kShellVoxelMm), kShellAdaptivity, what);
}

}  // namespace

Mesh make_box_part() {
  return housing_part([](const Vec3& p) { return housing_distance(p, kBox); }, kBox, "box");
}

Mesh make_filleted_box_part() {
  Housing h = kBox;
  h.fillet_mm = 5;
  return housing_part([h](const Vec3& p) { return housing_distance(p, h); }, h, "filleted-box");
}

Mesh make_ribbed_box_part() {
  // Ribs and boss stand down from the ceiling (z = Z − wall) and reach 1 mm into the walls they
  // join, so the union has no seam.
  const Housing h = kBox;
  const double ceiling = h.z_mm - h.wall_mm, rib = 0.5 * 1.8;
  const double inner_x = 0.5 * h.x_mm - h.wall_mm, inner_y = 0.5 * h.y_mm - h.wall_mm;
  return housing_part(
      [=](const Vec3& p) {
        double d = housing_distance(p, h);
        // Rib A across the housing at x = −30; rib B from it to the +X wall at y = 20; 25 deep.
        d = std::min(d, box_distance(p, Vec3(-30 - rib, -inner_y - 1, ceiling - 25),
                                     Vec3(-30 + rib, inner_y + 1, ceiling + 1)));
        d = std::min(d, box_distance(p, Vec3(-30, 20 - rib, ceiling - 25),
                                     Vec3(inner_x + 1, 20 + rib, ceiling + 1)));
        // The boss: Ø 12 outside, a blind Ø 6 hole up to the ceiling, 30 tall.
        const double boss = std::max(cylinder_distance(p, 35, -22, 6, ceiling - 30, ceiling + 1),
                                     -cylinder_distance(p, 35, -22, 3, ceiling - 31, ceiling));
        return std::min(d, boss);
      },
      h, "ribbed-box");
}

Mesh make_holed_plate_part() {
  // A shallow tray 180 × 120 × 15, its top pierced by a Ø 40 hole and a 50 × 14 slot.
  const Housing h{180, 120, 15, 2.5, 0};
  return housing_part(
      [h](const Vec3& p) {
        const double hole = axis_distance(p, -45, 10) - 20;
        const double along = std::clamp(p.x(), 45.0 - 18, 45.0 + 18);
        const double slot = axis_distance(p, along, -25) - 7;
        return std::max({housing_distance(p, h), -hole, -slot});
      },
      h, "holed-plate");
}

Mesh make_cup_part() {
  // The wall's profile in the (ρ, z) half-plane, mirrored about the axis: a trapezoid from Ø 120
  // at the rim (z = 0) to Ø 90 at the bottom (z = 80), continued 10 mm below the rim, its corners
  // rounded to 5 mm; the revolved profile's distance is the profile's.
  const double R0 = 60, R1 = 45, H = 80, below = 10, fillet = 5, wall = 2.5;
  const double Rb = R0 + (R0 - R1) * below / H;
  ConvexPolygon trapezoid{{{-Rb, -below}, {Rb, -below}, {R1, H}, {-R1, H}}};
  const ConvexPolygon core = trapezoid.inset(fillet);
  auto distance = [core, fillet, wall](const Vec3& p) {
    const double d = core.distance({axis_distance(p, 0, 0), p.z()}) - fillet;
    return std::max(shell(d, wall), -p.z());
  };
  return level_set_mesh(
      *sample_level_set(distance, Vec3(-R0, -R0, 0), Vec3(R0, R0, H), kShellVoxelMm),
      kShellAdaptivity, "cup");
}

double blob_radius(const Vec3& direction) {
  // Four lobes round the draw axis (sin⁴θ·cos 4φ), a taller crown (P2(cos θ)) and a stretch along
  // x that makes the lobes at φ = 0° and 180° larger than the other two (sin²θ·cos 2φ), in
  // Cartesian form of the unit direction. Between the lobes the surface is concave round the
  // axis, 6 mm deep across a notch 5 mm above the parting plane; the sides nowhere overhang.
  const double x = direction.x(), y = direction.y(), z = direction.z();
  const double lobes = x * x * x * x - 6 * x * x * y * y + y * y * y * y;
  const double crown = 0.5 * (3 * z * z - 1), stretch = x * x - y * y;
  return 70.0 * (1 + 0.18 * (lobes + 0.2 * crown + 0.2 * stretch));
}

Mesh make_blob_part() {
  // The lobed sphere's centre lies 10 mm below the parting plane, which cuts it into a flat bottom
  // face; its sides meet that face at about 8° of draft. The radial distance |p − c| − r(d) is no
  // exact distance: near the surface it changes by up to 1.3 mm per mm (|∇r|/r reaches 0.8),
  // bounded here by 1.5.
  const Vec3 centre(0, 0, -10);
  auto distance = [centre](const Vec3& p) {
    const Vec3 v = p - centre;
    const double n = v.norm();
    const double d = n - blob_radius(n > 0 ? Vec3(v / n) : Vec3::UnitZ());
    return std::max(d, -p.z());
  };
  return level_set_mesh(
      *sample_level_set(distance, Vec3(-90, -90, 0), Vec3(90, 90, 90), kBlobVoxelMm, 1.5),
      kBlobAdaptivity, "blob");
}

namespace {

/// Every embedded part, by name, in the order the help texts list them.
const std::vector<std::pair<std::string, Mesh (*)()>>& embedded_parts() {
  static const std::vector<std::pair<std::string, Mesh (*)()>> parts = {
      {"helmet", make_helmet_part},
      {"phone-cover", make_phone_cover_part},
      {"box", make_box_part},
      {"filleted-box", make_filleted_box_part},
      {"ribbed-box", make_ribbed_box_part},
      {"cup", make_cup_part},
      {"blob", make_blob_part},
      {"holed-plate", make_holed_plate_part},
  };
  return parts;
}

}  // namespace

std::vector<std::string> embedded_part_names() {
  std::vector<std::string> names;
  for (const auto& part : embedded_parts()) names.push_back(part.first);
  return names;
}

Mesh make_embedded_part(const std::string& name) {
  std::string list;
  for (const auto& part : embedded_parts()) {
    if (part.first == name) return part.second();
    list += (list.empty() ? "" : ", ") + part.first;
  }
  throw InputError(name + ": not a file and not an embedded part (" + list + ")");
}

}  // namespace spiralcool
