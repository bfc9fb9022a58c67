#include "core/surface/surface_pipeline.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <type_traits>

#include "core/errors.h"
#include "core/format.h"
#include "core/point_tree.h"
#include "core/stage_timer.h"
#include "core/surface/bare_pockets.h"
#include "core/surface/fermat.h"
#include "core/surface/ridge_pass.h"
#include "core/surface/ring_path.h"
#include "core/surface/rounded_levels.h"

namespace spiralcool {

const char* to_string(SpiralEnd end) {
  switch (end) {
    case SpiralEnd::kNoContour:
      return "surface narrower than the margin";
    case SpiralEnd::kInnermostContour:
      return "innermost contour";
    case SpiralEnd::kPeak:
      return "peak";
    case SpiralEnd::kFermatCentre:
      return "s-turn";
    case SpiralEnd::kMinRadius:
      return "minimum radius";
    case SpiralEnd::kRidge:
      return "ridge";
  }
  return "?";
}

namespace {

// The pipeline's own numbers, in pitches W where they scale with it.
/// Segments of one axis closer than this (mm) are taken to cross.
constexpr double kCrossingMm = 1e-3;
/// Coverage sampling while candidates are ranked, in sub-triangles per pitch: coarse, since only
/// their order matters.
constexpr double kRankingSamplesPerPitch = 6.0;
/// Coverage sampling of the surface as reported: fine enough for the 0.6·W band to about ±1 %.
constexpr double kReportSamplesPerPitch = 10.0;
/// Points farther apart than this along an axis count as on different turns: even the innermost
/// turn, about W/2 round the peak, is ≈ πW long, so a point's own stretch is never its neighbour.
constexpr double kTurnSeparationPitches = 3.0;
/// A candidate that misses its spacing or its coverage target scores this much lower per target
/// missed (a share, as the margins are): a near miss on both loses to a near miss on one.
constexpr double kMissedTarget = 0.05;
/// A disqualified candidate (failed drag, crossing, crowded turns) scores this much lower: more
/// than the whole range of the qualified ones' margins (−1.1 … 1).
constexpr double kDisqualified = 2.2;
/// Of a region's holes, at most this many (those nearest its outside) are taken as part of the
/// outside by the spiral round the holes.
constexpr size_t kRoundHolesMerged = 2;
/// A bare pocket's faces are at least this many pitches from the channel round it.
constexpr double kPocketMinClearancePitches = 0.5;
/// The winding field's plateau round the peak, where θ is left undefined.
constexpr double kWindingPlateauPitches = 0.25;
/// The two winding fields tried with fixed boundary: an even climb, and a lane change over 3W.
constexpr double kLaneChangePitches = 3.0;
/// A channel shorter than this once faired is none: its two legs would be most of its tube.
constexpr double kMinChannelPitches = 2.0;
/// A winding spiral shorter than this is no channel (the spiral of §3 would not find room either).
constexpr double kMinWindingLengthPitches = 2.0;

/// The fields a spiral and a Fermat double spiral share, copied into a channel axis.
template <class Result>
ChannelAxis axis_from(const Result& r) {
  ChannelAxis c;
  c.points = positions(r.points);
  c.bdm = r.bdm;
  c.length_mm = r.length_mm;
  c.end_value_mm = r.end_value_mm;
  c.area_inside_mm2 = r.area_inside_mm2;
  c.drag_failures = r.drag_failures;
  return c;
}

/// The standoff figures of an axis from its per-point distances off the surface.
void measure_standoff(ChannelAxis& a) {
  a.max_standoff_mm = 0;
  a.standoff_length_mm = 0;
  if (a.standoff_mm.size() != a.points.size()) {
    a.standoff_mm.clear();
    return;
  }
  for (size_t i = 0; i < a.points.size(); ++i) {
    if (a.standoff_mm[i] > a.max_standoff_mm) {
      a.max_standoff_mm = a.standoff_mm[i];
      a.max_standoff_at = a.points[i];
    }
    if (i > 0 && a.standoff_mm[i] > kStoodOffMm && a.standoff_mm[i - 1] > kStoodOffMm)
      a.standoff_length_mm += (a.points[i] - a.points[i - 1]).norm();
  }
}

/// One region's candidate channels, each made bendable — no stretch tighter than the bend radius
/// — and measured alike: spacing, crossings, turn gap and the region's coverage.
class RegionCandidates {
 public:
  /// `surface`: the mesh whose faces region.faces lists (the working surface, or a pocket).
  /// `round_holes`: also lay the spirals round the region's holes (add_round_holes).
  RegionCandidates(const Region& region, const SurfacePipelineOptions& o, const Mesh& surface,
                   bool round_holes)
      : region_(region),
        o_(o),
        surface_(surface),
        round_holes_(round_holes),
        W_(o.spiral.pitch_mm) {
    ranking_.radius_mm = o.coverage_radius * W_;
    ranking_.min_boundary_mm = 0.5 * W_;
    ranking_.resolution_mm = W_ / kRankingSamplesPerPitch;
  }

