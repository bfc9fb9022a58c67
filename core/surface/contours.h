#pragma once
/// \file contours.h
/// Iso-contours of a per-vertex field on a triangle mesh (paper §4.1): one straight segment per
/// crossed triangle, traced into loops through the half-edge structure, and the ω-simple test of
/// Definition 5.

#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool {

/// A point of a contour: where it crosses mesh edge `edge`, at parameter t from the edge's
/// half-edge 0 origin towards its target (t = 1 exactly when the target vertex lies on the level).
struct ContourPoint {
  int edge = -1;
  double t = 0;
  Vec3 position = Vec3::Zero();
  int face = -1;  ///< the face the contour enters after this point (-1 at an open end)
};

/// One connected piece of a level set. Closed loops run with the higher field values on their
/// left, seen from the side the face normals point to; open pieces end on the boundary.
struct ContourLoop {
  std::vector<ContourPoint> points;
  bool closed = true;
  double length() const;
};

struct ContourLevel {
  double value = 0;
  std::vector<ContourLoop> loops;
};

/// The level set {field = value}. A vertex counts as above when its value is ≥ value, below
/// otherwise (§4.1); an edge is crossed when its ends differ, so a vertex lying exactly on the
/// level is met once, without gaps or doubled points. Consecutive points that coincide (the
/// contour passing through a vertex) are merged. Loops are listed from the lowest-numbered
/// crossed edge, which makes the output deterministic. Optional `face_mask` restricts the
/// contour to faces with a non-zero flag.
ContourLevel contour(const Mesh& mesh, const std::vector<double>& field, double value,
                     const std::vector<char>* face_mask = nullptr);

/// Number of connected pieces of the level set, without building their points (the fast path
/// used by the topology scan).
int contour_loop_count(const Mesh& mesh, const std::vector<double>& field, double value,
                       const std::vector<char>* face_mask = nullptr);

/// The connected pieces of the superlevel set {field > level}: vertices above the level joined by
/// edges (the seeds and clusters of §4.2), with the highest value of each piece.
struct SuperlevelPieces {
  std::vector<int> piece;    ///< per vertex: piece id from 0, or -1 at or below the level
  std::vector<double> peak;  ///< per piece: its largest field value
  int count() const { return static_cast<int>(peak.size()); }
  /// Pieces whose peak rises at least `height` above `level`.
  int count_at_least(double level, double height) const;
};
SuperlevelPieces superlevel_pieces(const Mesh& mesh, const std::vector<double>& field, double level,
                                   const std::vector<char>* face_mask = nullptr);

struct OmegaSimpleResult {
  bool simple = true;      ///< every level i·ω (+ offset) below the maximum has exactly one loop
  int levels_checked = 0;  ///< number of levels that exist (value below the field's maximum)
  int first_split_level = 0;     ///< i of the first level with more than one loop (0 if simple)
  double first_split_value = 0;  ///< its field value (mm)
  int loops_at_split = 0;        ///< how many loops that level has
};

struct OmegaSimpleOptions {
  double offset = 0.0;  ///< levels at offset + i·ω, from i = 0 when offset > 0 (else from i = 1)
  /// 0: Definition 5 as written, every loop counts. Above 0: a level counts the pieces of
  /// {field > level} whose peak rises at least this high above it, so that the ripples of a
  /// discrete BDM along a ridge that happens to sit on a level (a dozen islands a few tenths of a
  /// mm high) do not pass for a split. On a disk each piece is bounded by one loop.
  double min_height_mm = 0.0;
  const std::vector<char>* face_mask = nullptr;  ///< restrict to faces with a non-zero flag
};

/// Definition 5: checks the levels i·ω, i = 1, 2, … (or offset + i·ω, i = 0, 1, …) while below the
/// field's maximum.
/// \throw InputError when omega is not positive.
OmegaSimpleResult omega_simple(const Mesh& mesh, const std::vector<double>& field, double omega,
                               const OmegaSimpleOptions& options = {});

/// Area (mm²) of the part of the surface where the piecewise-linear field exceeds `value`, exact
/// for the linear interpolation of Definition 4.
double area_above(const Mesh& mesh, const std::vector<double>& field, double value,
                  const std::vector<char>* face_mask = nullptr);

}  // namespace spiralcool
