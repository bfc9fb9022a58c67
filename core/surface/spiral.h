#pragma once
/// \file spiral.h
/// One evenly spaced spiral on an ω-simple surface (paper §3): iso-contours of the
/// boundary-distance map at m + i·W, linked turn by turn from the outside in by dragging samples
/// across the triangles (§3.2), so that every spiral point lies on the mesh at BDM value m + (i +
/// j/n)·W.

#include <optional>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool {

/// A point on a mesh face: barycentric coordinates relative to the corners in mesh.fv_range order.
struct SurfacePoint {
  int face = -1;
  Vec3 barycentric = Vec3::Zero();
  Vec3 position = Vec3::Zero();  ///< the same point in space (mm)
};

struct SpiralOptions {
  double pitch_mm = 20.0;           ///< W: distance between neighbouring turns (mm)
  std::optional<double> margin_mm;  ///< m: BDM value of the outermost turn (mm); none: W / 2
  double bend_radius_mm =
      0.0;  ///< stop before a turn whose radius of curvature falls below this (mm); 0 = no limit
  /// After the innermost contour, a last partial turn towards the peak of the BDM (same pitch), so
  /// the middle of the region is covered; false: end on the innermost contour as the paper does.
  bool finish_at_peak = true;
  /// Turn fractions carried from each contour to the next by closest points, so neighbouring turns
  /// stay W apart on contours of any shape; false: the paper's fraction j/n of uniform arc-length
  /// samples on every contour, which keeps W only where consecutive contours are scaled copies.
  bool align_turns = false;
  int min_samples_per_turn = 72;  ///< n = max(this, |C_i| / l_avg) samples per turn (paper: 72)
  std::optional<Vec3>
      start_near;  ///< inlet: the point of the outermost contour nearest this; default: largest x
  const std::vector<char>* face_mask = nullptr;  ///< restrict to faces with a non-zero flag
  /// The second arm of a Fermat spiral: turn i starts on its contour half the contour's length past
  /// the point nearest (*opposite_of)[i] (the first arm's turn starts), instead of at the point
  /// nearest the previous turn's start.
  const std::vector<Vec3>* opposite_of = nullptr;
  /// Extra loops of a level around islands lower than this above it are ignored (BDM ripples);
  /// none: W / 4, the decomposition's rule (DecompositionOptions::min_height_fraction).
  std::optional<double> min_island_height_mm;
  /// At a level with more than one real loop the spiral ends on the level before it, instead of
  /// refusing the surface (a field other than the BDM may branch where the BDM does not).
  bool end_at_branch = false;
  /// At a level that reaches the boundary (a field measured from part of it, such as the distance
  /// to a region's outside across a hole) the spiral ends on the level before it, instead of
  /// refusing the field.
  bool end_at_open_level = false;
  /// The margin as used: margin_mm, or W / 2.
  double margin() const { return margin_mm.value_or(0.5 * pitch_mm); }
  /// The island height as used: min_island_height_mm, or W / 4.
  double min_island_height() const { return min_island_height_mm.value_or(0.25 * pitch_mm); }
};

enum class SpiralEnd {
  kNoContour,         ///< the surface is narrower than the margin: no turn at all
  kInnermostContour,  ///< the next contour vanished
  kMinRadius,         ///< the next turn would be tighter than bend_radius_mm
  kPeak,              ///< a last, partial turn ran from the innermost contour up to the peak
  kFermatCentre,      ///< a Fermat double spiral: both arms end on one contour, joined by an S-turn
  kRidge,             ///< a pass along the region's ridge, from end to end (ridge_pass.h)
};

struct SpiralResult {
  std::vector<SurfacePoint> points;  ///< the axis from the outside in (inlet first)
  std::vector<double> bdm;           ///< BDM value at each point (mm)
  std::vector<int> turn_start;       ///< index in `points` of the first point of each turn
  double length_mm = 0;              ///< polyline length
  double end_value_mm = 0;           ///< BDM value where the spiral ends
  double area_inside_mm2 = 0;        ///< area of the surface inside the last turn (BDM > end value)
  double min_turn_radius_mm = 0;     ///< tightest radius of curvature over the turns kept
  SpiralEnd end = SpiralEnd::kNoContour;
  int drag_failures = 0;  ///< samples whose dragging could not reach its target (should be 0)
  bool ring = false;      ///< only C_0 exists: the axis is C_0 once round, open by one pitch
  int turns() const { return static_cast<int>(turn_start.size()); }
};

/// Spiral between the iso-contours C_i = {BDM = m + i·W} of an ω-simple surface (§3.1–3.2).
///
/// Starting at s0 on C_0 and its closest point s0ʳ on C_1, both contours are sampled with n points
/// each from those starts; sample j of C_i is dragged towards sample j of C_(i+1) until it reaches
/// BDM m + (i + j/n)·W, each step inside one face along the plane through the point spanned by the
/// direction to the dragger and the face normal (Eq. 6–8). Turn i+1 starts where turn i ends.
///
/// \param bdm per-vertex boundary distance (boundary_distance()).
/// \throw InputError for a non-positive pitch or a field of the wrong size.
/// \throw DesignError when a contour level has more than one loop (the surface is not ω-simple
///        at these levels); the message names the level and the loop count.
SpiralResult spiral(const Mesh& mesh, const std::vector<double>& bdm, const SpiralOptions& options);

/// The positions of surface points, in order: an axis as a polyline.
std::vector<Vec3> positions(const std::vector<SurfacePoint>& points);

/// Tightest radius (mm) of the circle through points j−q, j, j+q of pts[from, to), with q = 1/12 of
/// the stretch (≈ 30° on a turn); +inf on a straight stretch.
double min_circle_radius(const std::vector<SurfacePoint>& pts, size_t from, size_t to);

/// Index of the first point j in pts[from + q, to − q) whose circle through j − q, j, j + q is
/// tighter than bend_radius_mm — where a turn stops being bendable — or `to` when there is none.
size_t first_tighter_than(const std::vector<SurfacePoint>& pts, size_t from, size_t to, size_t q,
                          double bend_radius_mm);

/// Barycentric coordinates of p with respect to face f's corners (mesh.fv_range order), for a point
/// on or very near the face; clamped to the triangle.
Vec3 barycentric_in_face(const Mesh& mesh, OpenMesh::FaceHandle f, const Vec3& p);

}  // namespace spiralcool
