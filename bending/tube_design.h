#pragma once
/// \file tube_design.h
/// One channel's tube, from its axis: the fit for the configured process (free-form or
/// rotary-draw), the LRA and machine tables, the checks the bender's limits impose, and — where
/// they fail — the nearest changes that would make the tube (a looser tolerance, another die, the
/// free-form process, a shorter channel), each tried by a fit of its own. The bending stage of
/// `spiralcool run` and `spiralcool bend`.

#include <string>
#include <vector>

#include "bending/arc_fit.h"
#include "bending/machine_table.h"
#include "bending/rotary_fit.h"
#include "core/check.h"

namespace spiralcool {

enum class BendProcess { kFreeform, kRotaryDraw };

struct TubeOptions {
  double od_mm = 12, wall_mm = 1;
  BendProcess process = BendProcess::kFreeform;
  FreeformOptions fit;   ///< free-form: smallest radius, shortest straight, tolerance
  RotaryOptions rotary;  ///< rotary-draw: dies, clamp, grip, tail, tolerance
  MachineOptions machine;
  bool alternatives = true;  ///< look for the nearest feasible changes when a check fails
  /// No bend of the tube larger than this (degrees, ≤ 180): a larger one is made as equal bends on
  /// the same arc, back to back.
  double max_angle_deg = 180;
  double tolerance() const {
    return process == BendProcess::kFreeform ? fit.tolerance_mm : rotary.tolerance_mm;
  }
};

/// The one bend radius the layout must respect (mm), from the tube and bender options: the
/// free-form bender's smallest centre-line radius, or the smallest die of a rotary-draw bender.
/// The spirals, the fairing, the legs and the alternatives all take it from here.
double bend_radius_mm(const TubeOptions& options);

/// A change to the job that makes this tube, found by fitting it.
struct TubeAlternative {
  std::string change;  ///< "tolerance", "die", "process", "drop_outlet_end"
  double value = 0;    ///< the tolerance or die radius (mm), or the length kept (mm)
  std::string text;    ///< one line for the designer
  size_t bends = 0;
  double max_deviation_mm = 0;
};

struct TubeDesign {
  BendProcess process = BendProcess::kFreeform;
  TubeFit fit;
  MachineTable machine;
  /// The limits as a whole ("tube_min_clr", "tube_min_straight", "tube_tolerance", "tube_grip",
  /// …), then one failing entry per place; the channel is filled in by the caller.
  std::vector<Check> checks;
  std::vector<TubeAlternative> alternatives;  ///< when a check fails: what would pass
  bool pass() const { return all_pass(checks); }
};

/// The checks the bender's limits impose on a fitted tube, from its path and LRA table (and the
/// fit's measured deviation): each limit as a whole, then every place that breaks one — a bend at
/// its intersection point, a straight at the middle of its segment.
std::vector<Check> tube_checks(const TubeFit& fit, const TubeOptions& options);

/// The path with every bend larger than max_angle_deg made as equal bends on the same arc, back to
/// back (a straight of zero between them): the same centre line, each bend within the limit.
TubePath split_large_bends(const TubePath& path, double max_angle_deg);

/// \throw InputError as fit_freeform(), fit_rotary() and machine_table().
TubeDesign design_tube(const std::vector<Vec3>& axis, const TubeOptions& options);

/// The tube made along another path — the fitted axis with its legs spliced on — keeping the fit's
/// measured deviation: LRA and machine tables and the checks recomputed from the new path, and
/// each alternative's bends counted with the bends the new path adds (the legs').
/// \throw InputError as lra_from_path().
void replace_path(TubeDesign& tube, TubePath path, const TubeOptions& options);

const char* to_string(BendProcess process);

}  // namespace spiralcool
