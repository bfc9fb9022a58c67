#pragma once
/// \file keep_outs.h
/// Keep-out zones cut out of a working surface before its boundary-distance map, so that channels
/// avoid them by construction (the open limit the paper names in §5.3): ejector pins and other
/// cylinders (a half-line with a diameter), and boxes. A face goes when it comes within the zone
/// grown by its clearance, the tube's outer radius and the face's own size: every point left then
/// keeps the tube's outer wall out of the zone, and the spiral's margin keeps the axis farther
/// still.

#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool {

struct KeepOut {
  enum class Kind { kCylinder, kBox };
  Kind kind = Kind::kCylinder;
  std::string name;  ///< "ejector pin 1", "keep-out 2", as reported
  /// Cylinder: the half-line from `at` along `direction` (need not be unit), radius diameter / 2.
  Vec3 at = Vec3::Zero(), direction = -Vec3::UnitZ();
  double diameter_mm = 0;
  /// Box: [lo, hi].
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  double clearance_mm = 0;
};

struct KeepOutCut {
  Mesh mesh;                     ///< the surface without the faces in any zone
  std::vector<int> source_face;  ///< face of the input each face came from
  int removed_faces = 0;
  double removed_area_mm2 = 0;
  std::vector<int> faces_per_zone;  ///< faces each zone removed (a face may count for several)
};

/// Distance (mm) from p to the zone itself (0 inside), without clearance. A cylinder ends in a
/// flat disk at `at`.
double distance_to_keep_out(const KeepOut& zone, const Vec3& p);

/// Whether the zone belongs in the mould half on the `side` of the parting plane (+1: along the
/// draw direction, the cavity; −1: the core): a cylinder runs into the half its direction points
/// into (both when it lies in the parting plane), a box cuts both.
bool keep_out_in_half(const KeepOut& zone, const Vec3& draw, int side);

/// What the layout needs round a pin: a channel's first turn round a cylinder runs margin_mm
/// outside the cut, and must bend there at bend_radius_mm, so a cylinder's cut reaches at least
/// bend_radius_mm − margin_mm from its axis (a tube cannot wrap a pin tighter than it bends).
struct KeepOutLayout {
  double bend_radius_mm = 0;
  double margin_mm = 0;
};

/// Cuts the zones out of the surface; tube_radius_mm is the tube's outer radius.
/// \throw InputError for a cylinder with a zero direction or a non-positive diameter, or a box
/// whose minimum is not below its maximum.
KeepOutCut cut_keep_outs(const Mesh& surface, const std::vector<KeepOut>& zones,
                         double tube_radius_mm, const KeepOutLayout& layout = {});

/// The holes of a surface that a channel could not bend round, widened: a hole the part itself
/// makes in the working surface (a through hole, a boss's foot) is a keep-out too, and a turn
/// round it runs margin_mm outside its edge, so a hole whose edge lies everywhere within
/// bend_radius_mm − margin_mm of its centre loses the faces within that distance of the centre
/// (straight distance; a face goes with any corner inside). The longest boundary loop is the
/// surface's outside and stays; so do holes wider than that. Faces and area removed are counted
/// as a cut's; faces_per_zone holds one count per hole widened.
KeepOutCut widen_small_holes(const Mesh& surface, const KeepOutLayout& layout);

}  // namespace spiralcool
