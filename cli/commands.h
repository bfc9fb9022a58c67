#pragma once
/// \file commands.h
/// The subcommands of `spiralcool`: each reads its inputs, calls the pipeline, writes its outputs
/// all-or-nothing and returns the exit status of the contract (0 done, 1 a check failed).

#include <optional>
#include <string>
#include <vector>

namespace spiralcool::cli {

struct CommonFlags {
  bool quiet = false;
};

struct BdmFlags {
  std::string surface;
  std::string out;
  int refine = 3;
};

struct SpiralFlags {
  std::string surface;
  std::string out;
  double pitch_mm = 0;
  std::optional<double> margin_mm;  ///< none: W / 2
  std::string pattern = "spiral";
  std::string linking = "best";
  double min_radius_mm = 0;
  std::optional<double> min_separation_mm;  ///< none: W / 2
  int refine = 3;
};

struct RunFlags {
  std::string part;        ///< file or embedded name; empty: the job's, else helmet
  std::string job;         ///< job file, or empty
  std::string out;         ///< empty: the job's [output] dir
  bool list_keys = false;  ///< print the job file's keys and exit
};

struct BendFlags {
  std::string axes;  ///< axes.csv
  std::string out;
  std::string job;  ///< optional: its [tube] and [bender]
  /// Each over the job's value when given.
  std::optional<double> od_mm, wall_mm, min_clr_mm, tolerance_mm, min_straight_mm;
  std::string process;       ///< "freeform" or "rotary-draw"; empty: the job's
  std::vector<double> dies;  ///< rotary-draw die radii; empty: the job's
  std::optional<double> clamp_mm;
};

int run_bdm(const BdmFlags& flags, const CommonFlags& common);
int run_spiral(const SpiralFlags& flags, const CommonFlags& common);
int run_run(const RunFlags& flags, const CommonFlags& common);
int run_bend(const BendFlags& flags, const CommonFlags& common);

/// "spiralcool 0.1.0" and the versions of the libraries it was built with.
std::string version_text();

}  // namespace spiralcool::cli
