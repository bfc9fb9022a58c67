#pragma once
/// \file crease_split.h
/// A working surface cut where it turns from facing the draw direction to facing sideways more
/// tightly than the bender can follow: along the top edge of a box, a cover or a cup. A spiral
/// laid across such an edge has to climb the edge's offset (a cylinder of radius part radius +
/// l_m, often 10–16 mm) turn after turn at a slant, where no tube of 3 × OD bends; the channels a
/// tool shop bends there are one on the top and one round the walls. The cut runs where the
/// surface's normal is `angle_deg` from the draw direction, and only along stretches of that line
/// where the turn from top to wall is tighter than the bend radius: a dome, whose normal turns
/// slowly, stays whole.

#include <vector>

#include "core/geometry.h"
#include "core/mesh/mesh.h"

namespace spiralcool {

struct CreaseSplitOptions {
  Vec3 draw = Vec3::UnitZ();  ///< mould-opening direction
  double bend_radius_mm = 0;  ///< a turn from top to wall tighter than this is cut (0: no cut)
  /// The cut runs between faces either side of this angle from the draw direction (either sense:
  /// the core's surfaces face against it).
  double angle_deg = 45.0;
  /// The turn is measured across the band from `flat_deg` to 90° − flat_deg: its width over the
  /// angle it turns is the turn's radius.
  double flat_deg = 20.0;
  /// A connected stretch of the line is cut when at least this share of its length is tight.
  double min_tight_share = 0.5;
};

struct CreaseSplit {
  std::vector<Mesh> pieces;   ///< the surface's pieces after the cut, largest first
  double cut_length_mm = 0;   ///< length of the line cut
  double tight_line_mm = 0;   ///< length of the line where the turn is tighter than R
  double line_length_mm = 0;  ///< length of the whole line at angle_deg
};

/// Cuts `mesh` along its tight creases (see the file comment). A surface without one comes back
/// as its connected pieces, unchanged.
CreaseSplit split_at_creases(const Mesh& mesh, const CreaseSplitOptions& options);

}  // namespace spiralcool
