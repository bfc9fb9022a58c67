#include "export/drawing_sheet.h"

#include <cmath>
#include <iterator>

#include "export/svg_text.h"

namespace spiralcool::sheet {

Layout layout(bool a4) {
  if (a4) return {297, 210, "A4 landscape", 20, 10, 82, 50};
  return {420, 297, "A3 landscape", 20, 10, 110, 56};
}

/// Standard scales, largest first.
namespace {

constexpr double kScales[] = {5,   2,    1,    0.5,  0.4, 0.2,
                              0.1, 0.05, 0.04, 0.02, 0.01};  // 1:2.5 … 1:25 too

}  // namespace

std::string scale_text(double s) {
  if (s >= 1) return fixed(s, 0) + ":1";
  const double inv = 1 / s;
  return "1:" + fixed(inv, std::abs(inv - std::round(inv)) < 1e-9 ? 0 : 1);
}

/// The largest standard scale at which `size` (model mm) fits in `room` (paper mm).
double fit_scale(const Eigen::Vector2d& size, const Eigen::Vector2d& room) {
  for (double s : kScales)
    if (size.x() * s <= room.x() && size.y() * s <= room.y()) return s;
  return kScales[std::size(kScales) - 1];
}

std::string xy(const Eigen::Vector2d& p) {
  return fixed(p.x(), 2) + "," + fixed(p.y(), 2);
}

std::string text(const Eigen::Vector2d& at, const std::string& s, const char* cls,
                 const char* anchor, double rotate) {
  std::string out = "<text class=\"" + std::string(cls) + "\" x=\"" + fixed(at.x(), 2) + "\" y=\"" +
                    fixed(at.y(), 2) + "\" text-anchor=\"" + anchor + "\"";
  if (rotate != 0)
    out += " transform=\"rotate(" + fixed(rotate, 0) + " " + fixed(at.x(), 2) + " " +
           fixed(at.y(), 2) + ")\"";
  return out + ">" + xml_escape(s) + "</text>\n";
}

std::string polyline(const std::vector<Eigen::Vector2d>& points, const Placement& at,
                     const char* cls, const std::string& extra) {
  std::string s = "<polyline class=\"" + std::string(cls) + "\"" + extra + " points=\"";
  for (size_t i = 0; i < points.size(); ++i) {
    if (i) s += ' ';
    s += xy(at(points[i]));
  }
  return s + "\"/>\n";
}

std::string circle(const Eigen::Vector2d& c, double r, const char* cls) {
  return "<circle class=\"" + std::string(cls) + "\" cx=\"" + fixed(c.x(), 2) + "\" cy=\"" +
         fixed(c.y(), 2) + "\" r=\"" + fixed(r, 2) + "\"/>\n";
}

std::string line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const char* cls) {
  return "<line class=\"" + std::string(cls) + "\" x1=\"" + fixed(a.x(), 2) + "\" y1=\"" +
         fixed(a.y(), 2) + "\" x2=\"" + fixed(b.x(), 2) + "\" y2=\"" + fixed(b.y(), 2) + "\"/>\n";
}

std::string rect(double x, double y, double w, double h, const char* cls) {
  return "<rect class=\"" + std::string(cls) + "\" x=\"" + fixed(x, 2) + "\" y=\"" + fixed(y, 2) +
         "\" width=\"" + fixed(w, 2) + "\" height=\"" + fixed(h, 2) + "\"/>\n";
}

/// A filled arrowhead at `tip`, pointing along `dir` (unit, paper).
std::string arrow(const Eigen::Vector2d& tip, const Eigen::Vector2d& dir) {
  const Eigen::Vector2d n(-dir.y(), dir.x());
  const Eigen::Vector2d a = tip - 2.5 * dir + 0.7 * n, b = tip - 2.5 * dir - 0.7 * n;
  return "<polygon class=\"a\" points=\"" + xy(tip) + " " + xy(a) + " " + xy(b) + "\"/>\n";
}

