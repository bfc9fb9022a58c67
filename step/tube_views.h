#pragma once
/// \file tube_views.h
/// A tube's orthographic views for its shop drawing, by OpenCASCADE's mesh-based hidden-line
/// removal (HLRBRep_PolyAlgo): the visible outlines and end circles, the smooth edges where a bend
/// meets a straight (its tangent points), and the hidden lines. Plain 2D polylines out, the
/// removal's segments chained into lines; OpenCASCADE's headers stay in tube_views.cpp.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "bending/tube_path.h"

namespace spiralcool {

/// One view, looking along −toward_viewer. Its 2D x runs along `right`, its y along
/// toward_viewer × right (mm, the model's origin at (0, 0)).
struct ViewAxes {
  Vec3 toward_viewer = Vec3::UnitZ();
  Vec3 right = Vec3::UnitX();  ///< square to toward_viewer
};

using Polyline2 = std::vector<Eigen::Vector2d>;

struct HiddenLineView {
  std::vector<Polyline2> visible;  ///< outlines and end circles in sight
  std::vector<Polyline2> smooth;   ///< tangent edges in sight: where each bend begins and ends
  std::vector<Polyline2> hidden;   ///< outlines and edges behind the tube itself
};

struct HiddenLineOptions {
  double mesh_deflection_mm = 0.1;  ///< the tube's mesh: chord height, mm
  double mesh_angle_rad = 0.3;      ///< the tube's mesh: angle between neighbouring chords
  double deflection_mm = 0.05;      ///< chord height of any curved result edge
  double angle_rad = 0.1;           ///< angle between neighbouring chords of such an edge
};

/// One tube to draw.
struct ViewedTube {
  TubePath path;
  double od_mm = 12, wall_mm = 1;
};

struct TubeViews {
  std::vector<HiddenLineView> views;  ///< one per view asked, in order; empty with a problem
  std::string problem;                ///< why not: the tube cannot be made, or the removal failed
};

/// Pieces joined end to end into longest lines: two pieces join where their ends lie within
/// tolerance_mm and no third end does; at a branch or a lone end a line stops. Reversed pieces are
/// turned round. Every piece of two or more points is in exactly one line; the order depends
/// only on the input's.
std::vector<Polyline2> chain_polylines(std::vector<Polyline2> pieces, double tolerance_mm);

/// The views of each tube, one per entry of `views`, in order. Tube and view pairs run in
/// parallel, each on a solid of its own; the result does not depend on the thread count.
std::vector<TubeViews> tube_views(const std::vector<ViewedTube>& tubes,
                                  const std::vector<ViewAxes>& views,
                                  const HiddenLineOptions& options = {});

}  // namespace spiralcool
