#include "cli/commands.h"

#include <OpenMesh/Core/System/config.h>
#include <unistd.h>
#include <CLI/Version.hpp>
#include <Eigen/Core>

#include <toml++/toml.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bending/channel_tubes.h"
#include "bending/legs.h"
#include "bending/tube_design.h"
#include "cli/job_file.h"
#include "core/errors.h"
#include "core/mesh/mesh_io.h"
#include "core/mold/part_pipeline.h"
#include "core/samples/parts.h"
#include "core/samples/shapes.h"
#include "core/surface/surface_pipeline.h"
#include "export/output_dir.h"
#include "export/ply.h"
#include "export/report.h"
#include "export/tables.h"
#include "step/step_part.h"

namespace fs = std::filesystem;

namespace spiralcool::cli {

namespace {

/// Progress lines go to stderr only when a person is watching.
class Progress {
 public:
  explicit Progress(bool quiet) : on_(!quiet && ::isatty(2)) {}
  void say(const std::string& what) const {
    if (on_) std::cerr << "spiralcool: " << what << "\n";
  }

 private:
  bool on_;
};

/// One stderr line per failed check: what, where, and how it misses its limit.
void say_failed(const Check& c, const std::string& where) {
  std::cerr << "spiralcool: check " << c.name << where << " failed: " << format_number(c.value)
            << " " << (c.compare == Compare::kAtLeast ? "<" : ">") << " " << format_number(c.limit)
            << "\n";
}

std::string channel_suffix(const std::string& channel) {
  return channel.empty() ? "" : " (channel " + channel + ")";
}

/// The tube checks that failed, once per limit (each place is in the report); true when none did.
bool say_failed_tube_checks(const TubeDesign& t, const std::string& channel) {
  bool pass = true;
  for (const auto& c : t.checks)
    if (!c.pass) {
      pass = false;
      if (!c.at) say_failed(c, channel_suffix(channel));
    }
  return pass;
}

/// The embedded working surfaces, by name.
bool is_embedded_surface(const std::string& name) {
  return name == "dome";
}

struct LoadedSurface {
  MeshReadResult read;
  fs::path input;  // empty for an embedded surface
};

LoadedSurface load_surface(const std::string& name) {
  LoadedSurface s;
  std::error_code ec;
  if (!fs::exists(name, ec) && is_embedded_surface(name)) {
    s.read.mesh = make_default_dome();
    s.read.format = "embedded";
    return s;
  }
  MeshReadOptions o;
  o.require_open_surface = true;
  s.read = read_mesh(name, o);
  s.input = name;
  return s;
}

}  // namespace

std::string version_text() {
  return std::string("spiralcool ") + SPIRALCOOL_VERSION + "\n" + "  OpenMesh " +
         std::to_string(OM_GET_VER) + "." + std::to_string(OM_GET_MAJ) + "\n" + "  Eigen " +
         std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
         std::to_string(EIGEN_MINOR_VERSION) + "\n" + "  CLI11 " + CLI11_VERSION + "\n" +
         "  nlohmann-json " + std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
         std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
         std::to_string(NLOHMANN_JSON_VERSION_PATCH) + "\n" + "  toml++ " +
         std::to_string(TOML_LIB_MAJOR) + "." + std::to_string(TOML_LIB_MINOR) + "." +
         std::to_string(TOML_LIB_PATCH) + "\n";
}

int run_bdm(const BdmFlags& f, const CommonFlags& common) {
  Progress progress(common.quiet);
  progress.say("reading " + f.surface);
  LoadedSurface s = load_surface(f.surface);
  if (!common.quiet)
    for (const auto& w : s.read.repairs.warnings)
      std::cerr << "warning: " << f.surface << ": " << w << "\n";
  progress.say("boundary distance, k = " + std::to_string(f.refine));
  BoundaryDistanceOptions o;
  o.refine = f.refine;
  const auto bdm = boundary_distance(s.read.mesh, o);
  if (!bdm.has_boundary)
    throw InputError(
        f.surface +
        ": the surface is closed (no boundary loop); bdm needs an open working surface");
  write_file_atomically(f.out, bdm_csv(s.read.mesh, bdm.distance, s.read.source_vertex), {s.input});
  progress.say("wrote " + f.out);
  return 0;
}

int run_spiral(const SpiralFlags& f, const CommonFlags& common) {
  if (f.pattern != "spiral" && f.pattern != "fermat")
    throw InputError("--pattern " + f.pattern + ": unknown pattern (allowed: spiral, fermat)");
  if (f.linking != "best" && f.linking != "drag" && f.linking != "winding")
    throw InputError("--linking " + f.linking + ": unknown linking (allowed: best, drag, winding)");
  Progress progress(common.quiet);
  // Refuse an --out that would swallow the input before any work is done.
  std::vector<fs::path> inputs;
  std::error_code ec;
  if (fs::exists(f.surface, ec)) inputs.push_back(f.surface);
  StagedDirectory out(f.out, inputs);

  progress.say("reading " + f.surface);
  LoadedSurface s = load_surface(f.surface);
  if (!common.quiet)
    for (const auto& w : s.read.repairs.warnings)
      std::cerr << "warning: " << f.surface << ": " << w << "\n";

  SurfacePipelineOptions o;
  o.refine = f.refine;
  o.spiral.pitch_mm = f.pitch_mm;
  if (f.margin_mm >= 0) o.spiral.margin_mm = f.margin_mm;
  o.spiral.bend_radius_mm = f.min_radius_mm;
  o.pattern = f.pattern == "fermat" ? Pattern::kFermat : Pattern::kSpiral;
  o.linking = f.linking == "drag"      ? Linking::kDrag
              : f.linking == "winding" ? Linking::kWinding
                                       : Linking::kBest;
  progress.say("boundary distance, decomposition and spirals");
  SurfaceDesign d;
  try {
    d = design_surface(s.read.mesh, o);
  } catch (const InputError& e) {
    throw InputError(f.surface + ": " + e.what());
  }

  SurfaceReportInputs ri;
  ri.command = "spiral";
  ri.surface = f.surface;
  ri.inputs = {{"surface", f.surface},
               {"pitch_mm", f.pitch_mm},
               {"margin_mm", f.margin_mm < 0 ? 0.5 * f.pitch_mm : f.margin_mm},
               {"margin_from", f.margin_mm < 0 ? "default: pitch / 2" : "given"},
               {"pattern", f.pattern},
               {"linking", f.linking},
               {"min_radius_mm", f.min_radius_mm},
               {"refine", f.refine}};
  write_file(out.file("axes.csv"), axes_csv(d.channels));
  write_file(out.file("regions.csv"), regions_csv("surface", d.face_region));
  write_file(out.file("report.json"),
             surface_report(ri, s.read.mesh, s.read.repairs, d).dump(2) + "\n");
  out.commit();
  progress.say("wrote " + f.out);

  if (!all_checks_pass(d)) {
    for (const auto& c : d.checks)
      if (!c.pass) say_failed(c, channel_suffix(c.channel));
    return 1;
  }
  return 0;
}

namespace {

TubeOptions tube_options_of(const Job& job) {
  TubeOptions o;
  o.od_mm = job.tube_od_mm;
  o.wall_mm = job.tube_wall_mm;
  o.fit.min_clr_mm = job.min_clr();
  o.fit.min_straight_mm = job.min_straight_mm;
  o.fit.tolerance_mm = job.tolerance_mm;
  o.process =
      job.bender_process == "rotary-draw" ? BendProcess::kRotaryDraw : BendProcess::kFreeform;
  o.rotary.dies_mm = job.dies();
  o.rotary.clamp_mm = std::max(job.clamp(), job.min_straight_mm);
  o.rotary.grip_mm = job.grip_mm;
  o.rotary.tail_mm = job.tail_mm;
  o.rotary.tolerance_mm = job.tolerance_mm;
  o.machine.springback_fixed_deg = job.springback_fixed_deg;
  o.machine.springback_per_deg = job.springback_per_deg;
  o.machine.elongation_per_bend_mm = job.elongation_per_bend_mm;
  o.machine.rotation_ccw = job.rotation == "ccw";
  o.machine.from_start = job.bend_from == "start";
  o.machine.grip_mm = job.grip_mm;
  o.machine.tail_mm = job.tail_mm;
  return o;
}

/// A part: an embedded one by name, else a closed (or open-shell) mesh file.
struct LoadedPart {
  Mesh mesh;
  std::string source;
  fs::path input;  // empty for an embedded part
};

LoadedPart load_part(const std::string& name, double deflection_mm) {
  LoadedPart p;
  p.source = name;
  std::error_code ec;
  const auto names = embedded_part_names();
  if (!fs::exists(name, ec) && std::find(names.begin(), names.end(), name) != names.end()) {
    p.mesh = make_embedded_part(name);
    return p;
  }
  if (!fs::exists(name, ec))
    throw InputError(name + ": no such file, and not an embedded part (helmet, phone-cover)");
  StepReadOptions so;
  so.deflection_mm = deflection_mm;
  MeshReadResult r = is_step_path(name) ? read_step_part(name, so) : read_mesh(name);
  for (const auto& w : r.repairs.warnings) std::cerr << "warning: " << name << ": " << w << "\n";
  p.mesh = std::move(r.mesh);
  p.input = name;
  return p;
}

}  // namespace

int run_run(const RunFlags& f, const CommonFlags& common) {
  Progress progress(common.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  Job job;
  if (!f.job.empty()) {
    std::error_code ec;
    if (!fs::exists(f.job, ec)) throw InputError(f.job + ": no such job file");
    job = read_job(f.job);
  } else {
    const auto names = embedded_part_names();
    const bool embedded =
        f.part.empty() || std::find(names.begin(), names.end(), f.part) != names.end();
    job = embedded_job(embedded && !f.part.empty() ? f.part : "helmet");
    if (!embedded) {
      job.part_builtin.clear();
      job.depth_mm.reset();
      job.pitch_mm.reset();
    }
  }
  if (!f.part.empty()) {
    job.part_file = f.part;
    job.part_builtin.clear();
  }
  if (!f.out.empty()) job.out_dir = f.out;
  echo_job(job);
  const std::string part_name = !job.part_file.empty() ? job.part_file : job.part_builtin;

  std::vector<fs::path> inputs;
  std::error_code ec;
  if (fs::exists(part_name, ec)) inputs.push_back(part_name);
  if (!f.job.empty()) inputs.push_back(f.job);
  StagedDirectory out(job.out_dir, inputs);

  progress.say("reading " + part_name);
  LoadedPart part = load_part(part_name, job.deflection_mm);
  const auto t1 = std::chrono::steady_clock::now();

  PartPipelineOptions o;
  o.rules.mold = job.mold;
  o.rules.plastic = job.plastic;
  o.rules.wall_mm = job.thickness_mm;
  o.rules.cycle_s = job.cycle_time_s;
  o.rules.bore_mm = job.bore_mm;
  o.rules.depth_reduction = job.depth_reduction;
  o.rules.max_delta_t = job.max_delta_t;
  o.rules.max_pitch_bores = job.max_pitch_bores;
  o.rules.depth_mm = job.depth_mm;
  o.rules.pitch_mm = job.pitch_mm;
  o.halves.draw = Vec3(job.draw[0], job.draw[1], job.draw[2]);
  o.halves.parting_height_mm = job.parting_height_mm;
  o.parting_clearance_mm = job.parting_clearance_mm;
  o.halves.block = job.block;
  o.surface.pattern = job.pattern == "fermat" ? Pattern::kFermat : Pattern::kSpiral;
  o.surface.linking = job.linking == "drag"      ? Linking::kDrag
                      : job.linking == "winding" ? Linking::kWinding
                                                 : Linking::kBest;
  o.surface.spiral.margin_mm = job.margin_mm;
  // No turn tighter than the bender's smallest radius: the freeform minimum, or the smallest die.
  const double bend_radius = bend_radius_mm(tube_options_of(job));
  o.surface.spiral.bend_radius_mm = std::max(job.min_radius_mm, bend_radius);
  o.surface.min_turn_gap_mm = job.tube_od_mm + job.min_tube_gap_mm;
  o.block_margin_mm = job.block_margin_mm;
  o.tube_radius_mm = 0.5 * job.tube_od_mm;
  auto vec = [](const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); };
  for (size_t i = 0; i < job.ejector_pins.size(); ++i) {
    const auto& p = job.ejector_pins[i];
    KeepOut z;
    z.name = "ejector pin " + std::to_string(i + 1);
    z.at = vec(p.at);
    z.direction = vec(p.direction);
    z.diameter_mm = p.diameter_mm;
    z.clearance_mm = p.clearance_mm;
    o.keep_outs.push_back(z);
  }
  for (size_t i = 0; i < job.keep_outs.size(); ++i) {
    const auto& k = job.keep_outs[i];
    KeepOut z;
    z.name = "keep-out " + std::to_string(i + 1);
    z.kind = k.is_box ? KeepOut::Kind::kBox : KeepOut::Kind::kCylinder;
    z.lo = Vec3(k.box[0], k.box[1], k.box[2]);
    z.hi = Vec3(k.box[3], k.box[4], k.box[5]);
    z.at = vec(k.at);
    z.direction = vec(k.direction);
    z.diameter_mm = k.diameter_mm;
    z.clearance_mm = k.clearance_mm;
    o.keep_outs.push_back(z);
  }

  progress.say("design rules, offset, mold halves, spirals");
  PartDesign d;
  try {
    d = design_part(part.mesh, o);
  } catch (const InputError& e) {
    throw InputError(part_name + ": " + e.what());
  }
  if (!d.part_closed && !common.quiet)
    std::cerr << "warning: " << part_name
              << ": the part is open (not a solid); it is offset as a shell, on both sides\n";
  const auto t2 = std::chrono::steady_clock::now();

  std::vector<PlySurface> ply;
  std::string regions = "surface,face,region\n";
  for (const auto& s : d.surfaces) {
    ply.push_back({s.name, &s.mesh, &s.design.bdm.distance, &s.design.face_region});
    const std::string rows = regions_csv(s.name, s.design.face_region);
    regions += rows.substr(rows.find('\n') + 1);
  }
  // The bending stage: every channel's legs out of the block, its tube and its tables.
  const TubeOptions tube_options = tube_options_of(job);
  const Vec3 draw = o.halves.draw.normalized();
  std::vector<ChannelTubeInput> to_bend;
  for (size_t i = 0; i < d.channels.size(); ++i)
    to_bend.push_back({d.channels[i].id, d.channels[i].points,
                       d.channel_surface[i].rfind("cavity", 0) == 0 ? draw : Vec3(-draw),
                       o.surface.pattern == Pattern::kFermat});
  ChannelTubesOptions bo;
  bo.tube = tube_options;
  bo.legs.block = d.block;
  // Legs are exact arcs, not fitted: the bender's own radius (the smallest die on rotary-draw).
  bo.legs.bend_radius_mm = bend_radius;
  // Between the two turns of a two-arc leg, a rotary-draw bender needs its clamp length; a
  // free-form one a short straight.
  bo.via_mm = job.bender_process == "rotary-draw" ? job.clamp() : 0.25 * bend_radius;
  bo.draw = draw;
  bo.part = &part.mesh;
  bo.zones = o.keep_outs;
  bo.clearance.tube_od_mm = job.tube_od_mm;
  bo.clearance.min_tube_gap_mm = job.min_tube_gap_mm;
  bo.clearance.min_steel_mm = job.min_steel_mm;
  std::vector<ChannelTube> bent;
  try {
    bent = design_channel_tubes(to_bend, bo);
  } catch (const InputError& e) {
    throw DesignError(e.what());
  }
  std::vector<TubeDesign> tubes;
  std::vector<ChannelRoute> routes;
  for (size_t i = 0; i < bent.size(); ++i) {
    // The axis as the tube follows it (an end shortened where its leg could not keep clear).
    ChannelAxis& c = d.channels[i];
    if (bent[i].trimmed_inlet_mm > 0 || bent[i].trimmed_outlet_mm > 0) {
      c.points = bent[i].axis;
      c.length_mm = bent[i].tube.fit.axis_length_mm;
    }
    const TubeDesign& t = bent[i].tube;
    write_file(out.file("tube_" + c.id + "_xyz.csv"), tube_xyz_csv(t.fit.path));
    write_file(out.file("tube_" + c.id + "_lra.csv"), tube_lra_csv(t.fit.lra));
    write_file(out.file("tube_" + c.id + "_machine.csv"), tube_machine_csv(t.machine));
    tubes.push_back(t);
    routes.push_back(bent[i].route);
    routes.back().trimmed_inlet_mm = bent[i].trimmed_inlet_mm;
    routes.back().trimmed_outlet_mm = bent[i].trimmed_outlet_mm;
  }
  const auto t_tubes = std::chrono::steady_clock::now();
  write_file(out.file("working_surfaces.ply"), working_surfaces_ply(ply));
  write_file(out.file("axes.csv"), axes_csv(d.channels));
  write_file(out.file("regions.csv"), regions);
  const auto t3 = std::chrono::steady_clock::now();
  auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  const std::map<std::string, double> extra = {
      {"read_part", ms(t0, t1)}, {"tubes", ms(t2, t_tubes)}, {"write", ms(t_tubes, t3)}};
  write_file(
      out.file("report.json"),
      part_report(job.echo, part.source, part.mesh, d, tubes, tube_options, routes, extra).dump(2) +
          "\n");
  out.commit();
  progress.say("wrote " + job.out_dir);

  bool tubes_pass = true;
  for (size_t i = 0; i < tubes.size(); ++i)
    tubes_pass = say_failed_tube_checks(tubes[i], d.channels[i].id) && tubes_pass;
  if (!all_checks_pass(d) || !tubes_pass) {
    for (const auto& s : d.surfaces)
      for (const auto& c : s.design.checks)
        if (!c.pass) say_failed(c, " on " + s.name + channel_suffix(c.channel));
    return 1;
  }
  return 0;
}

namespace {

/// axes.csv as written by `run` and `spiral`: channel,point,x,y,z, channels in order of first row.
std::vector<std::pair<std::string, std::vector<Vec3>>> read_axes_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be opened");
  std::string line;
  if (!std::getline(in, line) || line.rfind("channel,point,x,y,z", 0) != 0)
    throw InputError(path + ": line 1: expected the header channel,point,x,y,z");
  std::vector<std::pair<std::string, std::vector<Vec3>>> axes;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty() || line == "\r") continue;
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (cells.size() < 5)
      throw InputError(path + ": line " + std::to_string(n) + ": expected 5 columns");
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      char* end = nullptr;
      p[k] = std::strtod(cells[2 + k].c_str(), &end);
      if (end == cells[2 + k].c_str() || !std::isfinite(p[k]))
        throw InputError(path + ": line " + std::to_string(n) +
                         ": not a finite number: " + cells[2 + k]);
    }
    if (axes.empty() || axes.back().first != cells[0]) {
      for (const auto& a : axes)
        if (a.first == cells[0])
          throw InputError(path + ": line " + std::to_string(n) + ": channel " + cells[0] +
                           " continues after another channel");
      axes.push_back({cells[0], {}});
    }
    axes.back().second.push_back(p);
  }
  if (axes.empty()) throw InputError(path + ": no axis points");
  return axes;
}

}  // namespace