  /// The candidate farthest from failing its worse target (spacing or coverage), less a share for
  /// each target it misses; a failed drag or trace, an axis crossing itself or turns closer than
  /// the separation limit (or the tubes' gap) disqualify.
  double score(const ChannelAxis& a) const {
    const double spacing = a.spacing_share - o_.spacing_min_share;
    const double cover = a.coverage_share - o_.min_coverage;
    // Each target missed costs kMissedTarget more: of two near misses, the one that passes one of
    // its checks wins.
    const double margin = std::min(spacing, cover) -
                          kMissedTarget * ((spacing < 0 ? 1.0 : 0.0) + (cover < 0 ? 1.0 : 0.0));
    return margin - (disqualified(a) ? kDisqualified : 0.0);
  }

  /// The score of `a` with its coverage taken together with its pockets' channels: their
  /// spacing and separation pass by construction (pocket_channels).
  double score_with(const ChannelAxis& a, const std::vector<ChannelAxis>& pockets) const {
    if (pockets.empty()) return score(a);
    std::vector<std::vector<Vec3>> axes = {a.points};
    for (const ChannelAxis& p : pockets) axes.push_back(p.points);
    ChannelAxis both = a;
    both.coverage_share = coverage(region_.mesh.mesh, region_.bdm, axes, ranking_).share();
    return score(both);
  }

  /// A failed drag or trace, an axis crossing itself, or turns closer than the separation limit
  /// (or the tubes' gap).
  bool disqualified(const ChannelAxis& a) const {
    const bool crowded = a.turn_separation_mm < o_.min_separation() ||
                         (o_.min_turn_gap_mm > 0 && a.turn_separation_mm < o_.min_turn_gap_mm);
    return a.drag_failures > 0 || a.min_self_distance_mm < kCrossingMm || crowded;
  }

  /// How §3's spiral on the region ended (kNoContour before lay()).
  SpiralEnd spiral_end() const { return spiral_end_; }

