#pragma once
/// \file tube_views.h
/// A tube's orthographic views for its shop drawing, by OpenCASCADE's exact hidden-line removal
/// (HLRBRep_Algo): the visible outlines and end circles, the smooth edges where a bend meets a
/// straight (its tangent points), and the hidden lines. Plain 2D polylines out; OpenCASCADE's
/// headers stay in tube_views.cpp.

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
  double deflection_mm = 0.05;  ///< chord height of the polylines
  double angle_rad = 0.1;       ///< angle between neighbouring chords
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

/// The views of each tube, one per entry of `views`, in order. Tube and view pairs run in
/// parallel, each on a solid of its own; the result does not depend on the thread count.
std::vector<TubeViews> tube_views(const std::vector<ViewedTube>& tubes,
                                  const std::vector<ViewAxes>& views,
                                  const HiddenLineOptions& options = {});

}  // namespace spiralcool