int run_bend(const BendFlags& f, const CommonFlags& common) {
  Progress progress(common.quiet);
  Job job = embedded_job("helmet");
  if (!f.job.empty()) job = read_job(f.job);
  if (f.od_mm > 0) job.tube_od_mm = f.od_mm;
  if (f.wall_mm > 0) job.tube_wall_mm = f.wall_mm;
  if (f.min_clr_mm > 0) job.min_clr_mm = f.min_clr_mm;
  if (f.tolerance_mm > 0) job.tolerance_mm = f.tolerance_mm;
  if (f.min_straight_mm >= 0) job.min_straight_mm = f.min_straight_mm;
  if (!f.process.empty()) job.bender_process = f.process;
  if (!f.dies.empty()) job.dies_mm = f.dies;
  if (f.clamp_mm >= 0) job.clamp_mm = f.clamp_mm;
  if (!(2 * job.tube_wall_mm < job.tube_od_mm))
    throw InputError("--wall: must be less than half the --od");
  echo_job(job);
  std::vector<fs::path> inputs = {f.axes};
  if (!f.job.empty()) inputs.push_back(f.job);
  StagedDirectory out(f.out, inputs);
  const auto axes = read_axes_csv(f.axes);
  const TubeOptions o = tube_options_of(job);
  nlohmann::json channels = nlohmann::json::array(), checks = nlohmann::json::array();
  bool pass = true;
  for (const auto& [id, points] : axes) {
    progress.say("bending " + id);
    TubeDesign t;
    try {
      t = design_tube(points, o);
    } catch (const InputError& e) {
      throw InputError(f.axes + ": channel " + id + ": " + e.what());
    }
    write_file(out.file("tube_" + id + "_xyz.csv"), tube_xyz_csv(t.fit.path));
    write_file(out.file("tube_" + id + "_lra.csv"), tube_lra_csv(t.fit.lra));
    write_file(out.file("tube_" + id + "_machine.csv"), tube_machine_csv(t.machine));
    channels.push_back(
        {{"id", id}, {"axis_length_mm", t.fit.axis_length_mm}, {"tube", tube_block(t, o)}});
    append_tube_checks(checks, t, id);
    pass = say_failed_tube_checks(t, id) && pass;
  }
  nlohmann::json report = {
      {"version", SPIRALCOOL_VERSION},
      {"command", "bend"},
      {"inputs", {{"axes", f.axes}, {"tube", job.echo["tube"]}, {"bender", job.echo["bender"]}}},
      {"channels", channels},
      {"checks", checks}};
  write_file(out.file("report.json"), report.dump(2) + "\n");
  out.commit();
  progress.say("wrote " + f.out);
  return pass ? 0 : 1;
}

}  // namespace spiralcool::cli
