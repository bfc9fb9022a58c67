#pragma once
/// \file machine_table.h
/// The bender's program from a tube's LRA table (tube-bending.md, "Compensation"): each bend angle
/// over-bent for springback (A + S_fixed + k·A), each feed shortened by the elongation of the bend
/// that follows it, the rotation in the machine's sign, the bends in the machine's order; and the
/// cut length with grip and tail allowances.

#include <string>
#include <vector>

#include "bending/tube_path.h"

namespace spiralcool {

struct MachineOptions {
  double springback_fixed_deg = 0;    ///< S_fixed
  double springback_per_deg = 0;      ///< k: degrees per degree of bend
  double elongation_per_bend_mm = 0;  ///< the tube grows this much in each bend
  bool rotation_ccw = true;           ///< counter-clockwise positive, seen from the bender's front
  bool from_start = true;             ///< bend from the inlet end (false: from the outlet end)
  double grip_mm = 0, tail_mm = 0;    ///< allowances added to the cut length
};

struct MachineRow {
  int bend = 0;
  double y = 0;    ///< feed (mm)
  double b = 0;    ///< rotation (degrees), in the machine's sign
  double c = 0;    ///< bend angle to set (degrees), springback included
  double clr = 0;  ///< die / bend radius (mm)
};

struct MachineTable {
  std::vector<MachineRow> rows;  ///< n bends, then the last feed
  double cut_length_mm = 0;      ///< LRA cut length + grip + tail
  bool from_start = true;        ///< bent from the path's start (the inlet), else its end
};

/// \throw InputError for a table without rows, or a springback that would make an angle
/// non-positive or above 180°.
MachineTable machine_table(const LraTable& lra, const MachineOptions& options);

}  // namespace spiralcool
