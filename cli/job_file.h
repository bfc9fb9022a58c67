#pragma once
/// \file job_file.h
/// The job file of the contract (TOML): sections [part], [material], [process], [channel], [tube],
/// [bender], [mold], [[ejector_pin]], [[keep_out]], [output]. Every key is declared once, in the
/// key table of job_file.cpp — its section, name, type, default, range or allowed values, the
/// field of Job it sets and a line of help — and reading, the refusal of unknown keys and the
/// echo into report.json (`Job::echo`) all come from that table. Unknown sections and keys, and
/// values of the wrong type or out of range, are refused with the file, the key and what was
/// expected.

#include <array>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/mold/materials.h"

namespace spiralcool::cli {

/// One [[ejector_pin]]; the defaults are those of the key table.
struct EjectorPin {
  EjectorPin();
  std::array<double, 3> at, direction;
  double diameter_mm, clearance_mm;
};

/// One [[keep_out]]: a box, or a cylinder {at, direction, diameter}; defaults from the key table.
struct KeepOutSpec {
  KeepOutSpec();
  bool is_box = true;
  std::array<double, 6> box;
  std::array<double, 3> at, direction;
  double diameter_mm, clearance_mm;
};

/// A job: every key of the job file. The default of each field is the one its key declares in the
/// key table (Job() sets them all: the defaults for a part file); embedded_job() adds an embedded
/// part's case-study values.
struct Job {
  Job();
  // [part]
  std::string part_file;     ///< a mesh or STEP file (relative to the job file's folder), or empty
  std::string part_builtin;  ///< "helmet", "phone-cover", or empty when part_file is given
  std::array<double, 3> draw;
  double thickness_mm;
  double deflection_mm;  ///< STEP tessellation: BRepMesh linear deflection
  // [material]
  MoldMaterial mold;
  PlasticMaterial plastic;
  std::optional<double> eject_temp_c, melt_temp_c;  ///< folded into `plastic` when read
  // [process]
  double cycle_time_s, coolant_temp_c, flow_lpm;
  std::optional<double> target_reynolds;
  double max_coolant_rise_c;
  bool latent_heat;  ///< add the plastic's heat of crystallisation to the heat per cycle
  // [channel]
  double bore_mm;
  std::optional<double> depth_mm, pitch_mm, margin_mm;  ///< none: "auto"
  std::optional<double> max_standoff_mm;                ///< none: "auto", half the bend radius
  double max_delta_t, depth_reduction, max_pitch_bores;
  std::string pattern, linking;
  double min_radius_mm;
  // [mold]
  std::optional<std::array<double, 6>> block;  ///< none: "auto"
  double block_margin_mm, min_steel_mm, min_tube_gap_mm, fitting_length_mm;
  std::optional<double> parting_height_mm, parting_clearance_mm;  ///< none: "auto"
  std::vector<EjectorPin> ejector_pins;
  std::vector<KeepOutSpec> keep_outs;
  // [tube]
  double tube_od_mm, tube_wall_mm;
  std::string tube_material;
  // [bender]
  std::string bender_process;
  std::optional<double> min_clr_mm;  ///< none: 3 × OD
  double min_straight_mm, tolerance_mm, grip_mm, tail_mm, max_angle_deg;
  double springback_fixed_deg, springback_per_deg, elongation_per_bend_mm;
  std::string rotation, bend_from;  ///< bend_from: "auto", "start" or "end"
  double head_radius_mm, head_length_mm;
  std::vector<double> dies_mm;     ///< rotary-draw die radii; none: one die at min_clr()
  std::optional<double> clamp_mm;  ///< rotary-draw clamp length; none: 3 × OD
  double min_clr() const { return min_clr_mm ? *min_clr_mm : 3.0 * tube_od_mm; }
  /// The tube's inner diameter, where the coolant runs: od − 2 × wall.
  double tube_inner_mm() const { return tube_od_mm - 2 * tube_wall_mm; }
  std::vector<double> dies() const {
    return dies_mm.empty() ? std::vector<double>{min_clr()} : dies_mm;
  }
  double clamp() const { return clamp_mm ? *clamp_mm : 3.0 * tube_od_mm; }
  // [output]
  std::string out_dir;
  bool step, drawings, suggest_tube;

  /// The part to run: the file, else the embedded part's name.
  const std::string& part() const { return part_file.empty() ? part_builtin : part_file; }
  /// Every key the job file or a flag set, "section.key", and how a message names it
  /// ("job.toml: [bender] dies", "--die").
  std::map<std::string, std::string> given;
  /// How a message names a key: where it was given, else "[section] key".
  std::string where(const std::string& section_key) const;
  /// What reading the job noticed that is not an error, for the caller to print as warnings.
  std::vector<std::string> warnings;
  /// The job as run: every section with its defaults filled in, and where each value came from.
  nlohmann::json echo;
};

/// The job for an embedded part: its materials, process and channel values (the paper's cases).
Job embedded_job(const std::string& part);

/// The job for PART as the command line names it: an embedded part's job (unless a file of that
/// name exists), else the defaults with that file as the part.
Job part_job(const std::string& part);

/// True for the name of an embedded part ("helmet", "phone-cover").
bool is_embedded_part(const std::string& name);

/// Reads a job file. Its keys go over the defaults of its part ([part] builtin or file; helmet
/// when it names none) — or, when `part` is given (the command line's PART), over part_job(part):
/// the command line's part wins over the job's [part] file and builtin, which then only leave a
/// warning in Job::warnings; every other key still applies. A relative [part] file is taken from
/// the job file's folder. The job is checked (check_job) and echoed.
/// \throw InputError "FILE: [section] key: problem" for a syntax error, an unknown section or key,
/// a value of the wrong type or out of range, or keys that contradict each other.
Job read_job(const std::string& path, const std::string& part = "");

/// Checks the keys that depend on each other (the tube's wall and OD, the bender's dies, clamp and
/// radius against its process, the channel depth against the bore), naming each key by
/// Job::where(). Call again after flags change a job.
/// \throw InputError for a contradiction.
void check_job(const Job& job);

/// The coolant runs in the tube, so the bore D of the design rules and of the flow is the tube's
/// inner diameter. Given both [channel] bore and [tube] od, they must agree within 0.005 mm, else
/// InputError naming both; given the od only, the bore follows it; otherwise the od follows the
/// bore (the part's or the given one) at the job's wall: the helmet's 10 mm bore gives a 12 × 1
/// tube, the phone cover's 8 mm a 10 × 1, a bore of 8 with a wall of 1.5 an 11 × 1.5.
void match_bore_and_tube(Job& job);

/// Every key of the job file as a Markdown table — key, default, what it accepts, meaning — from
/// the key table (`spiralcool run --list-keys`).
std::string job_keys_table();

/// Fills `job.echo` from the job's values.
void echo_job(Job& job);

}  // namespace spiralcool::cli
