#pragma once
/// \file block_fit.h
/// How a built tube sits in the mould block: inside it everywhere but where its ends leave, and
/// each end leaving through a straight square to its face, long enough outside for a compression
/// fitting, with no bend outside the block. Measured on the tube's exact path (its XYZR, legs
/// included), not on how the legs were meant to be built.

#include <array>
#include <string>
#include <vector>

#include "bending/tube_path.h"
#include "core/check.h"

namespace spiralcool {

struct BlockFitOptions {
  std::array<double, 6> block{};  ///< [xmin, ymin, zmin, xmax, ymax, zmax]
  double fitting_length_mm = 20;  ///< the straight a fitting needs beyond the face
  double square_deg = 0.5;        ///< an end straight this close to the face's normal is square
  double sample_mm = 1.0;
  /// The tube's outer diameter: its wall, OD/2 round the centre line, must stay inside (0: the
  /// centre line alone).
  double od_mm = 0;
};

/// How one end of the tube leaves the block.
struct TubeEndFit {
  std::string face;            ///< "+x", "-z", …; empty when the end lies inside the block
  Vec3 exit = Vec3::Zero();    ///< where the centre line crosses the face
  double off_square_deg = 0;   ///< angle between the tube, where it crosses, and the face's normal
  bool in_bend = false;        ///< it crosses the face in a bend, not in its end straight
  double bent_outside_mm = 0;  ///< tube whose wall is outside the block before the end straight
  double straight_out_mm = 0;  ///< the end straight beyond the face
  bool ok = false;             ///< square, in the end straight, nothing bent outside, long enough
};

/// The block less `od_mm / 2` on every side: where a tube's centre line may run with its wall
/// inside the block. The block fit and the legs' square test both hold the wall to it.
std::array<double, 6> wall_box(const std::array<double, 6>& block, double od_mm);

/// The tube's inlet (`outlet` false: the path's start) or outlet end against the block.
TubeEndFit tube_end_fit(const TubePath& path, bool outlet, const BlockFitOptions& options);

/// The checks, for one tube:
/// - `inlet_fitting` and `outlet_fitting`: value the square straight outside the block (mm; 0 when
///   the end leaves off square, in a bend, bends outside the block or stays inside it), limit
///   fitting_length; `at` where it crosses the face, `to` the face and what is wrong;
/// - `tube_in_block`: value how far the tube's wall lies outside the block between where its
///   centre line enters and leaves it (less OD/2 at each, where the wall crosses the face with
///   it), mm, limit 0; `at` the farthest point, `to` the face it is beyond (no place when it
///   passes); a centre line that never enters the block, how near it comes.
std::vector<Check> block_fit_checks(const std::string& channel, const TubePath& path,
                                    const BlockFitOptions& options);

}  // namespace spiralcool
