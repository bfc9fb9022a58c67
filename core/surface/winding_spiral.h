#pragma once
/// \file winding_spiral.h
/// A spiral as a level set: on a region that is a topological disk, a winding field θ that grows
/// by one round the peak of the boundary-distance map u and stays as constant as it can along u's
/// gradient lines; the spiral is then the curve u − W·θ ≡ m (mod W). Neighbouring turns lie a
/// pitch apart wherever θ is constant across the channel, whatever the shape of the contours — the
/// case that §3's linking of arc-length fractions only meets on contours that are scaled copies of
/// each other. A level set never crosses itself, and it lies on the mesh by construction.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/surface/spiral.h"

namespace spiralcool {

struct WindingFieldOptions {
  /// Weight of the smoothness of θ against its constancy along the gradient lines of u: small
  /// values let θ change quickly round the contours' bends, large ones spread it evenly.
  double smoothness = 0.05;
  /// θ winds round the middle of the ridge: the vertices whose u lies within this of the maximum
  /// (mm); none: a quarter of the pitch given to winding_spiral(), or 1 mm for winding_field().
  std::optional<double> plateau_mm;
  /// θ on the boundary fixed to the arc-length fraction from the seam's foot, so the outermost turn
  /// climbs evenly round the boundary (as in §3); false: θ is free there too, and may gather its
  /// climb where the contours bend, which keeps neighbouring turns parallel on long, thin regions.
  bool fix_boundary = true;
  /// With fix_boundary: the length (mm) of boundary, just before the seam's foot, over which θ
  /// climbs from 0 to 1; elsewhere it is 0, so every turn runs along its contour and changes to
  /// the next one only there, like a contour-parallel path with a lane change. 0: the whole
  /// boundary, θ climbing evenly (§3).
  double climb_mm = 0;
};

/// θ per vertex, with the seam: a path of vertices down u's steepest edges from the middle of its
/// ridge (the "peak", where θ is singular) to the boundary. Across the
/// seam θ jumps by one: in the faces to the left of the seam (walking from the boundary to the
/// peak) its vertices take θ + 1.
struct WindingField {
  std::vector<double> theta;  ///< per vertex; undefined (0) at the peak
  std::vector<int> seam;      ///< vertex ids, boundary first, peak last
  /// Per face, bit i set when corner i (mesh.fv_range order) is a seam vertex seen from the
  /// left of the seam: there θ takes its value + 1.
  std::vector<std::uint8_t> corner_jump;
  int peak = -1;  ///< θ's centre: the middle of the ridge of u
  /// θ at corner `corner` (mesh.fv_range order) of face f, with the seam's jump.
  double at(const Mesh& mesh, int face, int corner) const;
};

/// Least-squares winding field: minimises Σ_f A_f (ĝ·∇θ)² + smoothness · A_f |∇θ|² over the faces
/// not touching the peak (ĝ: u's unit gradient in the face), with the jump of one across the seam,
/// θ = 0 at the seam's boundary vertex and, with fix_boundary, the boundary's arc-length fractions.
/// \throw InputError when the mesh has no boundary or u has the wrong size.
WindingField winding_field(const Mesh& mesh, const std::vector<double>& bdm,
                           const WindingFieldOptions& options = {});

/// The fields for several climb lengths (WindingFieldOptions::climb_mm, which is ignored) from one
/// factorisation: they differ only in their boundary values.
std::vector<WindingField> winding_fields(const Mesh& mesh, const std::vector<double>& bdm,
                                         const WindingFieldOptions& options,
                                         const std::vector<double>& climbs_mm);

/// A point on the seam: at fraction `lambda` of its edge (seam[edge], seam[edge + 1]), where the
/// level function u − P·θ, on the seam's right side, takes the value `level`.
struct SeamPoint {
  size_t edge = 0;
  double lambda = 0;
  double level = 0;
};

/// The first point, from the boundary, where the seam rises through `value`: of u, or with
/// by_level of the level function u − pitch·θ on its right side. None when it never does.
std::optional<SeamPoint> seam_point(const Mesh& mesh, const std::vector<double>& bdm,
                                    const WindingField& field, double pitch, bool by_level,
                                    double value);

/// One level curve of u − pitch·θ, followed face by face from a seam point: forwards (into the face
/// right of the seam, θ growing, u climbing a pitch per turn) or backwards. It ends where u reaches
/// stop_above, or — backwards — comes down to stop_below (ending exactly there), on entering a
/// face round the field's centre, or at the boundary.
struct LevelTrace {
  std::vector<SurfacePoint> points;
  std::vector<double> bdm;          ///< u at each point
  std::vector<int> seam_crossings;  ///< indices of the points where the curve crosses the seam
  bool reached_stop = false;        ///< ended at a stop value or at the centre
  int failures = 0;                 ///< stopped on a degenerate face (should be 0)
};
LevelTrace trace_level(const Mesh& mesh, const std::vector<double>& bdm, const WindingField& field,
                       double pitch, const SeamPoint& from, bool forward, double stop_above,
                       double stop_below);

/// The spiral u − W·θ ≡ m (mod W) traced face by face from the seam's crossing of u = m (the
/// inlet) towards the peak; a turn ends where the curve crosses the seam. It ends 0.05·W below
/// the peak's value, or before a turn whose radius falls below bend_radius_mm. Options as spiral();
/// align_turns, opposite_of and face_mask do not apply. drag_failures counts traces that stopped on
/// a degenerate face (should be 0).
SpiralResult winding_spiral(const Mesh& mesh, const std::vector<double>& bdm,
                            const SpiralOptions& options,
                            const WindingFieldOptions& field_options = {});

/// The same, on a field already solved (its plateau is the caller's choice).
SpiralResult winding_spiral(const Mesh& mesh, const std::vector<double>& bdm,
                            const WindingField& field, const SpiralOptions& options);

}  // namespace spiralcool
