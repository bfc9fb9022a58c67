#include "export/mold_overview.h"

#include <algorithm>
#include <cmath>

#include "export/drawing_sheet.h"
#include "export/export_error.h"
#include "export/svg_text.h"

namespace spiralcool {

namespace {

using namespace sheet;

/// Overview colours and strokes (widths in paper mm; a tube's stroke is set per tube).
const char* kOverviewStyle =
    ".po{stroke:#000;stroke-width:0.35;fill:none;stroke-linejoin:round}\n"
    ".ws{stroke:#1f5fbf;stroke-width:0.25;fill:none;stroke-dasharray:2 1}\n"
    ".bl{stroke:#000;stroke-width:0.5;fill:none;stroke-dasharray:8 1.5 1.5 1.5}\n"
    ".tu{stroke:#c8753a;fill:none;stroke-linecap:round;stroke-linejoin:round;opacity:0.85}\n"
    ".tc{stroke:#5a2d0c;stroke-width:0.15;fill:none}\n"
    ".pin{fill:#888;stroke:#000;stroke-width:0.2}\n"
    ".clr{stroke:#000;stroke-width:0.2;fill:none;stroke-dasharray:1 0.6}\n"
    ".ko{stroke:#b00;stroke-width:0.3;fill:#b00;fill-opacity:0.08}\n"
    ".id{font-size:3px;font-weight:bold;fill:#5a2d0c}\n"
    ".sb{fill:#000;stroke:#000;stroke-width:0.2}\n";

struct Projector {
  Vec3 right, up;
  Eigen::Vector2d operator()(const Vec3& p) const { return {p.dot(right), p.dot(up)}; }
};

/// The part's outline along the view: its edges between a face turned to the viewer and one
/// turned away (the silhouette), and its boundary edges (an open part).
std::vector<std::array<Vec3, 2>> silhouette(const Mesh& m, const Vec3& toward) {
  std::vector<std::array<Vec3, 2>> out;
  for (auto e : m.edges()) {
    const auto h = m.halfedge_handle(e, 0);
    const auto f0 = m.face_handle(h), f1 = m.face_handle(m.opposite_halfedge_handle(h));
    bool edge = !f0.is_valid() || !f1.is_valid();
    if (!edge) edge = (face_normal(m, f0).dot(toward) > 0) != (face_normal(m, f1).dot(toward) > 0);
    if (!edge) continue;
    out.push_back({m.point(m.from_vertex_handle(h)), m.point(m.to_vertex_handle(h))});
  }
  return out;
}

/// Chains 2D segments that share end points (exactly: they come from one mesh) into polylines,
/// so that a dash pattern runs on and the file stays small.
std::vector<std::vector<Eigen::Vector2d>> chain(
    const std::vector<std::array<Eigen::Vector2d, 2>>& segments) {
  std::vector<std::vector<Eigen::Vector2d>> out;
  std::vector<char> used(segments.size(), 0);
  auto key = [](const Eigen::Vector2d& p) { return std::make_pair(p.x(), p.y()); };
  std::vector<std::pair<std::pair<double, double>, size_t>> ends;
  for (size_t i = 0; i < segments.size(); ++i) {
    ends.emplace_back(key(segments[i][0]), i);
    ends.emplace_back(key(segments[i][1]), i);
  }
  std::sort(ends.begin(), ends.end());
  auto next_at = [&](const Eigen::Vector2d& p) -> long {
    auto it = std::lower_bound(ends.begin(), ends.end(), std::make_pair(key(p), size_t(0)));
    for (; it != ends.end() && it->first == key(p); ++it)
      if (!used[it->second]) return static_cast<long>(it->second);
    return -1;
  };
  for (size_t i = 0; i < segments.size(); ++i) {
    if (used[i]) continue;
    used[i] = 1;
    std::vector<Eigen::Vector2d> line = {segments[i][0], segments[i][1]};
    for (long j; (j = next_at(line.back())) >= 0;) {
      used[j] = 1;
      line.push_back(segments[j][0] == line.back() ? segments[j][1] : segments[j][0]);
    }
    out.push_back(std::move(line));
  }
  return out;
}

/// A bar of a round length near a fifth of the view's width, in five parts, with its length.
std::string scale_bar(const Eigen::Vector2d& at, double scale, double view_w_mm) {
  const double target = 0.2 * view_w_mm / scale;
  const double p10 = std::pow(10.0, std::floor(std::log10(std::max(target, 1e-9))));
  double len = p10;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p10 <= target) len = m * p10;
  std::string s;
  const double w = len * scale;
  for (int k = 0; k < 5; ++k)
    s += "<rect class=\"sb\" x=\"" + fixed(at.x() + k * w / 5, 2) + "\" y=\"" + fixed(at.y(), 2) +
         "\" width=\"" + fixed(w / 5, 2) + "\" height=\"1.2\"" +
         (k % 2 ? " style=\"fill:#fff\"" : "") + "/>\n";
  s += text({at.x(), at.y() - 1.2}, "0", "dim", "middle");
  s += text({at.x() + w, at.y() - 1.2}, fixed(len, 0) + " mm", "dim", "middle");
  return s;
}

}  // namespace

