#include "export/tables.h"

#include <array>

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

namespace {
/// Rows of a bend table: `bend,<straight>,<rotation>,<angle>,clr`, the last row only its straight.
template <class Row, class Fields>
std::string bend_table_csv(const char* header, const std::vector<Row>& rows, Fields fields) {
  std::string out = header;
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::array<double, 4> v = fields(rows[i]);  // straight, rotation, angle, clr
    out += std::to_string(rows[i].bend) + "," + format_number(v[0]);
    if (i + 1 < rows.size())
      out += "," + format_number(v[1]) + "," + format_number(v[2]) + "," + format_number(v[3]);
    else
      out += ",,,";
    out += "\n";
  }
  return out;
}
}  // namespace

std::string tube_lra_csv(const LraTable& lra) {
  return bend_table_csv("bend,l,r,a,clr\n", lra.rows, [](const LraRow& r) {
    return std::array<double, 4>{r.l, r.r, r.a, r.clr};
  });
}

std::string tube_machine_csv(const MachineTable& m) {
  return bend_table_csv("bend,y,b,c,clr\n", m.rows, [](const MachineRow& r) {
    return std::array<double, 4>{r.y, r.b, r.c, r.clr};
  });
}

}  // namespace spiralcool
