#pragma once
/// \file surface_map.h
/// maps/<surface>.svg: one working surface as a picture, two orthographic views side by side —
/// "top", looking along the draw direction from its + side, and "side", looking across it — with
/// the faces coloured by boundary distance (viridis, a colour bar in mm beside), the outlines of
/// the regions, the channel axes (stretches that stand off the surface drawn thick and warm), the
/// places where a check failed, a scale bar, the surface's name and the view labels.
/// docs/maps.md says how to read it.
///
/// The bytes depend on the inputs alone: fixed number formats, no date, one thread, stable sorts.

#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool {

/// The working surface to draw. The pointers are borrowed for the call.
struct MapSurface {
  std::string name;                               ///< the title: "cavity", "core-2", "surface"
  const Mesh* mesh = nullptr;                     ///< #V vertices, #F faces (mm)
  const std::vector<double>* bdm = nullptr;       ///< #V boundary distances (mm)
  const std::vector<int>* face_region = nullptr;  ///< #F region ids, 0 = no channel; null: none
};

/// A failed check's place on a channel, drawn as a small red circle with its label.
struct MapMark {
  Vec3 at = Vec3::Zero();  ///< mm
  std::string label;       ///< short: the check's name, e.g. "tube_min_clr"
};

/// One channel's centre line.
struct MapChannel {
  std::string id;            ///< written at the inlet
  std::vector<Vec3> points;  ///< inlet first (mm)
  /// Per point: how far the line stands off the working surface (mm); empty: it lies on it.
  std::vector<double> standoff_mm;
  std::vector<MapMark> marks;
};

struct MapOptions {
  Vec3 draw = Vec3::UnitZ();  ///< draw direction: the top view looks along −draw (any length)
  double width_px = 1600;     ///< width of the whole picture (px); the height follows the part
  double max_view_height_px = 900;  ///< the views are scaled down to stay below this height (px)
  double standoff_limit_mm = 0.5;   ///< stretches standing off more are drawn thick and warm
  bool cull_hidden = true;  ///< leave out faces that other faces hide wholly (smaller files)
  /// What the colours carry, for the colour bar and the caption: the boundary distance in mm, or
  /// another per-vertex value (the Eq. 1 map: "mold temperature difference", "°C").
  std::string value_name = "boundary distance", value_unit = "mm";
};

/// The picture's SVG text. Both views share one scale (px per mm). Faces are painted back to
/// front by the depth of their centroid along the view (ties by face index), one `<path>` each,
/// in tenths of a pixel (integers in a group scaled by 0.1; a run of faces of one colour shares a
/// group that names it); everything else has one decimal. A depth buffer of the faces decides
/// what lies behind the surface: faces it hides wholly are left out (cull_hidden), outlines there
/// are left out, channel stretches there are drawn thin and dashed.
/// \pre a mesh with at least one face; bdm of #V values; face_region (when given) of #F values;
/// every standoff_mm empty or of one value per point; draw finite and not zero.
/// \throw ExportError when a precondition does not hold (a SpiralCool bug, not the user's input).
std::string surface_map_svg(const MapSurface& surface, const std::vector<MapChannel>& channels,
                            const MapOptions& options = {});

}  // namespace spiralcool
