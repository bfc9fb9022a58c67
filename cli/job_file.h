#pragma once
/// \file job_file.h
/// The job file of the contract (TOML): sections [part], [material], [process], [channel], [tube],
/// [bender], [mold], [[ejector_pin]], [[keep_out]], [output]. Unknown sections and keys, and values
/// of the wrong type, are refused with the file, the key and what was expected; every key has a
/// default, and the job as run — defaults filled in — is echoed into the report.

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/mold/materials.h"

namespace spiralcool::cli {

struct EjectorPin {
  std::array<double, 3> at{}, direction{0, 0, -1};
  double diameter_mm = 6, clearance_mm = 3;
};

struct KeepOutSpec {
  bool is_box = true;
  std::array<double, 6> box{};
  std::array<double, 3> at{}, direction{0, 0, -1};
  double diameter_mm = 0, clearance_mm = 0;
};

struct Job {
  // [part]
  std::string part_file;     ///< a mesh or STEP file, or empty
  std::string part_builtin;  ///< "helmet", "phone-cover", or empty
  std::array<double, 3> draw{0, 0, 1};
  double thickness_mm = 2.5;
  double deflection_mm = 0.1;  ///< STEP tessellation: BRepMesh linear deflection
  // [material]
  MoldMaterial mold;
  PlasticMaterial plastic;
  // [process]
  double cycle_time_s = 20, coolant_temp_c = 25, flow_lpm = 6;
  std::optional<double> target_reynolds;
  // [channel]
  double bore_mm = 10;
  std::optional<double> depth_mm, pitch_mm, margin_mm;  ///< none: "auto"
  double max_delta_t = 10, depth_reduction = 0.10, max_pitch_bores = 3;
  std::string pattern = "spiral", linking = "best";
  double min_radius_mm = 0;
  // [mold]
  std::optional<std::array<double, 6>> block;  ///< none: "auto"
  double block_margin_mm = 40, min_steel_mm = 3, min_tube_gap_mm = 3;
  std::optional<double> parting_height_mm, parting_clearance_mm;
  std::vector<EjectorPin> ejector_pins;
  std::vector<KeepOutSpec> keep_outs;
  // [tube]
  double tube_od_mm = 12, tube_wall_mm = 1;
  std::string tube_material = "Cu-DHP R220";
  // [bender]
  std::string bender_process = "freeform";
  std::optional<double> min_clr_mm;  ///< none: 3 × OD
  double min_straight_mm = 0, tolerance_mm = 0.5, grip_mm = 0, tail_mm = 0, max_angle_deg = 180;
  double springback_fixed_deg = 0, springback_per_deg = 0, elongation_per_bend_mm = 0;
  std::string rotation = "ccw", bend_from = "start";
  double min_clr() const { return min_clr_mm ? *min_clr_mm : 3.0 * tube_od_mm; }
  std::vector<double> dies_mm;     ///< rotary-draw die radii; none: one die at min_clr()
  std::optional<double> clamp_mm;  ///< rotary-draw clamp length; none: 3 × OD
  std::vector<double> dies() const {
    return dies_mm.empty() ? std::vector<double>{min_clr()} : dies_mm;
  }
  double clamp() const { return clamp_mm ? *clamp_mm : 3.0 * tube_od_mm; }
  // [output]
  std::string out_dir = "out";
  bool step = true, drawings = true;
  /// The job as run: every section with its defaults filled in, and where each value came from.
  nlohmann::json echo;
};

/// The job for an embedded part: its materials, process and channel values (the paper's cases).
Job embedded_job(const std::string& part);

/// Reads a job file over the defaults of `base` (embedded_job(builtin) when the file names one).
/// \throw InputError "FILE: [section] key: problem" for a syntax error, an unknown section or key,
/// or a value of the wrong type or out of range.
Job read_job(const std::string& path);

/// Fills `job.echo` from the job's values.
void echo_job(Job& job);

}  // namespace spiralcool::cli
