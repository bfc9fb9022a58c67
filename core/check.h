#pragma once
/// \file check.h
/// One verified property of a design — a measured value held against a limit — as every stage
/// reports it and report.json lists it: the surface checks (spacing, coverage, crossings), the tube
/// checks (radius, straights, tolerance, grip) and the clearances (legs to tubes, to the part, to
/// keep-outs) alike. A check that concerns one place says where (`at`) and, for a clearance, what
/// it comes near (`to`).

#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace spiralcool {

/// How a check's value must relate to its limit.
enum class Compare {
  kAtLeast,  ///< value ≥ limit
  kAtMost,   ///< value ≤ limit
};

struct Check {
  std::string name;  ///< e.g. "coverage", "turn_spacing", "tube_min_clr", "leg_clearance"
  double value = 0;  ///< what was measured
  double limit = 0;  ///< the bound it is held to
  Compare compare = Compare::kAtLeast;
  bool pass = true;
  std::string channel;     ///< the channel it applies to; empty for a whole surface or part
  std::optional<Vec3> at;  ///< the place it concerns, where it concerns one
  std::string to;          ///< what a clearance is measured to ("part", "channel core-1", …)
  int bend = 0;            ///< the bend or LRA row (from 1) it concerns; 0 = none

  /// value ≥ limit − slack passes (slack absorbs rounding where the value was built to the limit).
  static Check at_least(std::string name, double value, double limit, double slack = 0) {
    return make(std::move(name), value, limit, Compare::kAtLeast, value >= limit - slack);
  }
  /// value ≤ limit + slack passes.
  static Check at_most(std::string name, double value, double limit, double slack = 0) {
    return make(std::move(name), value, limit, Compare::kAtMost, value <= limit + slack);
  }
  /// The same check, for one channel.
  Check& on(std::string channel_id) {
    channel = std::move(channel_id);
    return *this;
  }
  /// The same check, at a place (and near something, for a clearance).
  Check& near(const Vec3& place, std::string what = {}) {
    at = place;
    to = std::move(what);
    return *this;
  }

 private:
  static Check make(std::string name, double value, double limit, Compare compare, bool pass) {
    Check c;
    c.name = std::move(name);
    c.value = value;
    c.limit = limit;
    c.compare = compare;
    c.pass = pass;
    return c;
  }
};

/// ">=" or "<=", as report.json writes the comparison.
inline const char* to_string(Compare c) {
  return c == Compare::kAtLeast ? ">=" : "<=";
}

/// True when every check passed.
inline bool all_pass(const std::vector<Check>& checks) {
  for (const Check& c : checks)
    if (!c.pass) return false;
  return true;
}

}  // namespace spiralcool