/// A dimension between paper points a and b (horizontal or vertical), its line `offset` away
/// (towards −y for horizontal … the caller picks), its value in model mm.
std::string dimension(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                      const Eigen::Vector2d& offset, double value) {
  std::string out;
  const Eigen::Vector2d da = a + offset, db = b + offset;
  const Eigen::Vector2d out_dir = offset.normalized();
  out += line(a + 1.0 * out_dir, da + 1.5 * out_dir, "d");
  out += line(b + 1.0 * out_dir, db + 1.5 * out_dir, "d");
  out += line(da, db, "d");
  const Eigen::Vector2d along = (db - da).normalized();
  out += arrow(da, -along);
  out += arrow(db, along);
  const Eigen::Vector2d mid = 0.5 * (da + db) + 1.2 * out_dir;
  const bool vertical = std::abs(along.y()) > std::abs(along.x());
  out += text(vertical ? Eigen::Vector2d(mid.x() - 0.4, mid.y()) : mid, fixed(value, 1), "dim",
              "middle", vertical ? -90 : 0);
  return out;
}

namespace {

std::string style(const std::string& extra) {
  return "<style>\n"
         ".v{stroke:#000;stroke-width:0.5;fill:none;stroke-linecap:round;stroke-linejoin:round}\n"
         ".s{stroke:#777;stroke-width:0.18;fill:none}\n"
         ".h{stroke:#000;stroke-width:0.25;fill:none;stroke-dasharray:1.5 0.8}\n"
         ".d{stroke:#000;stroke-width:0.18;fill:none}\n"
         ".f{stroke:#000;stroke-width:0.5;fill:none}\n"
         ".a{fill:#000;stroke:none}\n"
         ".b{fill:#c00;stroke:none}\n"
         "text{font-family:'DejaVu Sans',Arial,sans-serif;fill:#000}\n"
         ".dim{font-size:2.5px}\n"
         ".bn{font-size:2.2px;fill:#c00}\n"
         ".vn{font-size:3.5px;font-weight:bold}\n"
         ".t{font-size:3px}\n"
         ".tl{font-size:2.2px;fill:#444}\n"
         ".tv{font-size:3.5px;font-weight:bold}\n"
         ".tab{font-size:2.6px}\n"
         ".tabh{font-size:2.6px;font-weight:bold}\n" +
         extra + "</style>\n";
}

}  // namespace

std::string open_svg(const Layout& L, const std::string& extra_style) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fixed(L.w, 0) + "mm\" height=\"" +
         fixed(L.h, 0) + "mm\" viewBox=\"0 0 " + fixed(L.w, 0) + " " + fixed(L.h, 0) + "\">\n" +
         style(extra_style) + "<rect x=\"0\" y=\"0\" width=\"" + fixed(L.w, 0) + "\" height=\"" +
         fixed(L.h, 0) + "\" fill=\"#fff\"/>\n" +
         rect(L.frame_l, L.frame, L.w - L.frame_l - L.frame, L.h - 2 * L.frame, "f");
}

/// The title block, bottom right: label above value in each cell.
std::string title_block(const Layout& L, const std::vector<TitleCell>& cells) {
  const double x0 = L.column_x0(), y0 = L.h - L.frame - L.title_h, w = L.column_w;
  const double row = L.title_h / 5;
  std::string out = rect(x0, y0, w, L.title_h, "f");
  for (const TitleCell& c : cells) {
    const double cx = x0 + (c.col ? 0.5 * w : 0), cy = y0 + c.row * row;
    const double cw = c.cols == 2 ? w : 0.5 * w;
    out += rect(cx, cy, cw, row, "d");
    out += text({cx + 1.2, cy + 2.6}, c.label, "tl");
    std::string v = c.value;
    const size_t fit = static_cast<size_t>(cw / 2.1);  // characters that fit at 3.5 px
    if (v.size() > fit) {
      // Keep the end (what names a file in a long path), cut at a UTF-8 boundary.
      size_t from = v.size() - fit + 1;
      while (from < v.size() && (static_cast<unsigned char>(v[from]) & 0xC0) == 0x80) ++from;
      v = "…" + v.substr(from);
    }
    out += text({cx + 1.2, cy + row - 1.6}, v, "tv");
  }
  return out;
}

}  // namespace spiralcool::sheet
