#include "export/ply.h"

#include "export/colour_map.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace spiralcool {

namespace {
template <class T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));  // little-endian hosts only (x86-64, AArch64)
  out.append(bytes, sizeof(T));
}

/// Each vertex as x, y, z, its value and its colour: viridis over the finite values' range, so
/// that a mesh viewer shows the same map as the SVG; grey where the value is not finite (a
/// vertex the map never reached, or one not judged).
void put_coloured_vertices(std::string& out, const Mesh& mesh, const std::vector<double>& values) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (double d : values)
    if (std::isfinite(d)) lo = std::min(lo, d), hi = std::max(hi, d);
  auto byte = [](double c) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 255.0)));
  };
  for (auto v : mesh.vertices()) {
    const Vec3& p = mesh.point(v);
    const double d = static_cast<size_t>(v.idx()) < values.size() ? values[v.idx()] : NAN;
    put(out, p.x());
    put(out, p.y());
    put(out, p.z());
    put(out, d);
    const Rgb c =
        !std::isfinite(d) ? Rgb{0xb0, 0xb0, 0xb0} : viridis(hi > lo ? (d - lo) / (hi - lo) : 0.0);
    put(out, byte(c.r));
    put(out, byte(c.g));
    put(out, byte(c.b));
  }
}
}  // namespace

std::string working_surfaces_ply(const std::vector<PlySurface>& surfaces) {
  size_t nv = 0, nf = 0;
  for (const auto& s : surfaces) {
    nv += s.mesh->n_vertices();
    nf += s.mesh->n_faces();
  }
  std::string out =
      "ply\nformat binary_little_endian 1.0\ncomment SpiralCool working surfaces, mm\n";
  for (size_t i = 0; i < surfaces.size(); ++i)
    out += "comment surface " + std::to_string(i) + " " + surfaces[i].name + "\n";
  out += "element vertex " + std::to_string(nv) +
         "\nproperty double x\nproperty double y\nproperty double z\nproperty double bdm\n"
         "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element face " + std::to_string(nf) +
         "\nproperty list uchar int vertex_indices\nproperty int surface\nproperty int region\n"
         "end_header\n";
  // Coloured as maps/<surface>.svg, each surface over its own range of boundary distances.
  for (const auto& s : surfaces) put_coloured_vertices(out, *s.mesh, *s.bdm);
  int base = 0;
  for (size_t i = 0; i < surfaces.size(); ++i) {
    const auto& s = surfaces[i];
    for (auto f : s.mesh->faces()) {
      put(out, static_cast<std::uint8_t>(3));
      for (auto v : s.mesh->fv_range(f)) put(out, static_cast<std::int32_t>(base + v.idx()));
      put(out, static_cast<std::int32_t>(i));
      put(out, static_cast<std::int32_t>((*s.face_region)[f.idx()]));
    }
    base += static_cast<int>(s.mesh->n_vertices());
  }
  return out;
}

std::string part_map_ply(const Mesh& part, const std::vector<double>& values,
                         const std::string& property, const std::string& comment) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment " + comment + "\n";
  out += "element vertex " + std::to_string(part.n_vertices()) +
         "\nproperty double x\nproperty double y\nproperty double z\nproperty double " + property +
         "\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element face " + std::to_string(part.n_faces()) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
  put_coloured_vertices(out, part, values);
  for (auto f : part.faces()) {
    put(out, static_cast<std::uint8_t>(3));
    for (auto v : part.fv_range(f)) put(out, static_cast<std::int32_t>(v.idx()));
  }
  return out;
}

}  // namespace spiralcool