  /// Every candidate the pattern and linking allow, measured.
  std::vector<ChannelAxis> lay() {
    std::vector<ChannelAxis> found;
    const Mesh& mesh = region_.mesh.mesh;
    // Candidates are laid first and then faired and measured side by side (flush): each on its
    // own, so the results are the same on any number of threads.
    std::vector<std::pair<ChannelAxis, const char*>> pending;
    if (o_.pattern == Pattern::kFermat) {
      auto add = [&](const FermatResult& f, const char* linking) {
        if (!f.made()) return;
        ChannelAxis a = axis_from(f);
        a.turns = f.turns;
        a.end = SpiralEnd::kFermatCentre;
        pending.emplace_back(std::move(a), linking);
      };
      if (o_.linking != Linking::kWinding)
        add(fermat(mesh, region_.bdm, o_.spiral), "fermat, drag");
      if (o_.linking != Linking::kDrag)
        add(winding_fermat(mesh, region_.bdm, o_.spiral), "fermat, winding");
      flush(pending, found);
      return found;
    }
    auto add = [&](const SpiralResult& s, const char* linking) {
      ChannelAxis a = axis_from(s);
      a.turns = s.turns();
      a.end = s.end;
      pending.emplace_back(std::move(a), linking);
    };
    // The ring path with a spur into the peak, and without one where that differs.
    auto add_rings = [&] {
      const SpiralResult s = ring_path(mesh, region_.bdm, o_.spiral);
      if (s.turns() > 0 && s.length_mm > kMinWindingLengthPitches * W_) add(s, "rings");
      RingPathOptions no_spur;
      no_spur.spur = false;
      const SpiralResult t = ring_path(mesh, region_.bdm, o_.spiral, no_spur);
      if (t.turns() > 0 && t.length_mm > kMinWindingLengthPitches * W_ &&
          t.length_mm != s.length_mm)
        add(t, "rings, no spur");
    };
    // Round a hole left uncut only a ring path runs; with kRings, everywhere.
    if (region_.rings || o_.linking == Linking::kRings) {
      add_rings();
      flush(pending, found);
      return found;
    }
    if (o_.linking != Linking::kWinding) {
      const SpiralResult s = spiral(mesh, region_.bdm, o_.spiral);
      spiral_end_ = s.end;
      if (!s.points.empty() && s.turns() > 0) add(s, "drag");
      if (o_.spiral.bend_radius_mm > 0) {
        std::optional<ChannelAxis> rounded = rounded_candidate();
        if (rounded) pending.emplace_back(std::move(*rounded), "drag, rounded levels");
      }
      if (round_holes_ && region_.holes_cut > 0) add_round_holes(pending);
      flush(pending, found);
    }
    // A region where §3's spiral finds no room (no contour loop longer than 2·W) is too small
    // for a channel, whichever linking lays it.
    const bool room = o_.linking == Linking::kWinding || !found.empty();
    // The winding field is tried only where §3's spiral misses a target: on round regions it
    // rarely does better, and its solve costs more than the whole spiral.
    const bool drag_passes = !found.empty() && score(found[0]) >= 0;
    if (o_.linking != Linking::kDrag && room && !drag_passes) {
      // Even climb and lane change share their matrix: one factorisation for both.
      WindingFieldOptions wo;
      wo.plateau_mm = kWindingPlateauPitches * W_;
      std::vector<WindingField> fields;
      try {
        fields = winding_fields(mesh, region_.bdm, wo, {0.0, kLaneChangePitches * W_});
        wo.fix_boundary = false;
        fields.push_back(winding_field(mesh, region_.bdm, wo));
      } catch (const DesignError&) {
        // A surface folded onto itself (a face lying back over its neighbours) makes the field's
        // Laplacian indefinite. Asked for by name, that is the answer; among the candidates it
        // is one fewer.
        if (o_.linking == Linking::kWinding) throw;
        fields.clear();
      }
      const char* names[] = {"winding, even climb", "winding, lane change",
                             "winding, free boundary"};
      for (size_t k = 0; k < fields.size(); ++k) {
        const SpiralResult s = winding_spiral(mesh, region_.bdm, fields[k], o_.spiral);
        if (s.turns() > 0 && s.length_mm > kMinWindingLengthPitches * W_) add(s, names[k]);
      }
      if (o_.linking == Linking::kBest) add_rings();
      flush(pending, found);
    }
    // A region with no channel yet, or narrower than a turn at the bender's radius, gets a pass
    // along its ridge as a candidate too.
    const double R = FairingOptions().margin * o_.spiral.bend_radius_mm;
    if (o_.linking == Linking::kBest && (found.empty() || region_.max_bdm_mm < R)) {
      const SpiralResult s = ridge_pass(mesh, region_.bdm, o_.spiral);
      if (s.turns() > 0) add(s, "ridge pass");
      flush(pending, found);
    }
    return found;
  }

 private:
  ChannelAxis measure(ChannelAxis a, const char* linking) const {
    a.linking = linking;
    const Mesh& mesh = region_.mesh.mesh;
    if (o_.spiral.bend_radius_mm > 0) {
      FairingOptions fo;
      fo.bend_radius_mm = o_.spiral.bend_radius_mm;
      fo.standoff = o_.standoff;
      FairingResult f = fair_axis(mesh, region_.bdm, *on_region_, a.points, fo);
      const bool ridge = a.end == SpiralEnd::kRidge;
      if (f.changed) {
        a.standoff_mm = std::move(f.standoff_mm);
        a.faired = true;
        a.points = std::move(f.points);
        a.bdm = std::move(f.bdm);
        a.fairing_shift_mm = f.max_shift_mm;
        a.fairing_shift_at = f.max_shift_at;
        a.fairing_cut_mm = f.cut_length_mm;
        a.fairing_cut_inlet_mm = f.cut_from_inlet_mm;
        if (f.cut) a.end = SpiralEnd::kMinRadius;
        a.length_mm = polyline_length(a.points);
        // Where the fairing dropped the inner end, what lies beyond the level the channel now
        // ends on is bare too, not only what lay inside the turn it was laid to (a ridge pass has
        // no inside: its bare ground shows in the coverage).
        if (f.cut_length_mm > 0 && !ridge && !a.bdm.empty()) {
          a.end_value_mm = a.bdm.back();
          a.area_inside_mm2 =
              std::max(a.area_inside_mm2, area_above(mesh, region_.bdm, a.end_value_mm));
        }
      }
    }
    measure_standoff(a);
    a.tightest_radius_mm = tightest_radius(a.points, FairingOptions().scale_mm);
    a.turn_separation_mm = min_turn_gap(a.points, kTurnSeparationPitches * W_);
    const auto spacing = neighbour_spacing(a.points, a.bdm, W_);
    a.spacing_share = spacing_share_within(a.points, spacing, W_, o_.spacing_tolerance);
    a.neighbour_share = neighbour_share(a.points, spacing);
    a.min_self_distance_mm = min_nonadjacent_distance(a.points);
    a.coverage_share = coverage(mesh, region_.bdm, {a.points}, ranking_).share();
    return a;
  }

