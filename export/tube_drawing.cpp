#include "export/tube_drawing.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bending/arc_fit.h"
#include "export/drawing_sheet.h"
#include "export/export_error.h"
#include "export/svg_text.h"

namespace spiralcool {

namespace {

using namespace sheet;

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Room a view's dimensions take, below it and left of it (mm on paper), and its name above it.
constexpr double kDimensionRoom = 11;
constexpr double kNameRoom = 7;
Box2 view_box(const DrawingView& v) {
  Box2 b;
  for (const auto* lines : {&v.visible, &v.smooth, &v.hidden})
    for (const DrawingPolyline& l : *lines)
      for (const Eigen::Vector2d& p : l) b.add(p);
  return b;
}

Eigen::Vector2d project(const DrawingAxes& a, const Vec3& p) {
  const Vec3 up = a.toward_viewer.cross(a.right);
  return {p.dot(a.right), p.dot(up)};
}

/// The middle of bend i's arc (3D): P + w·(clr / cos(θ/2) − clr), w the unit bisector.
Vec3 arc_middle(const TubePath& p, size_t i) {
  const Vec3 u = (p.points[i] - p.points[i - 1]).normalized();
  const Vec3 v = (p.points[i + 1] - p.points[i]).normalized();
  const Vec3 w = v - u;
  if (w.norm() < 1e-12) return p.points[i];
  const double theta = std::acos(std::clamp(u.dot(v), -1.0, 1.0));
  return p.points[i] + w.normalized() * (p.clr[i] / std::cos(0.5 * theta) - p.clr[i]);
}

/// The title block of a tube's sheet.
std::string tube_title_block(const Layout& L, const TubeDrawing& d, int sheet, int sheets,
                             const std::string& scale) {
  return title_block(
      L,
      {{"PART", d.part, 0, 0, 2},
       {"CHANNEL", d.channel, 1, 0, 1},
       {"TUBE", "Ø" + fixed(d.od_mm, 1) + " × " + fixed(d.wall_mm, 1) + " " + d.material, 1, 1, 1},
       {"JOB", d.job.empty() ? "(defaults)" : d.job, 2, 0, 2},
       {"SCALE", scale, 3, 0, 1},
       {"PROJECTION", "first angle, mm", 3, 1, 1},
       {"TOOL", d.tool, 4, 0, 1},
       {"SHEET", std::to_string(sheet) + " / " + std::to_string(sheets) + "  " + L.name, 4, 1, 1}});
}

const char* kViewOrder[] = {"FRONT", "LEFT SIDE", "TOP", "ISOMETRIC"};

}  // namespace

std::vector<DrawingAxes> drawing_views() {
  const double s3 = 1 / std::sqrt(3.0);
  return {{"FRONT", Vec3(0, -1, 0), Vec3(1, 0, 0)},
          {"LEFT SIDE", Vec3(-1, 0, 0), Vec3(0, -1, 0)},
          {"TOP", Vec3(0, 0, 1), Vec3(1, 0, 0)},
          {"ISOMETRIC", Vec3(s3, -s3, s3), Vec3(1, 1, 0).normalized()}};
}

std::vector<std::string> tube_drawing_svg(const TubeDrawing& d, const TubeDrawingOptions& o) {
  if (d.views.size() != 4)
    throw ExportError("drawing of " + d.channel + ": " + std::to_string(d.views.size()) +
                      " views, not 4");
  for (size_t k = 0; k < 4; ++k)
    if (d.views[k].axes.name != kViewOrder[k])
      throw ExportError("drawing of " + d.channel + ": view " + std::to_string(k + 1) + " is " +
                        d.views[k].axes.name + ", not " + kViewOrder[k]);
  const Layout L = layout(o.a4);
  const size_t rows = d.lra.rows.size();
  const int row_h10 = 42;  // table rows 4.2 mm apart
  const double table_y0 = L.frame + 14, table_y1 = L.h - L.frame - L.title_h - 6;
  const size_t rows_per_column =
      std::max<size_t>(1, static_cast<size_t>((table_y1 - table_y0) * 10 / row_h10) - 1);
  const double column_w = 112;
  const size_t columns =
      std::max<size_t>(1, static_cast<size_t>((L.w - L.frame_l - L.frame - 4) / column_w));
  const size_t per_sheet = rows_per_column * columns;
  const int sheets = 1 + static_cast<int>((rows + per_sheet - 1) / per_sheet);

  // ---- Sheet 1: the views -----------------------------------------------------------------
  const double cell_w = 0.5 * (L.grid_x1() - L.grid_x0());
  const double cell_h = 0.5 * (L.grid_y1() - L.grid_y0());
  const Eigen::Vector2d room(cell_w - kDimensionRoom - 3, cell_h - kDimensionRoom - kNameRoom - 3);
  std::vector<Box2> boxes;
  Eigen::Vector2d ortho_size = Eigen::Vector2d::Zero();
  for (size_t k = 0; k < 4; ++k) {
    boxes.push_back(view_box(d.views[k]));
    if (k < 3) ortho_size = ortho_size.cwiseMax(boxes[k].size());
  }
  const double scale = fit_scale(ortho_size, room);
  const double iso_scale = std::min(scale, fit_scale(boxes[3].size(), room));
  std::string s = open_svg(L);
  // Cells: front top-left, left side top-right, top bottom-left, isometric bottom-right.
  const Eigen::Vector2d cell_centre[4] = {{L.grid_x0() + 0.5 * cell_w, L.grid_y0() + 0.5 * cell_h},
                                          {L.grid_x0() + 1.5 * cell_w, L.grid_y0() + 0.5 * cell_h},
                                          {L.grid_x0() + 0.5 * cell_w, L.grid_y0() + 1.5 * cell_h},
                                          {L.grid_x0() + 1.5 * cell_w, L.grid_y0() + 1.5 * cell_h}};
  const size_t n = d.path.bends();
  const size_t label_step =
      std::max<size_t>(1, (n + o.max_bend_labels - 1) / std::max<size_t>(1, o.max_bend_labels));
  for (size_t k = 0; k < 4; ++k) {
    const DrawingView& v = d.views[k];
    const double sc = k == 3 ? iso_scale : scale;
    // Centred in what is left of the cell once its dimensions and name have their room.
    const Eigen::Vector2d shift(0.5 * kDimensionRoom, 0.5 * (kNameRoom - kDimensionRoom));
    const Placement at{cell_centre[k] + shift, boxes[k].mid(), sc};
    s += "<g id=\"view-" + std::to_string(k + 1) + "\">\n";
    for (const auto& [lines, cls] :
         {std::pair(&v.smooth, "s"), std::pair(&v.hidden, "h"), std::pair(&v.visible, "v")})
      for (const DrawingPolyline& l : *lines) s += polyline(l, at, cls);
    // The view's name under its cell's top edge.
    std::string name = v.axes.name;
    if (k == 3 && iso_scale != scale) name += " (" + scale_text(iso_scale) + ")";
    s += text({cell_centre[k].x(), cell_centre[k].y() - 0.5 * cell_h + 5}, name, "vn", "middle");
    if (!boxes[k].empty() && k < 3) {
      const Eigen::Vector2d lo = at(boxes[k].lo), hi = at(boxes[k].hi);  // paper: hi.y above
      s += dimension({lo.x(), lo.y()}, {hi.x(), lo.y()}, {0, 7}, boxes[k].size().x());
      s += dimension({lo.x(), lo.y()}, {lo.x(), hi.y()}, {-7, 0}, boxes[k].size().y());
    }
    // Bend numbers on the top view (along the draw direction, where a spiral's turns lie side
    // by side), at the middle of each bend's arc.
    if (k == 2) {
      for (size_t i = 1; i <= n; ++i) {
        if ((i - 1) % label_step != 0 && i != n) continue;
        const Eigen::Vector2d p = at(project(v.axes, arc_middle(d.path, i)));
        s += circle(p, 0.45, "b");
        s += text(p + Eigen::Vector2d(0.8, -0.8), std::to_string(i), "bn");
      }
    }
    s += "</g>\n";
  }
  // ---- The tube's data, top of the right-hand column ---------------------------------------
  {
    const double x = L.column_x0() + 2;
    double y = L.frame + 8;
    auto put = [&](const std::string& label, const std::string& value) {
      s += text({x, y}, label, "tl");
      s += text({x + 0.42 * L.column_w, y}, value, "t");
      y += 5.2;
    };
    // The envelope of the centre line itself (its arcs, not the corner points outside them).
    Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
    for (const Vec3& p : sample_path(d.path, d.lra, 1.0)) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double min_clr = d.lra.min_clr_mm;
    s += text({x, y}, "TUBE " + d.channel, "vn");
    y += 7;
    put("SIZE", "Ø" + fixed(d.od_mm, 1) + " × " + fixed(d.wall_mm, 1) + " mm");
    put("MATERIAL", d.material);
    put("PROCESS", d.process);
    put("BENDS", std::to_string(n));
    put("CLR (MIN)", n ? fixed(min_clr, 1) + " mm" : "–");
    put("CUT LENGTH", fixed(d.lra.cut_length_mm, 1) + " mm");
    put("MACHINE CUT", fixed(d.machine.cut_length_mm, 1) + " mm");
    put("SHORTEST STRAIGHT", fixed(d.lra.min_straight_mm, 1) + " mm");
    put("MAX DEVIATION", fixed(d.max_deviation_mm, 2) + " mm");
    put("START", fixed(d.path.points.front().x(), 1) + ", " + fixed(d.path.points.front().y(), 1) +
                     ", " + fixed(d.path.points.front().z(), 1));
    put("END", fixed(d.path.points.back().x(), 1) + ", " + fixed(d.path.points.back().y(), 1) +
                   ", " + fixed(d.path.points.back().z(), 1));
    put("ENVELOPE X", fixed(hi.x() - lo.x(), 1) + " mm (centre line)");
    put("ENVELOPE Y", fixed(hi.y() - lo.y(), 1) + " mm");
    put("ENVELOPE Z", fixed(hi.z() - lo.z(), 1) + " mm");
    y += 2;
    s += text({x, y},
              label_step == 1 ? "Red (top view): every bend, at its arc's middle."
                              : "Red: every " + std::to_string(label_step) +
                                    "th bend and the last (top view), at its arc's middle.",
              "tl");
    y += 4;
    s += text({x, y}, "Tables: sheets 2 – " + std::to_string(sheets) + ".", "tl");
    y += 4;
    s += text({x, y}, "Grey: tangent lines, where bends begin and end.", "tl");
    y += 4;
    s += text({x, y}, "Dimensions: the tube's outline, mm.", "tl");
  }
  s += tube_title_block(L, d, 1, sheets, scale_text(scale));
  s += "</svg>\n";
  std::vector<std::string> out = {std::move(s)};

  // ---- The table sheets --------------------------------------------------------------------
  const char* heads[] = {"BEND", "L", "R", "A", "CLR", "Y", "B", "C"};
  const double col_x[] = {0, 12, 28, 42, 56, 70, 86, 99};  // right edges offset below
  for (int sheet = 2; sheet <= sheets; ++sheet) {
    std::string t = open_svg(L);
    t += text({L.frame_l + 4, L.frame + 7},
              "LRA (geometry: L straight, R rotation, A angle, CLR) and MACHINE (Y feed, B "
              "rotation, C bend with springback) — mm and degrees",
              "tl");
    const size_t first = (sheet - 2) * per_sheet;
    for (size_t c = 0; c < columns; ++c) {
      const size_t begin = first + c * rows_per_column;
      if (begin >= rows) break;
      const double x0 = L.frame_l + 4 + c * column_w;
      for (size_t h = 0; h < 8; ++h)
        t += text({x0 + col_x[h] + 10, table_y0}, heads[h], "tabh", "end");
      t += line({x0, table_y0 + 1}, {x0 + column_w - 6, table_y0 + 1}, "d");
      for (size_t r = begin; r < std::min(rows, begin + rows_per_column); ++r) {
        const double y = table_y0 + (r - begin + 1) * row_h10 / 10.0;
        const LraRow& g = d.lra.rows[r];
        const bool last = r + 1 == rows;
        const MachineRow* m = r < d.machine.rows.size() ? &d.machine.rows[r] : nullptr;
        const std::string cells[] = {last ? "end" : std::to_string(g.bend),
                                     fixed(g.l, 2),
                                     last ? "" : fixed(g.r, 2),
                                     last ? "" : fixed(g.a, 2),
                                     last ? "" : fixed(g.clr, 1),
                                     m ? fixed(m->y, 2) : "",
                                     m && !last ? fixed(m->b, 2) : "",
                                     m && !last ? fixed(m->c, 2) : ""};
        for (size_t h = 0; h < 8; ++h) t += text({x0 + col_x[h] + 10, y}, cells[h], "tab", "end");
      }
    }
    t += tube_title_block(L, d, sheet, sheets, "–");
    t += "</svg>\n";
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace spiralcool
