#pragma once
/// \file rounded_levels.h
/// The boundary-distance map with every level rounded to the bender's radius. A spiral's turns
/// follow the BDM's iso-contours, and those keep the corners of the region's outline (a
/// rectangle's inner contours are rectangles, sharper the farther in); copper bends no tighter
/// than its radius R. The opening of a level's superlevel set by a disk of radius R (erode, then
/// dilate) rounds its convex corners to R and keeps its straight stretches where they are. Flat
/// morphology commutes with thresholds, so one field does it for every level at once:
///   rounded = ball_max(ball_min(bdm)),
/// each a filter over geodesic balls of radius R. Neighbouring levels stay at least a pitch apart
/// (two fillets of one radius, a pitch apart along their straights, are never nearer), so turns
/// laid on the rounded levels are bendable and evenly spaced at once; a level with no room for a
/// disk of radius R vanishes, and the spiral ends there (the rounded map peaks about R below the
/// BDM). Concave corners (a notch, an L's reflex corner) are left to the fairing: their closing
/// needs the world outside the region, which a region's mesh does not hold.

#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool {

struct RoundedLevelsOptions {
  double radius_mm = 0;  ///< R: no level turns tighter than this within the surface (0: as given)
  /// Share of the BDM mixed back into the opened map, so that its plateau round the peak still
  /// rises to one point; the fillets come out this share tighter than R.
  double bdm_share = 0.1;
};

struct RoundedLevels {
  std::vector<double> field;  ///< per vertex: the rounded map (≤ the BDM where it was cut)
  double max_mm = 0;          ///< its largest value: the BDM's peak less about R
};

/// Largest value of `field` over the vertices within geodesic distance radius_mm of each vertex
/// (distance along the mesh's edges and the diagonals across its edges' two faces). Vertices with
/// a non-finite value neither give nor take one.
std::vector<double> ball_max(const Mesh& mesh, const std::vector<double>& field, double radius_mm);

/// Smallest value of `field` over the same balls.
std::vector<double> ball_min(const Mesh& mesh, const std::vector<double>& field, double radius_mm);

/// The BDM opened by geodesic disks of radius options.radius_mm (see the file comment). `bdm` is
/// per vertex of `mesh`.
RoundedLevels rounded_levels(const Mesh& mesh, const std::vector<double>& bdm,
                             const RoundedLevelsOptions& options);

}  // namespace spiralcool
