#pragma once
/// \file part_pipeline.h
/// The first half of `spiralcool run`, from a part to channel axes: design rules (depth l_m and
/// pitch W), the offset surface at l_m, its split into the cavity and core working surfaces, and
/// on every connected piece of each the surface stages (BDM, decomposition, spirals). The CLI reads
/// the job and writes files; everything between lives here.

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mold/design_rules.h"
#include "core/mold/keep_outs.h"
#include "core/mold/mold_halves.h"
#include "core/mold/offset_surface.h"
#include "core/surface/surface_pipeline.h"

namespace spiralcool {

struct PartPipelineOptions {
  /// Told what starts, for a person watching (the CLI prints it on a terminal only). It may be
  /// called from several threads at once, and in no fixed order while the pieces are designed.
  std::function<void(const std::string&)> progress;
  DesignRuleOptions rules;      ///< materials, wall, cycle, bore; depth and pitch if given
  MoldHalvesOptions halves;     ///< draw direction, parting plane, block
  double edge_pitches = 0.125;  ///< working-surface edge length (voxel size) in pitches: W/8
  /// Faces closer than this to the parting plane are trimmed (mm); none: parting_clearance_pitches
  /// × W. (It replaces halves.parting_clearance_mm.)
  std::optional<double> parting_clearance_mm;
  double parting_clearance_pitches = 0.5;
  SurfacePipelineOptions surface;  ///< pattern, linking, margin, min radius (pitch from the rules)
  /// Mould block margin round the part (mm), used when halves.block is not given.
  double block_margin_mm = 40.0;
  /// Room the legs need behind the channels to turn out of the back square to its face (the
  /// bend radius and an OD): the auto block's back faces, along draw, sit at least depth + this
  /// beyond the part, even where block_margin_mm is less.
  double back_room_mm = 0.0;
  std::vector<KeepOut> keep_outs;  ///< ejector pins and other zones (keep_out_in_half: which half)
  double tube_radius_mm = 6.0;     ///< outer radius of the tube (OD / 2)
  /// The least steel between the tube's wall and the part (mm): a depth below tube_radius_mm +
  /// this is refused.
  double min_steel_mm = 0.0;
  /// How far a channel may leave its working surface outward, away from the part, where the
  /// surface is tighter than the bender (mm); none: half the bend radius (see docs/standoff.md).
  std::optional<double> max_standoff_mm;
  /// How far inside the offset (towards the part) a channel point may lie: the offset mesh's own
  /// accuracy, as a share of its voxel.
  double standoff_tolerance_voxels = 0.1;
  /// Cut the working surfaces where they turn from top to wall more tightly than the bend radius
  /// (crease_split.h): a channel on the top and one round the walls instead of a spiral climbing
  /// the edge.
  bool split_creases = true;
  /// Holes of a working surface that a turn could not bend round are widened to the bend radius
  /// (widen_small_holes(), core/mold/keep_outs.h).
  bool widen_small_holes = true;
};

/// One connected working surface: a piece of a mould half, with its design.
struct WorkingSurface {
  std::string name;  ///< "cavity", "core", or "core-2" … for a half's further pieces
  std::string half;  ///< "cavity" or "core"
  Mesh mesh;
  SurfaceDesign design;
  int piece = 0;             ///< the connected piece of its half it is, or was cut from
  bool split = false;        ///< cut from it along tight creases (crease_split.h)
  double crease_cut_mm = 0;  ///< the length of that piece's cut (the same on each of its parts)
};

struct PartDesign {
  DesignRules rules;
  double max_standoff_mm = 0;  ///< as used
  bool part_closed = true;     ///< closed (signed offset) or an open shell (unsigned)
  double part_area_mm2 = 0;
  size_t offset_faces = 0;
  size_t offset_voxels = 0;
  MoldHalvesResult halves;        ///< figures only: the meshes are moved into `surfaces`
  std::array<double, 6> block{};  ///< the mould block used (given, or the part's box + margin)
  int keep_out_faces = 0;         ///< faces cut out by keep-out zones, over both halves
  double keep_out_area_mm2 = 0;
  int widened_holes = 0;  ///< holes of the working surfaces too small to bend round, widened
  double widened_hole_area_mm2 = 0;
  double crease_cut_mm = 0;  ///< length of the working surfaces' tight creases cut (both halves)
  int narrow_pieces = 0;     ///< pieces of a half nowhere wider than the margin: no surface
  double narrow_piece_area_mm2 = 0;
  std::vector<WorkingSurface> surfaces;
  /// Every channel of every surface, ids "cavity-1", "cavity-2", "core-1" … in surface order.
  std::vector<ChannelAxis> channels;
  std::vector<std::string> channel_surface;  ///< name of the surface each channel lies on
  std::map<std::string, double> timing_ms;
};

/// \throw InputError for a part without faces, a part smaller than one pitch, a zero draw
/// direction, a block that does not hold the part, and invalid design-rule inputs; DesignError as
/// design_rules() and offset_surface().
PartDesign design_part(const Mesh& part, const PartPipelineOptions& options);

}  // namespace spiralcool
