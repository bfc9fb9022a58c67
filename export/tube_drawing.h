#pragma once
/// \file tube_drawing.h
/// drawings/<channel>.svg: one tube's shop drawing, first-angle projection, in millimetres on an
/// A3 (or A4) landscape sheet. Sheet 1 holds the front, left side, top and isometric views (their
/// lines made by OpenCASCADE's hidden-line removal, step/tube_views.h, handed in as polylines), the
/// bend numbers, the overall dimensions, the tube's data and the title block; the sheets after it
/// hold the LRA and machine tables, one row per bend. No date or time: reruns give the same bytes.
/// docs/drawings.md says how to read one.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "bending/machine_table.h"
#include "bending/tube_path.h"

namespace spiralcool {

/// One view's axes: looking along −toward_viewer; x along `right`, y along toward_viewer × right.
struct DrawingAxes {
  std::string name;  ///< "FRONT", "LEFT SIDE", "TOP", "ISOMETRIC"
  Vec3 toward_viewer = Vec3::UnitZ();
  Vec3 right = Vec3::UnitX();
};

/// The four views of a drawing, in the order tube_drawing_svg takes them: front (looking along
/// +Y), left side (first angle: drawn right of the front, looking along +X), top (drawn below the
/// front, looking along −Z) and isometric (from +X, −Y, +Z).
std::vector<DrawingAxes> drawing_views();

using DrawingPolyline = std::vector<Eigen::Vector2d>;

struct DrawingView {
  DrawingAxes axes;
  std::vector<DrawingPolyline> visible, smooth, hidden;  ///< 2D in the view's axes (mm)
};

struct TubeDrawing {
  std::string channel, part, job, tool;  ///< title block: tool = "SpiralCool 0.1.0"
  double od_mm = 12, wall_mm = 1;
  std::string material, process;  ///< "Cu-DHP R220", "freeform"
  TubePath path;                  ///< XYZR, legs included
  LraTable lra;
  MachineTable machine;
  double max_deviation_mm = 0;
  std::vector<DrawingView> views;  ///< drawing_views() order, with their lines
};

struct TubeDrawingOptions {
  bool a4 = false;              ///< A4 landscape instead of A3
  size_t max_bend_labels = 48;  ///< beyond this, every k-th bend is numbered on the views
};

/// The drawing's sheets as SVG texts: sheet 1 the views, then the table sheets.
/// \throw ExportError when the views are not the four of drawing_views().
std::vector<std::string> tube_drawing_svg(const TubeDrawing& drawing,
                                          const TubeDrawingOptions& options = {});

}  // namespace spiralcool
