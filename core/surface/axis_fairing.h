#pragma once
/// \file axis_fairing.h
/// A channel axis made bendable: no stretch of it tighter than the bender's smallest radius, every
/// point still on the working surface. Iso-contours have corners where the region's boundary has
/// them (a rectangle's inner contours are rectangles), winding spirals change lanes in S-bends, and
/// the mesh leaves kinks an edge long; none of these can be bent in copper at 3 × OD. The axis is
/// the smoothing spline that stays nearest to it, stiffened only where it is too tight, and
/// projected back onto the surface — corners become fillets, and straight stretches keep their
/// place. The shift from the laid axis is reported, so the designer sees what bending cost.

#include <vector>

#include "core/geometry.h"
#include "core/mesh/closest_point.h"
#include "core/mesh/mesh.h"

namespace spiralcool {

/// Where an axis may leave its working surface: outward, away from the part, never towards it.
/// The working surface is the part's offset, its faces facing away from the part (as the offset
/// and the mould halves make them); a point is lifted along the normal by 0 … max_mm, never
/// below the surface. Inactive (max_mm = 0), every point is put back on the surface — a surface
/// handed over on its own says nothing of where its part lies.
struct StandoffRoom {
  double max_mm = 0;  ///< farthest a point may stand off outward
  bool active() const { return max_mm > 0; }
};

struct FairingOptions {
  double bend_radius_mm =
      0;                 ///< no circle through points scale_mm apart tighter than this (0: off)
  double margin = 1.08;  ///< aims this much looser, so arcs fitted later keep above min_radius
  double step_mm = 1.0;  ///< the faired axis is sampled at this spacing
  /// Radius measured by the circle through points this far either side: a bend is a bend over its
  /// arc, and a tube is fitted to its axis within a tolerance; what turns tightly over less is
  /// the mesh's, taken out by the denoise.
  double scale_mm = 8.0;
  /// Where an axis is faired, every point is smoothed over at least this length: wiggles shorter
  /// than about 2π × this (the faceted surface's, an edge or two long), which the radius at
  /// scale_mm cannot see, would make the tube's fit follow them in bends tighter than the bender.
  double denoise_mm = 3.0;
  int max_iterations = 40;  ///< each stiffens the tight stretches further (smoothing × 1.5)
  /// Smoothing reaches at most this many min_radius along the axis: enough to round a U-turn,
  /// not so much that a whole spiral turn is pulled straight across its region.
  double max_length_radii = 1.2;
  StandoffRoom standoff;
};

struct FairingResult {
  std::vector<Vec3> points;  ///< on the surface, inlet first
  std::vector<double> bdm;   ///< BDM interpolated at each point
  bool changed = false;      ///< false: the axis was bendable as laid and is returned as it was
  double max_shift_mm = 0;   ///< largest move of a point from where it was on the laid axis
  Vec3 max_shift_at = Vec3::Zero();
  /// Tightest circle radius left (at scale_mm); ≥ bend_radius_mm unless the iterations ran out.
  double tightest_radius_mm = 0;
  int iterations = 0;
  /// Where smoothing within its reach could not make a stretch bendable — a turn too narrow for
  /// the radius, the spiral's innermost end — the stretch is dropped, and `points` is the longest
  /// bendable run that is left.
  bool cut = false;
  double cut_from_inlet_mm = 0;  ///< length of the laid axis dropped before the run
  double cut_length_mm = 0;      ///< and after it, at the outlet end
  /// Per point: how far it lies outside the working surface, dist(point, part) − depth (0 on the
  /// surface and without a standoff room).
  std::vector<double> standoff_mm;
};

/// The tightest radius of the circle through points scale_mm either side along the polyline
/// (infinite on a straight line). Measured the way fair_axis() holds it.
double tightest_radius(const std::vector<Vec3>& axis, double scale_mm);

/// Fairs `axis` (on `mesh`, whose per-vertex BDM is `bdm`) so that no stretch is tighter than
/// options.bend_radius_mm. `surface` must be built on `mesh`.
FairingResult fair_axis(const Mesh& mesh, const std::vector<double>& bdm,
                        const ClosestPointQuery& surface, const std::vector<Vec3>& axis,
                        const FairingOptions& options);

}  // namespace spiralcool
