#include "export/tables.h"

#include <cmath>
#include <cstdio>

namespace spiralcool {

std::string format_number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v == 0.0 ? 0.0 : v);  // no "-0"
  return buf;
}

std::string bdm_csv(const Mesh& mesh, const std::vector<double>& distance,
                    const std::vector<int>& source_vertex) {
  std::string out = "vertex,x,y,z,distance\n";
  out.reserve(64 * mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    const int i = v.idx();
    const Vec3& p = mesh.point(v);
    out += std::to_string(source_vertex.empty() ? i : source_vertex[i]);
    for (double x : {p.x(), p.y(), p.z(), distance[i]}) {
      out += ',';
      out += format_number(x);
    }
    out += '\n';
  }
  return out;
}

std::string axes_csv(const std::vector<ChannelAxis>& channels) {
  std::string out = "channel,point,x,y,z\n";
  for (const auto& c : channels)
    for (size_t i = 0; i < c.points.size(); ++i) {
      out += c.id + "," + std::to_string(i);
      for (int k = 0; k < 3; ++k) out += "," + format_number(c.points[i][k]);
      out += '\n';
    }
  return out;
}

std::string regions_csv(const std::string& surface, const std::vector<int>& face_region) {
  std::string out = "surface,face,region\n";
  for (size_t f = 0; f < face_region.size(); ++f)
    out += surface + "," + std::to_string(f) + "," + std::to_string(face_region[f]) + "\n";
  return out;
}

std::string tube_xyz_csv(const TubePath& p) {
  std::string out = "point,x,y,z,clr\n";
  for (size_t i = 0; i < p.points.size(); ++i) {
    const bool end = i == 0 || i + 1 == p.points.size();
    out += std::to_string(i) + "," + format_number(p.points[i].x()) + "," +
           format_number(p.points[i].y()) + "," + format_number(p.points[i].z()) + "," +
           (end ? "" : format_number(p.clr[i])) + "\n";
  }
  return out;
}

std::string tube_lra_csv(const LraTable& lra) {
  std::string out = "bend,l,r,a,clr\n";
  for (size_t i = 0; i < lra.rows.size(); ++i) {
    const auto& r = lra.rows[i];
    out += std::to_string(r.bend) + "," + format_number(r.l);
    if (i + 1 < lra.rows.size())
      out += "," + format_number(r.r) + "," + format_number(r.a) + "," + format_number(r.clr);
    else
      out += ",,,";
    out += "\n";
  }
  return out;
}

std::string tube_machine_csv(const MachineTable& m) {
  std::string out = "bend,y,b,c,clr\n";
  for (size_t i = 0; i < m.rows.size(); ++i) {
    const auto& r = m.rows[i];
    out += std::to_string(r.bend) + "," + format_number(r.y);
    if (i + 1 < m.rows.size())
      out += "," + format_number(r.b) + "," + format_number(r.c) + "," + format_number(r.clr);
    else
      out += ",,,";
    out += "\n";
  }
  return out;
}

}  // namespace spiralcool