std::string mold_overview_svg(const MoldOverview& o, const MoldOverviewOptions& options) {
  if (!o.part_mesh) throw ExportError("overview of the " + o.half + ": no part mesh");
  const Layout L = layout(options.a4);
  const Projector P{o.right, o.toward_viewer.cross(o.right)};

  // The block's outline: its eight corners seen along the view.
  Box2 box;
  std::vector<Eigen::Vector2d> corners;
  for (int k = 0; k < 8; ++k) {
    const Vec3 c(o.block[k & 1 ? 3 : 0], o.block[k & 2 ? 4 : 1], o.block[k & 4 ? 5 : 2]);
    corners.push_back(P(c));
    box.add(corners.back());
  }
  const Eigen::Vector2d room(L.grid_x1() - L.grid_x0() - 10, L.grid_y1() - L.grid_y0() - 22);
  const double scale = fit_scale(box.size(), room);
  const Placement at{
      {0.5 * (L.grid_x0() + L.grid_x1()), 0.5 * (L.grid_y0() + L.grid_y1()) + 4}, box.mid(), scale};
  std::string s = open_svg(L, kOverviewStyle);
  s += text({0.5 * (L.grid_x0() + L.grid_x1()), L.grid_y0() + 6},
            (o.half == "core"     ? "CORE HALF"
             : o.half == "cavity" ? "CAVITY HALF"
                                  : o.half) +
                std::string(", seen along the draw direction"),
            "vn", "middle");
  // Block (the rectangle its corners span: exact for a view along one of its axes).
  s += polyline({box.lo, {box.hi.x(), box.lo.y()}, box.hi, {box.lo.x(), box.hi.y()}, box.lo}, at,
                "bl");
  // Part outline and working-surface edges.
  {
    std::vector<std::array<Eigen::Vector2d, 2>> segments;
    for (const auto& e : silhouette(*o.part_mesh, o.toward_viewer))
      segments.push_back({P(e[0]), P(e[1])});
    for (const auto& l : chain(segments)) s += polyline(l, at, "po");
  }
  for (const Mesh* m : o.surfaces) {
    std::vector<std::array<Eigen::Vector2d, 2>> segments;
    for (auto h : m->halfedges())
      if (m->is_boundary(h))
        segments.push_back(
            {P(m->point(m->from_vertex_handle(h))), P(m->point(m->to_vertex_handle(h)))});
    for (const auto& l : chain(segments)) s += polyline(l, at, "ws");
  }
  // Pins and keep-outs, with their clearance.
  for (const KeepOut& z : o.zones) {
    if (z.kind == KeepOut::Kind::kCylinder) {
      const Eigen::Vector2d c = at(P(z.at));
      s += circle(c, 0.5 * z.diameter_mm * scale, z.name.rfind("ejector", 0) == 0 ? "pin" : "ko");
      if (z.clearance_mm > 0) s += circle(c, (0.5 * z.diameter_mm + z.clearance_mm) * scale, "clr");
    } else {
      Box2 b;
      for (int k = 0; k < 8; ++k)
        b.add(P(Vec3(k & 1 ? z.hi.x() : z.lo.x(), k & 2 ? z.hi.y() : z.lo.y(),
                     k & 4 ? z.hi.z() : z.lo.z())));
      const Eigen::Vector2d a = at(b.lo), c = at(b.hi);
      s += rect(std::min(a.x(), c.x()), std::min(a.y(), c.y()), std::abs(c.x() - a.x()),
                std::abs(c.y() - a.y()), "ko");
    }
  }
  // Tubes: drawn to their outer diameter, the centre line thin on top, the id at the inlet.
  for (const OverviewTube& t : o.tubes) {
    std::vector<Eigen::Vector2d> l;
    for (const Vec3& p : t.centre_line) l.push_back(P(p));
    if (l.size() < 2) continue;
    s += polyline(l, at, "tu", " stroke-width=\"" + fixed(o.od_mm * scale, 2) + "\"");
    s += polyline(l, at, "tc");
    const Eigen::Vector2d inlet = at(l.front());
    s += circle(inlet, 0.6, "sb");
    s += text(inlet + Eigen::Vector2d(1.2, -1.2), t.id, "id");
  }
  s += scale_bar({L.grid_x0() + 8, L.grid_y1() - 6}, scale, L.grid_x1() - L.grid_x0());

  // The right-hand column: legend and the tubes.
  {
    const double x = L.column_x0() + 2;
    double y = L.frame + 8;
    s += text({x, y}, (o.half == "core" ? "CORE" : "CAVITY") + std::string(" — TUBES"), "vn");
    y += 7;
    s += text({x, y}, "TUBE", "tl");
    s += text({x + 28, y}, "CUT LENGTH", "tl");
    s += text({x + 58, y}, "BENDS", "tl");
    y += 4.5;
    for (const OverviewTube& t : o.tubes) {
      s += text({x, y}, t.id, "t");
      s += text({x + 28, y}, fixed(t.cut_length_mm, 1) + " mm", "t");
      s += text({x + 58, y}, std::to_string(t.bends), "t");
      y += 4.5;
    }
    y += 4;
    auto legend = [&](const std::string& what, const std::string& swatch) {
      s += swatch;
      s += text({x + 10, y + 0.8}, what, "tl");
      y += 5;
    };
    std::string tube_swatch = line({x, y}, {x + 7, y}, "tu");
    tube_swatch.insert(5, " stroke-width=\"2\"");  // after "<line"
    legend("tube, to its outer diameter; id at its inlet", tube_swatch);
    legend("part outline", line({x, y}, {x + 7, y}, "po"));
    legend("working surface edge", line({x, y}, {x + 7, y}, "ws"));
    legend("mould block", line({x, y}, {x + 7, y}, "bl"));
    legend("ejector pin and its clearance",
           circle({x + 3.5, y}, 1.2, "pin") + circle({x + 3.5, y}, 2, "clr"));
    legend("keep-out zone", rect(x, y - 1.5, 7, 3, "ko"));
  }
  s += title_block(
      L,
      {{"PART", o.part, 0, 0, 2},
       {"HALF", o.half, 1, 0, 1},
       {"TUBE", "Ø" + fixed(o.od_mm, 1) + " × " + fixed(o.wall_mm, 1) + " " + o.material, 1, 1, 1},
       {"JOB", o.job.empty() ? "(defaults)" : o.job, 2, 0, 2},
       {"SCALE", scale_text(scale), 3, 0, 1},
       {"VIEW", o.half == "core" ? "from below (−draw)" : "from above (+draw)", 3, 1, 1},
       {"TOOL", o.tool, 4, 0, 1},
       {"SHEET", std::string("1 / 1  ") + L.name, 4, 1, 1}});
  s += "</svg>\n";
  return s;
}

}  // namespace spiralcool
