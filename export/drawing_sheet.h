#pragma once
/// \file drawing_sheet.h
/// What the drawing sheets SpiralCool writes share (export/tube_drawing, export/mold_overview):
/// the sheet and its frame (ISO 5457), standard scales, the title block, and SVG elements in
/// paper millimetres (y down) with fixed decimals.

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

namespace spiralcool::sheet {

/// The sheet and where things go on it (mm, y down). ISO 5457: a 20 mm filing margin on the left,
/// 10 mm elsewhere.
struct Layout {
  double w, h;
  const char* name;
  double frame_l = 20, frame = 10;
  double column_w;  ///< the right-hand column: tube data, title block
  double title_h;   ///< the title block's height
  double grid_x0() const { return frame_l + 2; }
  double grid_x1() const { return w - frame - column_w - 4; }
  double grid_y0() const { return frame + 2; }
  double grid_y1() const { return h - frame - 2; }
  double column_x0() const { return w - frame - column_w; }
};

/// A3 landscape, or A4 landscape.
Layout layout(bool a4);

/// "1:5", "2:1", "1:2.5".
std::string scale_text(double s);

/// The largest standard scale at which `size` (model mm) fits in `room` (paper mm).
double fit_scale(const Eigen::Vector2d& size, const Eigen::Vector2d& room);

struct Box2 {
  Eigen::Vector2d lo{std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity()},
      hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  void add(const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool empty() const { return !(lo.x() <= hi.x()); }
  Eigen::Vector2d size() const {
    return empty() ? Eigen::Vector2d(Eigen::Vector2d::Zero()) : Eigen::Vector2d(hi - lo);
  }
  Eigen::Vector2d mid() const {
    return empty() ? Eigen::Vector2d(Eigen::Vector2d::Zero()) : Eigen::Vector2d(0.5 * (lo + hi));
  }
};

/// Model 2D (mm, y up) to paper (mm, y down): the view's box centred on `centre` at `scale`.
struct Placement {
  Eigen::Vector2d centre, mid;
  double scale;
  Eigen::Vector2d operator()(const Eigen::Vector2d& p) const {
    return {centre.x() + (p.x() - mid.x()) * scale, centre.y() - (p.y() - mid.y()) * scale};
  }
};

/// "x,y" with two decimals.
std::string xy(const Eigen::Vector2d& p);
std::string text(const Eigen::Vector2d& at, const std::string& s, const char* cls,
                 const char* anchor = "start", double rotate = 0);
std::string line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const char* cls);
std::string rect(double x, double y, double w, double h, const char* cls);
/// A polyline of model points placed on the paper; `extra` goes into the element (attributes).
std::string polyline(const std::vector<Eigen::Vector2d>& points, const Placement& at,
                     const char* cls, const std::string& extra = "");
/// A circle at a paper point, of paper radius r.
std::string circle(const Eigen::Vector2d& centre, double r, const char* cls);
/// A filled arrowhead at `tip`, pointing along `dir` (unit, paper).
std::string arrow(const Eigen::Vector2d& tip, const Eigen::Vector2d& dir);
/// A dimension between paper points a and b, its line `offset` away, its value in model mm.
std::string dimension(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                      const Eigen::Vector2d& offset, double value);

/// The sheet's opening: the <svg> element in mm, the shared style (and `extra_style` rules), a
/// white ground and the frame.
std::string open_svg(const Layout& L, const std::string& extra_style = "");

/// One cell of the title block: its label above its value; `cols` 2 spans the block's width.
struct TitleCell {
  std::string label, value;
  int row = 0, col = 0, cols = 1;
};

/// The title block, bottom right of the sheet, five rows.
std::string title_block(const Layout& L, const std::vector<TitleCell>& cells);

}  // namespace spiralcool::sheet