  /// The candidates laid, faired and measured in parallel, appended to `found` in their order.
  void flush(std::vector<std::pair<ChannelAxis, const char*>>& pending,
             std::vector<ChannelAxis>& found) {
    if (o_.spiral.bend_radius_mm > 0 && !on_region_ && !pending.empty())
      on_region_ = std::make_unique<ClosestPointQuery>(region_.mesh.mesh);
    std::vector<ChannelAxis> done(pending.size());
    tbb::parallel_for(size_t(0), pending.size(), [&](size_t i) {
      done[i] = measure(std::move(pending[i].first), pending[i].second);
    });
    for (ChannelAxis& a : done)
      if (a.length_mm >= kMinChannelPitches * W_) found.push_back(std::move(a));
    pending.clear();
  }

  /// §3's spiral on the BDM's levels rounded to the bend radius: every turn bendable where the
  /// plain levels have corners, none given up but those with no room for the radius.
  std::optional<ChannelAxis> rounded_candidate() const {
    const Mesh& mesh = region_.mesh.mesh;
    RoundedLevelsOptions ro;
    ro.radius_mm = FairingOptions().margin * o_.spiral.bend_radius_mm;  // as the fairing aims
    const RoundedLevels rounded = rounded_levels(mesh, region_.bdm, ro);
    SpiralOptions so = o_.spiral;
    so.bend_radius_mm = 0;  // the levels are bendable in the surface; the fairing does the rest
    so.end_at_branch = true;
    const SpiralResult s = spiral(mesh, rounded.field, so);
    if (s.points.empty() || s.turns() == 0) return std::nullopt;
    ChannelAxis a = axis_from(s);
    // Measured on the region's own map, as every other candidate is.
    for (size_t i = 0; i < s.points.size(); ++i)
      a.bdm[i] = interpolate(mesh, region_.bdm, mesh.face_handle(s.points[i].face),
                             s.points[i].barycentric);
    a.turns = s.turns();
    a.end = s.end;
    return a;
  }

