#include "core/mold/part_pipeline.h"

#include <tbb/parallel_for.h>

#include <atomic>
#include <limits>

#include "core/errors.h"
#include "core/format.h"
#include "core/mesh/closest_point.h"
#include "core/mesh/submesh.h"
#include "core/mold/crease_split.h"
#include "core/stage_timer.h"
#include "core/surface/axis_fairing.h"

namespace spiralcool {

namespace {

/// Default room to stand off, in bend radii: a 90° corner, the sharpest a part usually has, needs
/// (√2 − 1) R ≈ 0.41 R across a crease and less over a convex edge (docs/standoff.md).
constexpr double kStandoffRadii = 0.5;

}  // namespace

PartDesign design_part(const Mesh& part, const PartPipelineOptions& o) {
  if (part.n_faces() == 0) throw InputError("the part has no faces");
  PartDesign d;
  StageTimer timer(d.timing_ms);
  d.rules = design_rules(o.rules);
  const double W = d.rules.pitch_mm, lm = d.rules.depth_mm;
  // Turns a pitch apart must hold their tubes and the steel between them.
  if (o.surface.min_turn_gap_mm > 0 && W < o.surface.min_turn_gap_mm)
    throw InputError("the pitch W = " + short_number(W) +
                     " mm is less than the tube's OD and the "
                     "gap between tubes (" +
                     short_number(o.surface.min_turn_gap_mm) +
                     " mm): neighbouring turns' tubes would touch; a smaller tube or a larger "
                     "pitch");
  // The tube's wall must keep its steel to the part even where the channel runs at its depth.
  if (o.min_steel_mm > 0 && lm < o.tube_radius_mm + o.min_steel_mm)
    throw InputError("the channel depth l_m = " + short_number(lm) +
                     " mm leaves less than the least steel (" + short_number(o.min_steel_mm) +
                     " mm) between the tube's wall (" + short_number(o.tube_radius_mm) +
                     " mm off its axis) and the part: a smaller tube or a deeper channel");
  const double size = bounding_box_diagonal(part);
  if (!(size > W))
    throw InputError("the part (bounding-box diagonal " + short_number(size) +
                     " mm) is smaller than one channel pitch (" + short_number(W) + " mm)");
  const double draw_len = o.halves.draw.norm();
  if (!(draw_len > 0) || !std::isfinite(draw_len))
    throw InputError("draw_direction: must be a non-zero vector of finite numbers");
  if (o.halves.block) {
    d.block = *o.halves.block;
    for (auto v : part.vertices())
      for (int i = 0; i < 3; ++i)
        if (!(part.point(v)[i] >= d.block[i] && part.point(v)[i] <= d.block[i + 3]))
          throw InputError("the mold block does not hold the part (a part vertex lies outside it)");
  } else {
    Vec3 lo = part.point(*part.vertices_begin()), hi = lo;
    for (auto v : part.vertices()) {
      lo = lo.cwiseMin(part.point(v));
      hi = hi.cwiseMax(part.point(v));
    }
    // Along the draw axis the legs leave through the back faces: room to turn square there.
    int back = 0;
    o.halves.draw.cwiseAbs().maxCoeff(&back);
    for (int i = 0; i < 3; ++i) {
      const double margin =
          i == back ? std::max(o.block_margin_mm, lm + o.back_room_mm) : o.block_margin_mm;
      d.block[i] = lo[i] - margin;
      d.block[i + 3] = hi[i] + margin;
    }
  }
  for (const KeepOut& z : o.keep_outs) {
    const Vec3 p = z.kind == KeepOut::Kind::kCylinder ? z.at : Vec3(0.5 * (z.lo + z.hi));
    for (int i = 0; i < 3; ++i)
      if (!(p[i] >= d.block[i] && p[i] <= d.block[i + 3]))
        throw InputError(z.name + " at (" + short_number(p.x()) + ", " + short_number(p.y()) +
                         ", " + short_number(p.z()) + ") lies outside the mold block");
  }
  d.part_area_mm2 = surface_area(part);
  timer.lap("design_rules");

  auto tell = [&o](const std::string& what) {
    if (o.progress) o.progress(what);
  };
  tell("offset of the part at l_m = " + short_number(lm) + " mm");
  OffsetOptions oo;
  oo.distance_mm = lm;
  oo.voxel_mm = std::min(o.edge_pitches * W, 0.5 * lm);
  OffsetResult off = offset_surface(part, oo);
  d.part_closed = off.signed_distance;
  d.offset_faces = off.mesh.n_faces();
  d.offset_voxels = off.active_voxels;
  timer.lap("offset");

  tell("mold halves, keep-outs");
  MoldHalvesOptions ho = o.halves;
  ho.block = d.block;
  ho.parting_clearance_mm = o.parting_clearance_mm.value_or(o.parting_clearance_pitches * W);
  d.halves = split_mold_halves(off.mesh, part, ho);
  timer.lap("mold_halves");

  SurfacePipelineOptions so = o.surface;
  so.spiral.pitch_mm = W;
  // Channels may stand off outward where the surface is too tight, never sink towards the part.
  const ClosestPointQuery on_part(part);
  d.max_standoff_mm = o.max_standoff_mm.value_or(kStandoffRadii * so.spiral.bend_radius_mm);
  if (!(d.max_standoff_mm >= 0))
    throw InputError("max_standoff " + short_number(d.max_standoff_mm) + " mm: must be >= 0");
  so.standoff.max_mm = d.max_standoff_mm;
  // The offset mesh's own accuracy: how much nearer the part than l_m an axis on it may lie.
  const double depth_tolerance_mm = o.standoff_tolerance_voxels * oo.voxel_mm;
  std::map<std::string, int> channels_in_half;  // numbers run over a half's pieces
  std::vector<WorkingSurface> candidates;
  int pieces = 0;  // the halves' connected pieces, numbered over both
  // What a turn round a pin or a hole needs: the fairing's aim at the bend radius, the margin out.
  KeepOutLayout layout;
  layout.bend_radius_mm = FairingOptions().margin * so.spiral.bend_radius_mm;
  layout.margin_mm = so.spiral.margin();
  for (MoldHalf* half : {&d.halves.cavity, &d.halves.core}) {
    // An ejector pin runs into one half only: the core, for the usual direction −draw.
    std::vector<KeepOut> zones;
    const int side = half == &d.halves.cavity ? 1 : -1;
    for (const KeepOut& z : o.keep_outs)
      if (keep_out_in_half(z, o.halves.draw, side)) zones.push_back(z);
    if (!zones.empty()) {
      KeepOutCut cut = cut_keep_outs(half->mesh, zones, o.tube_radius_mm, layout);
      d.keep_out_faces += cut.removed_faces;
      d.keep_out_area_mm2 += cut.removed_area_mm2;
      half->mesh = std::move(cut.mesh);
    }
    // Holes of its own too small to bend round, widened to the bend radius as a pin's cut is.
    if (o.widen_small_holes && so.spiral.bend_radius_mm > 0) {
      KeepOutCut cut = widen_small_holes(half->mesh, layout);
      d.widened_holes += static_cast<int>(cut.faces_per_zone.size());
      d.widened_hole_area_mm2 += cut.removed_area_mm2;
      half->mesh = std::move(cut.mesh);
    }
    for (Mesh& piece : connected_pieces(half->mesh)) {
      // Cut along its tight creases, the piece is a second variant; the one that covers more
      // of the part is kept below.
      if (o.split_creases && so.spiral.bend_radius_mm > 0) {
        CreaseSplitOptions co;
        co.draw = o.halves.draw;
        co.bend_radius_mm = so.spiral.bend_radius_mm;
        CreaseSplit split = split_at_creases(piece, co);
        if (split.pieces.size() > 1) {
          for (Mesh& m : split.pieces) {
            WorkingSurface s;
            s.half = half->name;
            s.mesh = std::move(m);
            s.piece = pieces;
            s.split = true;
            s.crease_cut_mm = split.cut_length_mm;
            candidates.push_back(std::move(s));
          }
        }
      }
      WorkingSurface s;
      s.half = half->name;
      s.mesh = std::move(piece);
      s.piece = pieces++;
      candidates.push_back(std::move(s));
    }
    half->mesh = Mesh();
  }
  // The pieces are designed independently, so side by side: each result goes to its own slot,
  // and everything that depends on the order (names, channel numbers) follows in order.
  std::atomic<size_t> designed{0};
  tell("channels on " + std::to_string(candidates.size()) + " working-surface pieces");
  tbb::parallel_for(size_t(0), candidates.size(), [&](size_t i) {
    candidates[i].design = design_surface(candidates[i].mesh, so);
    tell("working-surface piece " + std::to_string(++designed) + " of " +
         std::to_string(candidates.size()) + " laid out");
  });
  // Per piece, whole or cut along its creases: the variant whose channels cover more area (the
  // whole on a tie). Areas, not shares: the cut takes the crease's band out of what counts.
  {
    std::vector<double> covered_whole(pieces, 0.0), covered_split(pieces, 0.0), cut(pieces, 0.0);
    for (const WorkingSurface& s : candidates) {
      (s.split ? covered_split : covered_whole)[s.piece] += s.design.coverage.covered_area_mm2;
      if (s.split) cut[s.piece] = s.crease_cut_mm;
    }
    for (int p = 0; p < pieces; ++p)
      if (covered_split[p] > covered_whole[p]) d.crease_cut_mm += cut[p];
    std::vector<WorkingSurface> kept_variants;
    for (WorkingSurface& s : candidates) {
      const bool split_wins = covered_split[s.piece] > covered_whole[s.piece];
      if (s.split != split_wins) continue;
      kept_variants.push_back(std::move(s));
    }
    // Within a half, largest first, as the pieces were.
    std::stable_sort(kept_variants.begin(), kept_variants.end(),
                     [](const WorkingSurface& a, const WorkingSurface& b) {
                       if (a.half != b.half) return a.half == "cavity";
                       return a.design.area_mm2 > b.design.area_mm2;
                     });
    candidates = std::move(kept_variants);
  }
  int kept = 0;
  std::string last_half;
  for (WorkingSurface& s : candidates) {
    if (s.half != last_half) kept = 0, last_half = s.half;
    const double margin = so.spiral.margin();
    if (s.design.channels.empty() && s.design.bdm.max_distance < margin) {
      // A strip nowhere wider than the margin (the rim's underside, say): no working surface.
      ++d.narrow_pieces;
      d.narrow_piece_area_mm2 += s.design.area_mm2;
      continue;
    }
    s.name = kept == 0 ? s.half : s.half + "-" + std::to_string(kept + 1);
    ++kept;
    int& n = channels_in_half[s.half];
    // Channel ids of the contract: the half, then a number running over the half's pieces; the
    // surface's own checks and outcomes are renamed with them.
    std::map<std::string, std::string> rename;
    for (ChannelAxis& c : s.design.channels) {
      // Standoff goes outward only: no axis point nearer the part than l_m, but for the offset
      // mesh's own accuracy.
      double nearest = std::numeric_limits<double>::infinity();
      Vec3 nearest_at = Vec3::Zero();
      for (const Vec3& p : c.points) {
        const double dist = on_part.closest(p).distance;
        if (dist < nearest) nearest = dist, nearest_at = p;
      }
      s.design.checks.push_back(
          Check::at_least("part_distance_mm", nearest, lm - depth_tolerance_mm)
              .on(c.id)
              .near(nearest_at, "part"));
      const std::string id = s.half + "-" + std::to_string(++n);
      rename[c.id] = id;
      c.id = id;
      d.channels.push_back(c);
      d.channel_surface.push_back(s.name);
    }
    for (auto& out : s.design.outcomes) {
      if (!out.channel.empty()) out.channel = rename[out.channel];
      for (std::string& p : out.pocket_channels) p = rename[p];
    }
    for (auto& check : s.design.checks)
      if (!check.channel.empty()) check.channel = rename[check.channel];
    d.surfaces.push_back(std::move(s));
  }
  timer.lap("surfaces");
  return d;
}

}  // namespace spiralcool
