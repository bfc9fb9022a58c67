#pragma once
/// \file surface_pipeline.h
/// The stages that run on one working surface, strung together: boundary-distance map,
/// decomposition into ω-simple regions (holes cut open), one spiral per region, and the measures of
/// the result. `spiralcool spiral` and later
/// `spiralcool run` call this once per surface; the CLI only reads options and writes files.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/check.h"
#include "core/mesh/mesh.h"
#include "core/surface/axis_fairing.h"
#include "core/surface/axis_quality.h"
#include "core/surface/boundary_distance.h"
#include "core/surface/contours.h"
#include "core/surface/decomposition.h"
#include "core/surface/spiral.h"
#include "core/surface/winding_spiral.h"

namespace spiralcool {

/// The channel laid in each region.
enum class Pattern {
  kSpiral,  ///< one spiral from the boundary in (paper §3)
  kFermat,  ///< in–out double spiral, both ends on the region's outermost contour
};

/// How a spiral's turns are laid between the contours.
enum class Linking {
  kDrag,     ///< §3.2: arc-length fractions of each contour, dragged across (spiral())
  kWinding,  ///< level set of u − W·θ, θ a winding field (winding_spiral())
  kRings,    ///< contour loops joined by lane changes, round a hole left uncut (ring_path())
  kBest,     ///< all, per region; the one with the better spacing share is kept
};

struct SurfacePipelineOptions {
  Pattern pattern = Pattern::kSpiral;
  Linking linking = Linking::kBest;
  int refine = 3;                   ///< k of the BDM graph
  int max_depth = 16;               ///< decomposition bound: generations of splitting
  int max_regions = 512;            ///< decomposition bound: regions
  SpiralOptions spiral;             ///< pitch, margin, minimum radius
  double coverage_radius = 0.6;     ///< covered within this many pitches of an axis
  double spacing_tolerance = 0.1;   ///< spacing check: within pitch·(1 ± this)…
  double spacing_min_share = 0.95;  ///< …over at least this share of the length
  double min_coverage = 0.9;        ///< coverage check: share of the area with BDM > W/2
  /// Turns of one channel at least this far apart (mm): the smallest distance between points of
  /// its axis more than 3·W apart along it (min_turn_gap). A candidate that comes closer is passed
  /// over, and the check `turn_separation_mm` reports it. None: W / 2.
  std::optional<double> min_separation_mm;
  /// The same measure held to the tubes (OD + gap; 0: not checked), by the check `turn_gap_mm`;
  /// a candidate below it is passed over too.
  double min_turn_gap_mm = 0;
  /// Where a channel may leave the surface, outward, to stay bendable (none: it stays on it).
  StandoffRoom standoff;
  /// Lay channels in the bare pockets a region's channel leaves (bare_pockets.h), each the pitch
  /// from it.
  bool fill_pockets = true;
  /// Also lay a holed region's spiral round its holes, on the distance to its outside, ended
  /// where it first comes within the margin of a hole (docs/bare-pockets.md), beside the spirals
  /// through the cuts that open the holes.
  bool round_holes = true;
  /// The separation limit as used: min_separation_mm, or W / 2.
  double min_separation() const { return min_separation_mm.value_or(0.5 * spiral.pitch_mm); }
};

/// One channel axis on the surface.
struct ChannelAxis {
  std::string id;            ///< "1", "2", … on a bare surface
  int region = 1;            ///< region id (from 1) on its surface
  std::vector<Vec3> points;  ///< inlet first (mm)
  std::vector<double> bdm;   ///< BDM value at each point (mm)
  double length_mm = 0;
  int turns = 0;
  double end_value_mm = 0;     ///< BDM where the spiral ends
  double area_inside_mm2 = 0;  ///< area inside the last turn, left without channel
  SpiralEnd end = SpiralEnd::kNoContour;
  double spacing_share = 0;    ///< of the length with a neighbouring turn: share within tolerance
  double neighbour_share = 0;  ///< share of the length that has a neighbouring turn         ///<
                               ///< share of the length with neighbour spacing within tolerance
  double min_self_distance_mm = 0;  ///< smallest distance between non-adjacent segments
  bool round_holes =
      false;            ///< laid round its region's holes (SurfacePipelineOptions::round_holes)
  std::string linking;  ///< how its turns were laid: "drag", "winding, fixed boundary", "winding,
                        ///< free boundary", "fermat"
  double coverage_share = 0;  ///< of its region (own BDM > W/2): share within 0.6·W of the axis
  int drag_failures = 0;
  bool faired = false;          ///< moved to stay above the minimum radius (axis_fairing.h)
  double fairing_shift_mm = 0;  ///< largest move of a point from the spiral as laid
  Vec3 fairing_shift_at = Vec3::Zero();
  double fairing_cut_mm = 0;        ///< length dropped at the outlet end: no bendable way through
  double fairing_cut_inlet_mm = 0;  ///< and at the inlet end
  /// The one radius gauge of the report: the tightest circle through points 4 mm either side along
  /// the axis as written (tightest_radius(), what the fairing holds to the bend radius).
  double tightest_radius_mm = 0;
  /// Closest approach of two turns: the smallest distance between points more than 3·W apart
  /// along the axis (min_turn_gap); held to min_separation() and to min_turn_gap_mm.
  double turn_separation_mm = 0;
  /// Per point: distance off the working surface, outward (0 on it; empty: nowhere off it).
  std::vector<double> standoff_mm;
  double max_standoff_mm = 0;  ///< the largest of them
  Vec3 max_standoff_at = Vec3::Zero();
  double standoff_length_mm = 0;  ///< length of axis more than kStoodOffMm off the surface
  /// Laid in a bare pocket its region's first channel left (bare_pockets.h), not in the region's
  /// own decomposition.
  bool pocket = false;
};

/// An axis point this far (mm) off its working surface counts as stood off in the report.
constexpr double kStoodOffMm = 0.5;

/// What became of one region of the decomposition.
struct RegionOutcome {
  int region = 0;       ///< id, as in DecompositionResult::regions
  std::string channel;  ///< its channel's id, empty when it has none
  /// "channel", or why it has none: "no bendable turn", "narrower than the margin", "too small"
  /// (its outermost contour is shorter than two pitches), "not omega-simple".
  std::string status;
  std::string detail;  ///< the figures behind a status other than "channel"
  /// The channels laid in the bare pockets its channel left, in the order laid.
  std::vector<std::string> pocket_channels;
  /// Inside the last turn and in no pocket with a channel, plus what the pockets' channels leave
  /// inside their own last turns; or the whole region without channel.
  double uncovered_area_mm2 = 0;
};

struct SurfaceDesign {
  BoundaryDistanceResult bdm;           ///< of the whole surface, from its own boundary
  DecompositionResult decomposition;    ///< regions, each with its own mesh and BDM
  std::vector<RegionOutcome> outcomes;  ///< per region, in region order
  std::vector<int> face_region;  ///< per face: region id from 1, 0 = no channel covers its region
  std::vector<ChannelAxis> channels;
  CoverageResult coverage;  ///< area with BDM > W/2 within coverage_radius·W of an axis
  double area_mm2 = 0;
  std::vector<Check> checks;                ///< every check, in a fixed order
  std::map<std::string, double> timing_ms;  ///< wall time per stage
};

/// Runs the surface stages: every region of the decomposition gets one spiral, unless no turn fits
/// in it (reported with its area) or it could not be made ω-simple within the bounds.
/// \throw InputError for a closed surface or invalid options.
SurfaceDesign design_surface(const Mesh& mesh, const SurfacePipelineOptions& options);

/// The surface's coverage measured again on its channels as built — `centre_lines`, each channel's
/// tube centre line with its legs, without what was shortened for them — and its coverage check
/// with it: the legs' roots still cool the surface they rise from, a dropped end does not.
void measure_built_coverage(SurfaceDesign& design, const Mesh& mesh,
                            const std::vector<std::vector<Vec3>>& centre_lines,
                            const SurfacePipelineOptions& options);

/// A channel of the design kept only from point `from` for `count` points (the bending stage
/// shortened its ends for its legs): its figures — length, tightest radius, turn separation,
/// spacing shares, closest approach, standoff — measured again on what is left, and the surface's
/// checks of it (turn spacing, separation, gap) renewed, so that the report describes the axis
/// written. The coverage is measured again by measure_built_coverage().
/// \pre `id` names a channel of the design; from + count ≤ its points; count ≥ 2.
void shorten_channel(SurfaceDesign& design, const std::string& id, size_t from, size_t count,
                     const SurfacePipelineOptions& options);

/// Text for a SpiralEnd, as written in reports.
const char* to_string(SpiralEnd end);

}  // namespace spiralcool