  /// §3's spiral round the region's holes rather than through the cuts that open them: laid on
  /// the distance to the region's outside alone, whose levels close round a hole as long as they
  /// pass it, it ends on the last level that does, and where it first comes within the margin of
  /// a hole (a pin's cut, a through hole). Uncut, no turn doubles back along a cut; the ground
  /// round the hole it leaves is the pockets' (bare_pockets.h). A hole near the outside would end
  /// it after a turn, so it is also laid with the holes nearest the outside taken as part of it
  /// (bays the turns wind round), up to kRoundHolesMerged of them; each also on the levels
  /// rounded to the bender.
  void add_round_holes(std::vector<std::pair<ChannelAxis, const char*>>& pending) const {
    const Submesh whole = extract_submesh(surface_, region_.faces);
    const Mesh& mesh = whole.mesh;
    const BoundaryLoops loops = boundary_loops(mesh);
    const int outside = loops.longest();
    if (loops.vertices.size() < 2 || outside < 0) return;
    BoundaryDistanceOptions bo;
    bo.refine = o_.refine;
    auto distance_from = [&](const std::vector<int>& sources) {
      std::vector<char> flag(mesh.n_vertices(), 0);
      for (int l : sources)
        for (int v : loops.vertices[l]) flag[v] = 1;
      bo.source_vertex = &flag;
      return boundary_distance(mesh, bo).distance;
    };
    // The holes, nearest the outside first (ties: loop order).
    const std::vector<double> from_outside = distance_from({outside});
    std::vector<std::pair<double, int>> holes;
    for (size_t l = 0; l < loops.vertices.size(); ++l) {
      if (static_cast<int>(l) == outside) continue;
      double nearest = std::numeric_limits<double>::infinity();
      for (int v : loops.vertices[l]) nearest = std::min(nearest, from_outside[v]);
      holes.emplace_back(nearest, static_cast<int>(l));
    }
    std::stable_sort(holes.begin(), holes.end());
    SpiralOptions so = o_.spiral;
    so.end_at_branch = true;
    so.end_at_open_level = true;
    so.finish_at_peak = false;  // no peak: a hole is there
    const double margin = so.margin();
    const size_t most = std::min<size_t>(kRoundHolesMerged, holes.size() - 1);
    for (size_t merged = 0; merged <= most; ++merged) {
      std::vector<int> outer = {outside}, inner;
      for (size_t h = 0; h < holes.size(); ++h)
        (h < merged ? outer : inner).push_back(holes[h].second);
      const std::vector<double> field = merged == 0 ? from_outside : distance_from(outer);
      const std::vector<double> from_holes = distance_from(inner);
      auto lay = [&](const std::vector<double>& levels, bool rounded) {
        SpiralOptions lo = so;
        if (rounded) lo.bend_radius_mm = 0;  // the levels are bendable; the fairing does the rest
        SpiralResult s;
        try {
          s = spiral(mesh, levels, lo);
        } catch (const DesignError&) {
          return;  // a field this one cannot lay: not a candidate
        }
        // Up to the first point within the margin of a hole left inside.
        size_t keep = 0;
        while (keep < s.points.size() &&
               interpolate(mesh, from_holes, mesh.face_handle(s.points[keep].face),
                           s.points[keep].barycentric) >= margin)
          ++keep;
        if (keep < 2) return;
        ChannelAxis a;
        for (size_t i = 0; i < keep; ++i) {
          a.points.push_back(s.points[i].position);
          // Measured on the region's own map, as every other candidate is: its faces are this
          // mesh's, in the same order.
          a.bdm.push_back(interpolate(region_.mesh.mesh, region_.bdm,
                                      region_.mesh.mesh.face_handle(s.points[i].face),
                                      s.points[i].barycentric));
        }
        a.length_mm = polyline_length(a.points);
        for (int t : s.turn_start) a.turns += static_cast<size_t>(t) < keep;
        a.end = keep < s.points.size() ? SpiralEnd::kInnermostContour : s.end;
        a.end_value_mm = a.bdm.back();
        a.area_inside_mm2 = area_above(region_.mesh.mesh, region_.bdm, a.end_value_mm);
        a.drag_failures = s.drag_failures;
        a.round_holes = true;
        if (a.turns > 0 && a.length_mm > kMinWindingLengthPitches * W_)
          pending.emplace_back(std::move(a), rounded ? "drag, rounded levels, round the holes"
                                                     : "drag, round the holes");
      };
      lay(field, false);
      if (o_.spiral.bend_radius_mm > 0) {
        RoundedLevelsOptions ro;
        ro.radius_mm = FairingOptions().margin * o_.spiral.bend_radius_mm;
        lay(rounded_levels(mesh, field, ro).field, true);
      }
    }
  }

