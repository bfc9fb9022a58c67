#pragma once
/// \file tube_design.h
/// One channel's tube, from its axis: the free-form fit, the LRA and machine tables, and the
/// checks the bender's limits impose — the bending stage of `spiralcool run` and `spiralcool bend`.

#include <string>
#include <vector>

#include "bending/arc_fit.h"
#include "bending/machine_table.h"

namespace spiralcool {

struct TubeOptions {
  double od_mm = 12, wall_mm = 1;
  FreeformOptions fit;
  MachineOptions machine;
};

/// A check of the bending stage, as report.json lists it.
struct TubeCheck {
  std::string name;  ///< "tube_min_clr", "tube_min_straight", "tube_tolerance"
  double value = 0, limit = 0;
  std::string compare;  ///< ">=" or "<="
  bool pass = true;
  bool has_at = false;
  Vec3 at = Vec3::Zero();  ///< where, when it concerns one place
  int bend = 0;
};

struct TubeDesign {
  FreeformFit fit;
  MachineTable machine;
  std::vector<TubeCheck> checks;  ///< the three limits, then one failing entry per place
  bool pass() const {
    for (const auto& c : checks)
      if (!c.pass) return false;
    return true;
  }
};

/// \throw InputError as fit_freeform() and machine_table().
TubeDesign design_tube(const std::vector<Vec3>& axis, const TubeOptions& options);

}  // namespace spiralcool
