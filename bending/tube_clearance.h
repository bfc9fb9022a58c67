#pragma once
/// \file tube_clearance.h
/// Clearances of the tubes as built: their outer walls along the exact straights and arcs, legs
/// included, against the part, each keep-out zone, each other and themselves (a spiral's
/// neighbouring turns). Every measure is a check with its place, and every zone gets its own
/// check, passing or not, so that a designer sees each pin's margin. A grid of the tubes' samples
/// (CellGrid) keeps it linear in the tubes' length: no pair loop over all samples.

#include <string>
#include <vector>

#include "bending/tube_path.h"
#include "core/check.h"
#include "core/mesh/closest_point.h"
#include "core/mesh/mesh.h"
#include "core/mold/keep_outs.h"

namespace spiralcool {

struct ClearanceTube {
  std::string id;
  TubePath path;  ///< XYZR, legs included
};

struct TubeClearanceOptions {
  double od_mm = 12;
  double min_tube_gap_mm = 3;  ///< wall to wall between tubes, and between turns of one tube
  double min_steel_mm = 3;     ///< wall to part
  double sample_mm = 1.0;      ///< spacing of the centre-line samples
  const Mesh* part = nullptr;  ///< none: no part check
  /// A closest-point query of `part` already built (the legs' one), else one is built here.
  const ClosestPointQuery* part_query = nullptr;
  std::vector<KeepOut> zones;  ///< ejector pins and keep-outs
};

/// The checks, in this order:
/// - per tube `tube_part_steel`: the wall's nearest approach to the part, against min_steel;
/// - per zone, named after it (`ejector_pin_1`, `keep_out_2`): the nearest tube wall's distance
///   from the zone, against its clearance, `to` naming the tube;
/// - per tube `tube_gap`: its wall's nearest approach to any other tube's wall, or to a turn of
///   its own farther along it than a turn's width, against min_tube_gap, `to` naming what.
/// Values in mm; `at` the tube's point where the nearest approach is.
std::vector<Check> tube_clearances(const std::vector<ClearanceTube>& tubes,
                                   const TubeClearanceOptions& options);

/// "ejector pin 1" → "ejector_pin_1": a zone's name as a check name.
std::string zone_check_name(const std::string& zone_name);

}  // namespace spiralcool