  const Region& region_;
  const SurfacePipelineOptions& o_;
  const Mesh& surface_;
  bool round_holes_;
  SpiralEnd spiral_end_ = SpiralEnd::kNoContour;  // how §3's spiral ended
  double W_;
  CoverageOptions ranking_;
  std::unique_ptr<ClosestPointQuery> on_region_;  // built once, before the first fairing
};

/// Why a region got no channel, as its status names it, with the figures behind it.
void why_no_channel(RegionOutcome& out, const Region& region, SpiralEnd end,
                    const SurfacePipelineOptions& o) {
  const double margin = o.spiral.margin(), R = o.spiral.bend_radius_mm;
  const double width = 2.0 * region.max_bdm_mm;
  if (!region.omega_simple) {
    out.status = "not omega-simple";
    out.detail = "its contours still branch after the decomposition's bounds";
  } else if (region.max_bdm_mm < margin) {
    out.status = "narrower than the margin";
    out.detail = "widest " + short_number(width, 4) + " mm, the margin " + short_number(margin, 4) +
                 " mm from either side";
  } else if (end == SpiralEnd::kMinRadius) {
    out.status = "no bendable turn";
    out.detail = "widest " + short_number(width, 4) + " mm " +
                 (width < 2.0 * R ? "< 2 × the bend radius, " + short_number(2.0 * R, 4) +
                                        " mm: no turn fits at the bender's radius"
                                  : "≥ 2 × the bend radius, " + short_number(2.0 * R, 4) +
                                        " mm, but its outermost turn has a corner tighter than "
                                        "the bender");
  } else {
    out.status = "too small";
    out.detail = "no closed contour at the margin longer than two pitches";
  }
}

/// The decomposition's options as the pipeline's set them.
DecompositionOptions decomposition_options(const SurfacePipelineOptions& o) {
  DecompositionOptions dopt;
  dopt.omega_mm = o.spiral.pitch_mm;
  dopt.offset_mm = o.spiral.margin();
  dopt.refine = o.refine;
  dopt.max_depth = o.max_depth;
  dopt.max_regions = o.max_regions;
  dopt.ring_holes = o.pattern == Pattern::kSpiral &&
                    (o.linking == Linking::kBest || o.linking == Linking::kRings);
  return dopt;
}

/// Channels laid in the bare pockets `c` leaves in its region (bare_pockets.h): each pocket is
/// decomposed, and each of its ω-simple regions gets its best candidate — kept only when it
/// passes its own checks (qualified, its spacing held where it has turns), so that a pocket adds
/// cover and never a failure, and when it keeps the separation limit and the tubes' gap from `c`.
/// `pocket_area_mm2` gains the area of each region a channel was kept in.
std::vector<ChannelAxis> pocket_channels(const Region& region, const ChannelAxis& c,
                                         const SurfacePipelineOptions& o, double& pocket_area_mm2) {
  const double W = o.spiral.pitch_mm, margin = o.spiral.margin();
  BarePocketOptions po;
  // Bare this far from c and the margin in again: a pocket's channel lies about W from c.
  po.clearance_mm = std::max(W - margin, kPocketMinClearancePitches * W);
  po.min_depth_mm = po.clearance_mm + margin;
  po.min_area_mm2 = M_PI * W * W;  // a disk 2W across: a region that wide always gets a channel
  std::vector<ChannelAxis> out;
  if (c.points.empty()) return out;
  PointCloud cloud;
  cloud.pts = c.points;
  PointTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  const double limit = std::max(o.min_separation(), o.min_turn_gap_mm);
  for (const Mesh& pocket : bare_pockets(region.mesh.mesh, {c.points}, po)) {
    const DecompositionResult dec = decompose(pocket, decomposition_options(o));
    for (const Region& r : dec.regions) {
      if (!r.omega_simple) continue;
      // A pocket's holes are the parent's own ground round its holes, where the parent's turns
      // already run: a pocket's spiral through its cuts covers more of it, as built, than one
      // that ends where a hole comes near (the filleted box's cavity, 0.67 against 0.60).
      RegionCandidates candidates(r, o, pocket, false);
      const std::vector<ChannelAxis> found = candidates.lay();
      const ChannelAxis* best = nullptr;
      for (const ChannelAxis& a : found)
        if (!best || candidates.score(a) > candidates.score(*best)) best = &a;
      if (!best || candidates.disqualified(*best)) continue;
      if (best->turns >= 2 && best->spacing_share < o.spacing_min_share) continue;
      double nearest = std::numeric_limits<double>::infinity();
      for (const Vec3& p : best->points) nearest = std::min(nearest, nearest_squared(tree, p));
      if (std::sqrt(nearest) < limit) continue;
      out.push_back(*best);
      out.back().pocket = true;
      pocket_area_mm2 += r.area_mm2;
    }
  }
  return out;
}

/// Every region's outcome: the best of its candidates becomes its channel, numbered in region
/// order, followed by its pockets' channels; a region without a candidate, or not ω-simple, keeps
/// its whole area uncovered.
void lay_channels(SurfaceDesign& d, const Mesh& mesh, const SurfacePipelineOptions& o) {
  d.face_region.assign(mesh.n_faces(), 0);
  for (const Region& region : d.decomposition.regions) {
    RegionOutcome out;
    out.region = region.id;
    std::vector<ChannelAxis> found;
    std::optional<RegionCandidates> candidates;
    if (region.omega_simple) {
      candidates.emplace(region, o, mesh, o.round_holes);
      found = candidates->lay();
    }
    if (found.empty()) {
      why_no_channel(out, region, candidates ? candidates->spiral_end() : SpiralEnd::kNoContour, o);
      out.uncovered_area_mm2 = region.area_mm2;
      d.outcomes.push_back(out);
      continue;
    }
    // In a region with holes, the best spiral round the holes and the best other candidate compete
    // with the channels their bare pockets get, on what they cover together: the spiral round
    // the holes ends where a hole comes near and leaves the ground round it bare, where a spiral
    // through the cuts covers it itself. (Ranking every candidate so did worse as built: pocket
    // channels that the tubes then shorten.)
    std::vector<size_t> order;
    for (int family = 0; family < 2; ++family) {
      size_t best = found.size();
      for (size_t i = 0; i < found.size(); ++i) {
        if (found[i].round_holes != (family == 1)) continue;
        if (best == found.size() || candidates->score(found[i]) > candidates->score(found[best]))
          best = i;
      }
      if (best < found.size()) order.push_back(best);
    }
    if (!o.fill_pockets || order.size() < 2) {
      size_t best = order[0];
      for (size_t i : order)
        if (candidates->score(found[i]) > candidates->score(found[best])) best = i;
      order = {best};
    }
    std::vector<std::vector<ChannelAxis>> pocket_sets(order.size());
    std::vector<double> pocket_areas(order.size(), 0.0), scores(order.size());
    tbb::parallel_for(size_t(0), order.size(), [&](size_t k) {
      const ChannelAxis& a = found[order[k]];
      if (o.fill_pockets) pocket_sets[k] = pocket_channels(region, a, o, pocket_areas[k]);
      scores[k] = candidates->score_with(a, pocket_sets[k]);
    });
    size_t best = 0;
    for (size_t k = 1; k < order.size(); ++k)
      if (scores[k] > scores[best]) best = k;
    ChannelAxis c = found[order[best]];
    std::vector<ChannelAxis> pockets = std::move(pocket_sets[best]);
    const double pocket_area = pocket_areas[best];
    c.id = std::to_string(d.channels.size() + 1);
    c.region = region.id;
    out.channel = c.id;
    out.status = "channel";
    out.uncovered_area_mm2 = c.area_inside_mm2;
    for (int f : region.faces) d.face_region[f] = region.id;
    d.channels.push_back(std::move(c));
    if (!pockets.empty())
      out.uncovered_area_mm2 = std::max(0.0, out.uncovered_area_mm2 - pocket_area);
    for (ChannelAxis& p : pockets) {
      p.id = std::to_string(d.channels.size() + 1);
      p.region = region.id;
      out.pocket_channels.push_back(p.id);
      out.uncovered_area_mm2 += p.area_inside_mm2;
      d.channels.push_back(std::move(p));
    }
    d.outcomes.push_back(out);
  }
}

/// The surface's checks, in a fixed order: regions left not ω-simple, then per channel its turn
/// spacing, crossings, drag failures and turn gap, then the coverage.
std::vector<Check> surface_checks(const SurfaceDesign& d, const SurfacePipelineOptions& o) {
  std::vector<Check> checks;
  int not_simple = 0;
  for (const auto& r : d.decomposition.regions) not_simple += !r.omega_simple;
  checks.push_back(Check::at_most("regions_not_omega_simple", not_simple, 0));
  for (const auto& c : d.channels) {
    // Spacing between neighbouring turns needs two turns at least.
    if (c.turns >= 2)
      checks.push_back(
          Check::at_least("turn_spacing", c.spacing_share, o.spacing_min_share).on(c.id));
    // One measure of how close two turns come, held to two limits: the separation (W/2 by
    // default) always, the tubes' OD + gap where tubes are made.
    checks.push_back(
        Check::at_least("turn_separation_mm", c.turn_separation_mm, o.min_separation()).on(c.id));
    checks.push_back(Check::at_most("drag_failures", c.drag_failures, 0).on(c.id));
    if (o.min_turn_gap_mm > 0)
      checks.push_back(
          Check::at_least("turn_gap_mm", c.turn_separation_mm, o.min_turn_gap_mm).on(c.id));
  }
  checks.push_back(Check::at_least("coverage", d.coverage.share(), o.min_coverage));
  return checks;
}

/// Coverage as reported: sampled finely, within coverage_radius·W of an axis, where BDM > W/2.
CoverageOptions report_coverage_options(const SurfacePipelineOptions& o) {
  const double W = o.spiral.pitch_mm;
  CoverageOptions co;
  co.radius_mm = o.coverage_radius * W;
  co.min_boundary_mm = 0.5 * W;
  co.resolution_mm = W / kReportSamplesPerPitch;
  return co;
}

}  // namespace

SurfaceDesign design_surface(const Mesh& mesh, const SurfacePipelineOptions& o) {
  const double W = o.spiral.pitch_mm;
  if (!(W > 0)) throw InputError("pitch " + short_number(W) + " mm: must be > 0");
  if (!(o.min_separation() >= 0))
    throw InputError("minimum turn separation " + short_number(o.min_separation()) +
                     " mm: must be ≥ 0");
  SurfaceDesign d;
  StageTimer timer(d.timing_ms);
  d.area_mm2 = surface_area(mesh);

  BoundaryDistanceOptions bo;
  bo.refine = o.refine;
  d.bdm = boundary_distance(mesh, bo);
  if (!d.bdm.has_boundary)
    throw InputError("the surface is closed (no boundary loop); a working surface must be open");
  timer.lap("boundary_distance");

  DecompositionOptions dopt = decomposition_options(o);
  dopt.surface_bdm = &d.bdm.distance;
  d.decomposition = decompose(mesh, dopt);
  timer.lap("decomposition");

  lay_channels(d, mesh, o);
  timer.lap("spiral");

  std::vector<std::vector<Vec3>> axes;
  for (const auto& c : d.channels) axes.push_back(c.points);
  d.coverage = coverage(mesh, d.bdm.distance, axes, report_coverage_options(o));
  d.checks = surface_checks(d, o);
  timer.lap("checks");
  return d;
}

void shorten_channel(SurfaceDesign& d, const std::string& id, size_t from, size_t count,
                     const SurfacePipelineOptions& o) {
  for (ChannelAxis& a : d.channels) {
    if (a.id != id) continue;
    if (from == 0 && count == a.points.size()) return;
    auto keep = [&](auto& v) {
      if (v.size() == a.points.size())
        v = std::vector<typename std::decay_t<decltype(v)>::value_type>(v.begin() + from,
                                                                        v.begin() + from + count);
      else
        v.clear();
    };
    keep(a.bdm);
    keep(a.standoff_mm);
    a.points = std::vector<Vec3>(a.points.begin() + from, a.points.begin() + from + count);
    const double W = o.spiral.pitch_mm;
    a.length_mm = polyline_length(a.points);
    measure_standoff(a);
    a.tightest_radius_mm = tightest_radius(a.points, FairingOptions().scale_mm);
    a.turn_separation_mm = min_turn_gap(a.points, kTurnSeparationPitches * W);
    a.min_self_distance_mm = min_nonadjacent_distance(a.points);
    if (a.bdm.size() == a.points.size()) {
      const auto spacing = neighbour_spacing(a.points, a.bdm, W);
      a.spacing_share = spacing_share_within(a.points, spacing, W, o.spacing_tolerance);
      a.neighbour_share = neighbour_share(a.points, spacing);
    }
    // Its checks as surface_checks() made them, measured again (others, added by later stages,
    // stay as they are).
    for (Check& c : d.checks) {
      if (c.channel != id) continue;
      if (c.name == "turn_spacing")
        c = Check::at_least(c.name, a.spacing_share, c.limit).on(id);
      else if (c.name == "turn_separation_mm" || c.name == "turn_gap_mm")
        c = Check::at_least(c.name, a.turn_separation_mm, c.limit).on(id);
    }
    break;
  }
}

void measure_built_coverage(SurfaceDesign& d, const Mesh& mesh,
                            const std::vector<std::vector<Vec3>>& centre_lines,
                            const SurfacePipelineOptions& o) {
  d.coverage = coverage(mesh, d.bdm.distance, centre_lines, report_coverage_options(o));
  for (Check& c : d.checks)
    if (c.name == "coverage" && c.channel.empty())
      c = Check::at_least("coverage", d.coverage.share(), o.min_coverage);
}

}  // namespace spiralcool
