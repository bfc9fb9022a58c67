#pragma once
/// \file mold_halves.h
/// The offset surface split into the working surfaces of the two mould halves by visibility along
/// the draw direction: a face is on the cavity side when the ray from it towards +draw leaves
/// without meeting the part, on the core side when the ray towards −draw does. Faces that see both
/// ways lie beside the parting line and go by their side of the parting plane; faces that see
/// neither way are undercuts (reported, left out). What lies within a clearance of the parting
/// plane or outside the mould block is trimmed, and of each half only its main pieces are kept.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool {

struct MoldHalvesOptions {
  Vec3 draw = Vec3::UnitZ();  ///< mould-opening direction (normalised here)
  /// Height of the parting plane along draw (mm); none: the part's lowest point along draw (a
  /// shell open towards −draw, as the embedded parts are).
  std::optional<double> parting_height_mm;
  double parting_clearance_mm = 10.0;  ///< faces closer than this to the parting plane are trimmed
  /// Mould block [xmin, ymin, zmin, xmax, ymax, zmax] (mm); faces outside it are trimmed.
  std::optional<std::array<double, 6>> block;
  /// A connected piece of a half is kept when its area is at least this share of the half's
  /// largest piece.
  double min_piece_share = 0.05;
};

struct MoldHalf {
  std::string name;              ///< "cavity" or "core"
  Mesh mesh;                     ///< the working surface
  std::vector<int> source_face;  ///< face of the offset surface each face came from
  double area_mm2 = 0;
  int pieces = 0;  ///< connected pieces kept
};

struct MoldHalvesResult {
  MoldHalf cavity, core;
  double parting_height_mm = 0;
  int undercut_faces = 0;
  double undercut_area_mm2 = 0;
  double trimmed_area_mm2 = 0;  ///< by the parting clearance and the block
  int dropped_pieces = 0;       ///< small pieces left out
  double dropped_piece_area_mm2 = 0;
};

/// Splits the offset surface of `part`. \throw InputError for a zero or non-finite draw direction.
MoldHalvesResult split_mold_halves(const Mesh& offset, const Mesh& part,
                                   const MoldHalvesOptions& options);

}  // namespace spiralcool
