#include "cli/commands.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bending/arc_fit.h"
#include "bending/bend_sequence.h"
#include "bending/block_fit.h"
#include "bending/channel_tubes.h"
#include "bending/flow.h"
#include "bending/heat.h"
#include "bending/legs.h"
#include "bending/tube_clearance.h"
#include "bending/tube_design.h"
#include "bending/tube_suggestion.h"
#include "cli/console.h"
#include "cli/job_file.h"
#include "core/errors.h"
#include "core/format.h"
#include "core/mesh/closest_point.h"
#include "core/mesh/mesh_io.h"
#include "core/mold/part_pipeline.h"
#include "core/samples/parts.h"
#include "core/samples/shapes.h"
#include "core/surface/surface_pipeline.h"
#include "export/bend_report.h"
#include "export/export_error.h"
#include "export/mold_overview.h"
#include "export/output_dir.h"
#include "export/ply.h"
#include "export/report.h"
#include "export/report_page.h"
#include "export/surface_map.h"
#include "export/tables.h"
#include "export/tube_drawing.h"
#include "step/step_api.h"

namespace fs = std::filesystem;

namespace spiralcool::cli {

namespace {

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
  if (fs::is_directory(name, ec)) throw InputError(name + ": is a directory, not a mesh file");
  MeshReadOptions o;
  o.require_open_surface = true;
  s.read = read_mesh(name, o);
  s.input = name;
  return s;
}

Pattern pattern_of(const std::string& name) {
  return name == "fermat" ? Pattern::kFermat : Pattern::kSpiral;
}

Linking linking_of(const std::string& name) {
  return name == "drag"      ? Linking::kDrag
         : name == "winding" ? Linking::kWinding
         : name == "rings"   ? Linking::kRings
                             : Linking::kBest;
}

/// An error of the bending stage, led by what to change: the springback keys (or flags) when the
/// springback turned a bend out of (0, 180], else `from` (the job file, if any); then `context`
/// (the part or the axes file and channel).
InputError bending_error(const InputError& e, const Job& job, const std::string& from,
                         const std::string& context) {
  const std::string what = e.what();
  if (what.find("springback") == std::string::npos) return InputError(from + context + what);
  std::string keys;
  for (const char* k : {"bender.springback_fixed", "bender.springback_per_deg"})
    if (job.given.count(k)) keys += (keys.empty() ? "" : ", ") + job.where(k);
  if (keys.empty()) keys = "[bender] springback_fixed, springback_per_deg";
  return InputError(keys + ": " + context + what);
}

/// The tube tables of one channel.
void write_tube_tables(const StagedDirectory& out, const std::string& id, const TubeDesign& t) {
  write_file(out.file("tube_" + id + "_xyz.csv"), tube_xyz_csv(t.fit.path));
  write_file(out.file("tube_" + id + "_lra.csv"), tube_lra_csv(t.fit.lra));
  write_file(out.file("tube_" + id + "_machine.csv"), tube_machine_csv(t.machine));
}

/// The axis' standoff from its working surface, one value per point; none for an axis whose
/// points changed since (shortened for its legs).
std::vector<double> standoff_of(const ChannelAxis& a) {
  return a.standoff_mm.size() == a.points.size() ? a.standoff_mm : std::vector<double>();
}

/// A channel as its map draws it: the axis, its standoff, and the failed checks with a place —
/// every one of `own` (the channel's tube checks) and those of `shared` naming the channel.
MapChannel map_channel(const ChannelAxis& a, const std::vector<Check>& own,
                       const std::vector<Check>& shared) {
  MapChannel m{a.id, a.points, standoff_of(a), {}};
  for (const Check& c : own)
    if (!c.pass && c.at) m.marks.push_back({*c.at, c.name});
  for (const Check& c : shared)
    if (!c.pass && c.at && c.channel == a.id) m.marks.push_back({*c.at, c.name});
  return m;
}

}  // namespace

int run_bdm(const BdmFlags& f, const CommonFlags& common) {
  const Console console(common.quiet);
  std::error_code ec;
  check_output_file(f.out, {fs::exists(f.surface, ec) ? fs::path(f.surface) : fs::path()});
  console.progress("reading " + f.surface);
  LoadedSurface s = load_surface(f.surface);
  for (const auto& w : s.read.repairs.warnings) console.warning(f.surface + ": " + w);
  console.progress("boundary distance, k = " + std::to_string(f.refine));
  BoundaryDistanceOptions o;
  o.refine = f.refine;
  const auto bdm = boundary_distance(s.read.mesh, o);
  if (!bdm.has_boundary)
    throw InputError(
        f.surface +
        ": the surface is closed (no boundary loop); bdm needs an open working surface");
  write_file_atomically(f.out, bdm_csv(s.read.mesh, bdm.distance, s.read.source_vertex), {s.input});
  console.progress("wrote " + f.out);
  return 0;
}

int run_spiral(const SpiralFlags& f, const CommonFlags& common) {
  if (f.pattern != "spiral" && f.pattern != "fermat")
    throw InputError("--pattern " + f.pattern + ": unknown pattern (allowed: spiral, fermat)");
  if (f.linking != "best" && f.linking != "drag" && f.linking != "winding" && f.linking != "rings")
    throw InputError("--linking " + f.linking +
                     ": unknown linking (allowed: best, drag, winding, rings)");
  const Console console(common.quiet);
  // Refuse an --out that would swallow the input before any work is done.
  std::vector<fs::path> inputs;
  std::error_code ec;
  if (fs::exists(f.surface, ec)) inputs.push_back(f.surface);
  StagedDirectory out(f.out, inputs);

  console.progress("reading " + f.surface);
  LoadedSurface s = load_surface(f.surface);
  for (const auto& w : s.read.repairs.warnings) console.warning(f.surface + ": " + w);

  SurfacePipelineOptions o;
  o.refine = f.refine;
  o.spiral.pitch_mm = f.pitch_mm;
  o.spiral.margin_mm = f.margin_mm;
  o.spiral.bend_radius_mm = f.min_radius_mm;
  o.min_separation_mm = f.min_separation_mm;
  o.pattern = pattern_of(f.pattern);
  o.linking = linking_of(f.linking);
  console.progress("boundary distance, decomposition and spirals");
  SurfaceDesign d;
  try {
    d = design_surface(s.read.mesh, o);
  } catch (const InputError& e) {
    throw InputError(f.surface + ": " + e.what());
  } catch (const DesignError& e) {
    throw DesignError(f.surface + ": " + e.what());
  }

  SurfaceReportInputs ri;
  ri.command = "spiral";
  ri.surface = f.surface;
  ri.inputs = {{"surface", f.surface},
               {"pitch_mm", f.pitch_mm},
               {"margin_mm", o.spiral.margin()},
               {"margin_from", f.margin_mm ? "given" : "default: pitch / 2"},
               {"pattern", f.pattern},
               {"linking", f.linking},
               {"min_radius_mm", f.min_radius_mm},
               {"min_separation_mm", o.min_separation()},
               {"min_separation_from", f.min_separation_mm ? "given" : "default: pitch / 2"},
               {"refine", f.refine}};
  write_file(out.file("axes.csv"), axes_csv(d.channels));
  write_file(out.file("regions.csv"), regions_csv("surface", d.face_region));
  std::vector<MapChannel> map;
  for (const auto& c : d.channels) map.push_back(map_channel(c, {}, d.checks));
  write_file(out.file("maps/surface.svg"),
             surface_map_svg({"surface", &s.read.mesh, &d.bdm.distance, &d.face_region}, map));
  write_file(out.file("report.json"),
             surface_report(ri, s.read.mesh, s.read.repairs, d).dump(2) + "\n");
  out.commit();
  console.progress("wrote " + f.out);
  for (const auto& c : d.checks) console.failed(c);
  // A surface with no channel at all is not a design that passed, whatever its checks say (a
  // coverage of nothing over nothing is 1): say why, region by region.
  if (d.channels.empty()) {
    std::string why;
    for (const RegionOutcome& r : d.outcomes)
      why += (why.empty() ? "" : "; ") + std::string("region ") + std::to_string(r.region) + " " +
             r.status + (r.detail.empty() ? "" : " (" + r.detail + ")");
    console.failure(f.surface + ": no channel fits (pitch " + short_number(f.pitch_mm) + " mm)" +
                    (why.empty() ? ": no region to lay one in" : ": " + why));
    return 1;
  }
  return all_checks_pass(d) ? 0 : 1;
}

namespace {

// `run`, step by step: job → part options → part design → tube options → tubes → outputs.

/// Refuses a path that is missing or a directory, naming it as `what`.
void require_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path + ": no such " + what);
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not a " + what);
}

/// The job as `run` runs it: the job file over its part's defaults — or over PART's, when the
/// command line names one (it wins over the job's [part]) — or PART's job alone; --out over it.
Job run_job(const RunFlags& f, const Console& console) {
  Job job;
  if (!f.job.empty()) {
    require_file(f.job, "job file");
    job = read_job(f.job, f.part);
    for (const auto& w : job.warnings) console.warning(w);
  } else {
    job = part_job(f.part.empty() ? "helmet" : f.part);
  }
  if (!f.out.empty()) job.out_dir = f.out;
  echo_job(job);
  return job;
}

/// The files `run` reads, which its output directory must not hold.
std::vector<fs::path> run_inputs(const Job& job, const RunFlags& f) {
  std::vector<fs::path> inputs;
  if (!job.part_file.empty()) inputs.push_back(job.part_file);
  if (!f.job.empty()) inputs.push_back(f.job);
  return inputs;
}

/// A part: an embedded one by name, else a closed (or open-shell) mesh or STEP file.
struct LoadedPart {
  Mesh mesh;
  std::string source;  ///< the file or the embedded part's name
  std::string from;    ///< "JOB: " when the job file names the part or sets what the part meets
};

LoadedPart load_part(const Job& job, const RunFlags& f, const Console& console) {
  LoadedPart p;
  p.source = job.part();
  p.from = f.job.empty() ? "" : f.job + ": ";
  if (!job.part_builtin.empty()) {
    p.mesh = make_embedded_part(job.part_builtin);
    return p;
  }
  // An error about a file the job names names the job and its key too.
  const auto given = job.given.find("part.file");
  const std::string key = given == job.given.end() ? "" : given->second + ": ";
  std::error_code ec;
  if (!fs::exists(p.source, ec)) {
    std::string names;
    for (const std::string& n : embedded_part_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError(key + p.source +
                     (key.empty() ? ": no such file, and not an embedded part (" + names + ")"
                                  : ": no such file"));
  }
  if (fs::is_directory(p.source, ec))
    throw InputError(key + p.source + ": is a directory, not a part file");
  StepReadOptions so;
  so.deflection_mm = job.deflection_mm;
  MeshReadResult r;
  try {
    r = is_step_path(p.source) ? step_api().read_step_part(p.source, so) : read_mesh(p.source);
  } catch (const InputError& e) {
    throw InputError(key + e.what());
  }
  for (const auto& w : r.repairs.warnings) console.warning(p.source + ": " + w);
  p.mesh = std::move(r.mesh);
  return p;
}

/// The tube and the bender of the job.
TubeOptions tube_options(const Job& job) {
  TubeOptions o;
  o.od_mm = job.tube_od_mm;
  o.wall_mm = job.tube_wall_mm;
  o.max_angle_deg = job.max_angle_deg;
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
  // "auto" starts from the inlet; bend_sequence_checks() then picks the end that bends clear.
  o.machine.from_start = job.bend_from != "end";
  o.machine.grip_mm = job.grip_mm;
  o.machine.tail_mm = job.tail_mm;
  return o;
}

Vec3 vec(const std::array<double, 3>& a) {
  return Vec3(a[0], a[1], a[2]);
}

/// The ejector pins and keep-outs of the job, as the part pipeline cuts them out.
std::vector<KeepOut> keep_outs(const Job& job) {
  std::vector<KeepOut> zones;
  for (size_t i = 0; i < job.ejector_pins.size(); ++i) {
    const EjectorPin& p = job.ejector_pins[i];
    KeepOut z;
    z.name = "ejector pin " + std::to_string(i + 1);
    z.at = vec(p.at);
    z.direction = vec(p.direction);
    z.diameter_mm = p.diameter_mm;
    z.clearance_mm = p.clearance_mm;
    zones.push_back(z);
  }
  for (size_t i = 0; i < job.keep_outs.size(); ++i) {
    const KeepOutSpec& k = job.keep_outs[i];
    KeepOut z;
    z.name = "keep-out " + std::to_string(i + 1);
    z.kind = k.is_box ? KeepOut::Kind::kBox : KeepOut::Kind::kCylinder;
    z.lo = Vec3(k.box[0], k.box[1], k.box[2]);
    z.hi = Vec3(k.box[3], k.box[4], k.box[5]);
    z.at = vec(k.at);
    z.direction = vec(k.direction);
    z.diameter_mm = k.diameter_mm;
    z.clearance_mm = k.clearance_mm;
    zones.push_back(z);
  }
  return zones;
}

/// The part pipeline's options: design rules, mold halves, surfaces and keep-outs of the job.
PartPipelineOptions part_options(const Job& job) {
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
  o.halves.draw = vec(job.draw);
  o.halves.parting_height_mm = job.parting_height_mm;
  o.parting_clearance_mm = job.parting_clearance_mm;
  o.halves.block = job.block;
  o.surface.pattern = pattern_of(job.pattern);
  o.surface.linking = linking_of(job.linking);
  o.surface.spiral.margin_mm = job.margin_mm;
  o.max_standoff_mm = job.max_standoff_mm;
  // No turn tighter than the bender can bend.
  o.surface.spiral.bend_radius_mm = std::max(job.min_radius_mm, bend_radius_mm(tube_options(job)));
  o.surface.min_turn_gap_mm = job.tube_od_mm + job.min_tube_gap_mm;
  o.block_margin_mm = job.block_margin_mm;
  // A leg turns out of the back at the bender's radius and leaves square: that much room, and
  // an OD, behind the channels.
  // A channel may stand off outward by max_standoff (auto: half the bend radius) first.
  const double radius = bend_radius_mm(tube_options(job));
  o.back_room_mm = radius + job.tube_od_mm + job.max_standoff_mm.value_or(0.5 * radius);
  o.tube_radius_mm = 0.5 * job.tube_od_mm;
  o.min_steel_mm = job.min_steel_mm;
  o.keep_outs = keep_outs(job);
  return o;
}

/// Design rules, offset, mold halves and every working surface's channels.
PartDesign part_design(const LoadedPart& part, const PartPipelineOptions& o,
                       const Console& console) {
  PartDesign d;
  try {
    d = design_part(part.mesh, o);
  } catch (const InputError& e) {
    throw InputError(part.from + part.source + ": " + e.what());
  } catch (const DesignError& e) {
    throw DesignError(part.from + part.source + ": " + e.what());
  }
  if (!d.part_closed)
    console.warning(part.source +
                    ": the part is open (not a solid); it is offset as a shell, on both sides");
  return d;
}

/// The bending stage's options: legs out of the block at the bender's radius, and the clearances.
ChannelTubesOptions channel_tubes_options(const Job& job, const PartDesign& d,
                                          const PartPipelineOptions& part_options,
                                          const Mesh& part) {
  ChannelTubesOptions o;
  o.tube = tube_options(job);
  o.legs.block = d.block;
  o.legs.stub_mm = job.fitting_length_mm;
  o.legs.od_mm = job.tube_od_mm;
  // Legs are exact arcs, not fitted: at the bender's own radius.
  o.legs.bend_radius_mm = bend_radius_mm(o.tube);
  // Between the two turns of a two-arc leg, a rotary-draw bender needs its clamp length; a
  // free-form one a short straight.
  o.via_mm =
      o.tube.process == BendProcess::kRotaryDraw ? job.clamp() : 0.25 * o.legs.bend_radius_mm;
  o.draw = part_options.halves.draw.normalized();
  o.part = &part;
  o.zones = part_options.keep_outs;
  o.clearance.tube_od_mm = job.tube_od_mm;
  o.clearance.min_tube_gap_mm = job.min_tube_gap_mm;
  o.clearance.min_steel_mm = job.min_steel_mm;
  return o;
}

struct Tubes {
  std::vector<TubeDesign> designs;  ///< per channel, legs included
  std::vector<ChannelRoute> routes;
};

/// Every channel's tube, legs and tables. A channel whose end had to be shortened for its leg
/// follows the tube: its axis is the one the tube was bent along.
Tubes channel_tubes(PartDesign& d, const ChannelTubesOptions& o, const Job& job,
                    const LoadedPart& part, const PartPipelineOptions& options) {
  std::vector<ChannelTubeInput> in;
  for (size_t i = 0; i < d.channels.size(); ++i)
    in.push_back({d.channels[i].id, d.channels[i].points,
                  d.channel_surface[i].rfind("cavity", 0) == 0 ? o.draw : Vec3(-o.draw),
                  pattern_of(job.pattern) == Pattern::kFermat});
  std::vector<ChannelTube> bent;
  try {
    bent = design_channel_tubes(in, o);
  } catch (const InputError& e) {
    throw bending_error(e, job, part.from, part.source + ": ");
  }
  Tubes t;
  for (size_t i = 0; i < bent.size(); ++i) {
    ChannelAxis& c = d.channels[i];
    if (bent[i].trimmed_inlet_mm > 0 || bent[i].trimmed_outlet_mm > 0) {
      // The legs took whole points off the ends: the channel, in its surface's design too, is
      // measured again on the points left (the report describes the axis written).
      const auto first = std::find(c.points.begin(), c.points.end(), bent[i].axis.front());
      const size_t from = static_cast<size_t>(first - c.points.begin());
      if (from + bent[i].axis.size() <= c.points.size())
        for (WorkingSurface& s : d.surfaces)
          if (s.name == d.channel_surface[i]) {
            shorten_channel(s.design, c.id, from, bent[i].axis.size(), options.surface);
            for (const ChannelAxis& a : s.design.channels)
              if (a.id == c.id) c = a;
          }
      c.points = bent[i].axis;
    }
    t.designs.push_back(bent[i].tube);
    t.routes.push_back(bent[i].route);
    t.routes.back().trimmed_inlet_mm = bent[i].trimmed_inlet_mm;
    t.routes.back().trimmed_outlet_mm = bent[i].trimmed_outlet_mm;
  }
  return t;
}

/// Each working surface's coverage measured again on its tubes' centre lines as built: legs
/// included, the ends shortened for them left out.
void measure_built_coverage(PartDesign& d, const Tubes& t, const PartPipelineOptions& o) {
  for (WorkingSurface& s : d.surfaces) {
    std::vector<std::vector<Vec3>> lines;
    for (size_t i = 0; i < t.routes.size(); ++i)
      if (d.channel_surface[i] == s.name) lines.push_back(t.routes[i].path);
    measure_built_coverage(s.design, s.mesh, lines, o.surface);
  }
}

/// Wall time per stage of a command, for report.json's timing_ms.
class Stopwatch {
 public:
  /// Records the time since the last lap (or start) as `stage`.
  void lap(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    ms_[stage] = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
  }
  /// Starts the next lap now (the time before is measured elsewhere).
  void skip() { last_ = std::chrono::steady_clock::now(); }
  const std::map<std::string, double>& ms() const { return ms_; }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  std::map<std::string, double> ms_;
};

/// Where the asked tube misses the coverage target on a surface (and the job lets it), the largest
/// smaller standard tube that reaches it on every one, each laid out for real; one line says what
/// it found.
std::optional<TubeSuggestion> tube_suggestion(const Job& job, const LoadedPart& part,
                                              const PartDesign& d, const PartPipelineOptions& o,
                                              const Console& console) {
  const double coverage = area_weighted_coverage(d);
  if (!job.suggest_tube || !(worst_surface_coverage(d) < o.surface.min_coverage))
    return std::nullopt;
  console.progress("coverage " + short_number(coverage, 3) + ": trying smaller standard tubes");
  TubeSuggestionOptions so;
  so.target = o.surface.min_coverage;
  so.asked_od_mm = job.tube_od_mm;
  so.min_tube_gap_mm = job.min_tube_gap_mm;
  so.min_radius_mm = job.min_radius_mm;
  so.asked_coverage = coverage;
  PartPipelineOptions quiet_layout = o;  // one progress line for all the trial layouts
  quiet_layout.progress = nullptr;
  const TubeSuggestion s = suggest_tube(part.mesh, quiet_layout, so);
  auto size = [](const StandardTube& t) {
    return short_number(t.od_mm) + " × " + short_number(t.wall_mm) + " mm";
  };
  const std::string asked = short_number(job.tube_od_mm) + " × " + short_number(job.tube_wall_mm) +
                            " mm tube covers " + short_number(coverage, 3);
  if (s.suggested) {
    console.suggestion("a " + size(s.suggested->tube) + " tube (min_clr " +
                       short_number(s.suggested->bend_radius_mm) + " mm) covers " +
                       short_number(s.suggested->coverage, 3) +
                       " of the working surfaces, each ≥ " + short_number(so.target, 3) + "; the " +
                       asked);
  } else if (!s.tried.empty()) {
    const TubeTrial& best = *std::max_element(
        s.tried.begin(), s.tried.end(),
        [](const TubeTrial& a, const TubeTrial& b) { return a.coverage < b.coverage; });
    console.suggestion("no standard tube down to " + size(s.tried.back().tube) + " reaches " +
                       short_number(so.target, 3) + " (best " + size(best.tube) + ": " +
                       short_number(best.coverage, 3) + "); the " + asked);
  }
  return s;
}

/// One channel as the STEP export and the drawings take it: its id, its tube (which gets the
/// step_solid check) and its axis.
struct CadChannel {
  const std::string& id;
  TubeDesign& tube;
  const std::vector<Vec3>& axis;
};

/// The tubes as CAD (step/tube_step.h): tubes.step, bores.step, axes.step and axes.igs, one tube
/// per channel, `channel(i)` for i < n. A channel whose solid could not be built is left out of
/// the solids with a warning, and its tube gets a failed `step_solid` check (the solid's volume
/// against π(r_o² − r_i²) × its centre line).
template <class Channel>
StepExportResult write_step_outputs(const StagedDirectory& out, const Job& job,
                                    const std::string& source, size_t n, Channel channel,
                                    const Console& console) {
  console.progress("STEP tubes, bores and axes");
  const TubeOptions to = tube_options(job);
  std::vector<StepTube> in;
  for (size_t i = 0; i < n; ++i) {
    const CadChannel c = channel(i);
    StepTube t;
    t.name = c.id;
    t.path = c.tube.fit.path;
    t.axis = c.axis;
    t.od_mm = to.od_mm;
    t.wall_mm = to.wall_mm;
    in.push_back(std::move(t));
  }
  StepExportOptions so;
  so.system = std::string("SpiralCool ") + SPIRALCOOL_VERSION;
  so.part = std::filesystem::path(source).filename().string();
  const StepFiles files{out.file("tubes.step"), out.file("bores.step"), out.file("axes.step"),
                        out.file("axes.igs")};
  StepExportResult r;
  try {
    r = step_api().write_step_files(in, files, so);
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw ExportError(e.what());
  }
  for (const std::string& w : r.warnings) console.warning(w);
  for (size_t i = 0; i < r.tubes.size(); ++i) {
    const StepShape& s = r.tubes[i];
    const double error = s.written ? std::abs(s.volume_mm3 / s.exact_volume_mm3 - 1.0) : 1.0;
    channel(i).tube.checks.push_back(Check::at_most("step_solid", error, 0.005).on(s.name));
  }
  return r;
}

/// drawings/<channel>.svg (and <channel>-2.svg … for its tables), one per tube
/// (export/tube_drawing.h), the views by OpenCASCADE's hidden-line removal (step/tube_views.h).
/// A tube whose views cannot be made gets a warning and no drawing.
template <class Channel>
void write_drawings(const StagedDirectory& out, const Job& job, const std::string& source,
                    const std::string& job_file, size_t n, Channel channel,
                    const Console& console) {
  console.progress("shop drawings");
  const TubeOptions to = tube_options(job);
  const std::vector<DrawingAxes> axes = drawing_views();
  std::vector<ViewAxes> view_axes;
  for (const DrawingAxes& a : axes) view_axes.push_back({a.toward_viewer, a.right});
  std::vector<ViewedTube> tubes;
  for (size_t i = 0; i < n; ++i) tubes.push_back({channel(i).tube.fit.path, to.od_mm, to.wall_mm});
  std::vector<TubeViews> views = step_api().tube_views(tubes, view_axes, HiddenLineOptions{});
  for (size_t i = 0; i < n; ++i) {
    const CadChannel c = channel(i);
    if (!views[i].problem.empty()) {
      console.warning("channel " + c.id + ": no drawing: " + views[i].problem);
      continue;
    }
    TubeDrawing d;
    d.channel = c.id;
    d.part = std::filesystem::path(source).filename().string();
    d.job = job_file.empty() ? "" : std::filesystem::path(job_file).filename().string();
    d.tool = std::string("SpiralCool ") + SPIRALCOOL_VERSION;
    d.od_mm = to.od_mm;
    d.wall_mm = to.wall_mm;
    d.material = job.tube_material;
    d.process = job.bender_process;
    d.path = c.tube.fit.path;
    d.lra = c.tube.fit.lra;
    d.machine = c.tube.machine;
    d.max_deviation_mm = c.tube.fit.max_deviation_mm;
    for (size_t k = 0; k < axes.size(); ++k) {
      DrawingView v;
      v.axes = axes[k];
      v.visible = std::move(views[i].views[k].visible);
      v.smooth = std::move(views[i].views[k].smooth);
      v.hidden = std::move(views[i].views[k].hidden);
      d.views.push_back(std::move(v));
    }
    const std::vector<std::string> sheets = tube_drawing_svg(d);
    for (size_t k = 0; k < sheets.size(); ++k) {
      const std::string name =
          "drawings/" + c.id + (k == 0 ? "" : "-" + std::to_string(k + 1)) + ".svg";
      write_file(out.file(name), sheets[k]);
    }
  }
}

/// drawings/cavity.svg and drawings/core.svg: each mould half seen along the draw direction,
/// with its tubes, pins and keep-outs (export/mold_overview.h). A half without a working surface
/// gets none.
void write_overviews(const StagedDirectory& out, const Job& job, const LoadedPart& part,
                     const PartDesign& d, const Tubes& tubes, const PartPipelineOptions& options) {
  const TubeOptions to = tube_options(job);
  const Vec3 draw = vec(job.draw).normalized();
  for (const char* half : {"cavity", "core"}) {
    MoldOverview o;
    o.half = half;
    o.part = std::filesystem::path(part.source).filename().string();
    o.tool = std::string("SpiralCool ") + SPIRALCOOL_VERSION;
    o.od_mm = to.od_mm;
    o.wall_mm = to.wall_mm;
    o.material = job.tube_material;
    const int side = o.half == "cavity" ? 1 : -1;
    o.toward_viewer = side * draw;
    // x along the model's X where the draw direction allows, else along Y.
    const Vec3 ref = std::abs(draw.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    o.right = (ref - ref.dot(draw) * draw).normalized();
    o.part_mesh = &part.mesh;
    o.block = d.block;
    for (const WorkingSurface& s : d.surfaces)
      if (s.half == o.half) o.surfaces.push_back(&s.mesh);
    if (o.surfaces.empty()) continue;
    for (size_t i = 0; i < d.channels.size(); ++i) {
      const auto s = std::find_if(d.surfaces.begin(), d.surfaces.end(),
                                  [&](const auto& w) { return w.name == d.channel_surface[i]; });
      if (s == d.surfaces.end() || s->half != o.half) continue;
      const TubeFit& fit = tubes.designs[i].fit;
      o.tubes.push_back({d.channels[i].id, sample_path(fit.path, fit.lra, 2.0),
                         fit.lra.cut_length_mm, fit.path.bends()});
    }
    for (const KeepOut& z : options.keep_outs)
      if (keep_out_in_half(z, draw, side)) o.zones.push_back(z);
    const std::string name = std::string("drawings/") + half + ".svg";
    write_file(out.file(name), mold_overview_svg(o));
  }
}

/// A channel's coolant: its flow, and where the heat it carries is known, the water's rise.
struct CoolantFlow {
  FlowResult flow;
  double water_c = 25;  ///< the temperature the water's properties were taken at
  std::optional<double> heat_w, rise_c;
};

/// Each tube's coolant flow (bending/flow.h), `channel(i)` for i < n, and its `coolant_turbulent`
/// check: Re against the curved-pipe critical number at the tightest turn of its coil (Schmidt),
/// at least 4000. With the heat each channel carries (`heat_w`, W), the coolant's rise and its
/// `coolant_rise` check against [process] max_coolant_rise, the flow taken again at the mean bulk
/// temperature (one fixed-point pass).
template <class Channel>
std::vector<CoolantFlow> coolant_flows(const Job& job, size_t n, Channel channel,
                                       const std::vector<double>* heat_w = nullptr) {
  FlowOptions fo;
  fo.flow_lpm = job.flow_lpm;
  fo.target_reynolds = job.target_reynolds;
  fo.coolant_temp_c = job.coolant_temp_c;
  fo.bore_mm = job.tube_inner_mm();
  std::vector<CoolantFlow> flows;
  for (size_t i = 0; i < n; ++i) {
    const CadChannel c = channel(i);
    CoolantFlow f;
    f.water_c = job.coolant_temp_c;
    try {
      f.flow = tube_flow(c.tube.fit.path, fo);
      if (heat_w && i < heat_w->size()) {
        // One fixed-point pass: the rise at the inlet's water gives the mean bulk temperature;
        // the flow and the rise are both taken again there.
        f.heat_w = (*heat_w)[i];
        FlowOptions mean = fo;
        mean.coolant_temp_c = f.water_c =
            coolant_rise(*f.heat_w, f.flow.flow_lpm, job.coolant_temp_c).mean_c;
        f.flow = tube_flow(c.tube.fit.path, mean);
        f.rise_c = coolant_rise_at(*f.heat_w, f.flow.flow_lpm, f.water_c);
      }
    } catch (const InputError& e) {
      throw InputError(std::string("[process] ") + e.what());
    }
    c.tube.checks.push_back(
        Check::at_least("coolant_turbulent", f.flow.reynolds, f.flow.turbulence_limit).on(c.id));
    if (f.rise_c)
      c.tube.checks.push_back(
          Check::at_most("coolant_rise", *f.rise_c, job.max_coolant_rise_c).on(c.id));
    flows.push_back(std::move(f));
  }
  return flows;
}

/// The heat of one shot and each channel's share of it, by the working-surface area it covers
/// (measure_built_coverage() first).
struct HeatShares {
  PartHeat part;
  std::vector<double> covered_mm2, heat_w;  ///< per channel
  std::string shared_by;
};

HeatShares heat_shares(const Job& job, const LoadedPart& part, const PartDesign& d) {
  HeatShares h;
  try {
    h.part = part_heat(part_volume_mm3(part.mesh, d.part_closed, job.thickness_mm), job.plastic,
                       job.latent_heat, job.cycle_time_s);
  } catch (const InputError& e) {
    throw InputError(part.source + ": " + e.what());
  }
  h.covered_mm2.assign(d.channels.size(), 0.0);
  for (const WorkingSurface& s : d.surfaces) {
    size_t k = 0;  // the surface's channels in order, as measure_built_coverage() gave them
    for (size_t i = 0; i < d.channels.size(); ++i)
      if (d.channel_surface[i] == s.name && k < s.design.coverage.covered_by_axis_mm2.size())
        h.covered_mm2[i] = s.design.coverage.covered_by_axis_mm2[k++];
  }
  double total = 0;
  for (double a : h.covered_mm2) total += a;
  // No channel covers anything: the heat still has to go, shared by the channels' lengths.
  h.shared_by = "covered working-surface area per channel";
  std::vector<double> weight = h.covered_mm2;
  if (!(total > 0)) {
    h.shared_by = "channel length (no channel covers its surface)";
    weight.clear();
    total = 0;
    for (const ChannelAxis& c : d.channels) {
      weight.push_back(polyline_length(c.points));
      total += weight.back();
    }
  }
  for (double a : weight) h.heat_w.push_back(total > 0 ? h.part.power_w * a / total : 0.0);
  return h;
}

/// The paper's Eq. 1 on the part, locally (bending/heat.h), for maps/part_delta_t.svg,
/// part_delta_t.ply and the `mold_delta_t` check: judged where a working surface is meant to be
/// covered (its points farther than W/2 from its boundary, within l_m + W/4 of the part).
/// Eq. 1's c_p: the plastic's, or with [process] latent_heat the effective c_p + latent /
/// (T_melt − T_eject).
double eq1_specific_heat(const Job& job) {
  const PlasticMaterial& pl = job.plastic;
  const double melt_drop = pl.melt_temp - pl.eject_temp.value_or(pl.melt_temp);
  return pl.specific_heat + (job.latent_heat && melt_drop > 0 ? pl.latent_heat / melt_drop : 0.0);
}

DeltaTMap mold_delta_t(const Job& job, const LoadedPart& part, const PartDesign& d,
                       const Tubes& tubes, const ClosestPointQuery& on_part) {
  const PlasticMaterial& pl = job.plastic;
  const double melt_drop = pl.melt_temp - pl.eject_temp.value_or(pl.melt_temp);
  const double cp = eq1_specific_heat(job);
  DeltaTMapOptions o;
  const double factor_per_m = pl.density * cp * (0.5 * job.thickness_mm * 1e-3) /
                              (job.cycle_time_s * job.mold.conductivity);
  o.kelvin_per_mm = factor_per_m * melt_drop * 1e-3;
  o.bore_mm = job.tube_inner_mm();
  const double W = d.rules.pitch_mm;
  o.judged_within_mm = d.rules.depth_mm + 0.25 * W;
  o.part_query = &on_part;
  // The halves by name: a part vertex is measured against the tubes of its own side.
  std::vector<std::string> halves;
  auto half_of = [&](const std::string& half) {
    const auto it = std::find(halves.begin(), halves.end(), half);
    if (it != halves.end()) return static_cast<int>(it - halves.begin());
    halves.push_back(half);
    return static_cast<int>(halves.size() - 1);
  };
  for (const WorkingSurface& s : d.surfaces) {
    const int h = half_of(s.half);
    for (auto v : s.mesh.vertices()) {
      o.surface_points.push_back(s.mesh.point(v));
      o.surface_half.push_back(h);
      o.surface_judged.push_back(s.design.bdm.distance[v.idx()] > 0.5 * W);
    }
  }
  std::vector<std::vector<Vec3>> lines;
  for (size_t i = 0; i < tubes.designs.size(); ++i) {
    const TubeDesign& t = tubes.designs[i];
    lines.push_back(sample_path(t.fit.path, t.fit.lra, 1.0));
    std::string half;
    for (const WorkingSurface& s : d.surfaces)
      if (i < d.channel_surface.size() && s.name == d.channel_surface[i]) half = s.half;
    o.line_half.push_back(half_of(half));
  }
  return delta_t_map(part.mesh, lines, o, job.max_delta_t);
}

/// The tubes' clearances as built (bending/tube_clearance.h): to the part, to each pin and
/// keep-out (one check per zone), to each other and to their own turns. Each check goes to the
/// tube it concerns.
template <class Channel>
void tube_clearance_checks(const Job& job, const Mesh* part, const std::vector<KeepOut>& zones,
                           size_t n, Channel channel,
                           const ClosestPointQuery* part_query = nullptr) {
  TubeClearanceOptions o;
  o.part_query = part_query;
  o.od_mm = job.tube_od_mm;
  o.min_tube_gap_mm = job.min_tube_gap_mm;
  o.min_steel_mm = job.min_steel_mm;
  o.part = part;
  o.zones = zones;
  std::vector<ClearanceTube> tubes;
  for (size_t i = 0; i < n; ++i) tubes.push_back({channel(i).id, channel(i).tube.fit.path});
  for (Check& c : tube_clearances(tubes, o))
    for (size_t i = 0; i < n; ++i)
      if (channel(i).id == c.channel) {
        channel(i).tube.checks.push_back(std::move(c));
        break;
      }
}

/// Each tube's bend sequence (bending/bend_sequence.h) from the end the job names, or with
/// bend_from = "auto" from the end that bends clear; the machine table is made again from that end.
template <class Channel>
void bend_sequence_checks(const Job& job, size_t n, Channel channel) {
  const BendFrom from = job.bend_from == "start" ? BendFrom::kStart
                        : job.bend_from == "end" ? BendFrom::kEnd
                                                 : BendFrom::kAuto;
  BendSequenceOptions o;
  o.od_mm = job.tube_od_mm;
  o.head_radius_mm = job.head_radius_mm;
  o.head_length_mm = job.head_length_mm;
  TubeOptions to = tube_options(job);
  o.grip_mm = to.machine.grip_mm;
  o.tail_mm = to.machine.tail_mm;
  for (size_t i = 0; i < n; ++i) {
    const CadChannel c = channel(i);
    const BendEndChoice choice = choose_bend_end(c.tube.fit.path, from, o);
    if (choice.from_start != c.tube.machine.from_start) {
      // Turned round: the machine's table, and the grip and tail held at the ends it now has.
      to.machine.from_start = choice.from_start;
      c.tube.machine = machine_table(c.tube.fit.lra, to.machine);
      std::vector<Check> ends;
      for (const Check& k : tube_checks(c.tube.fit, to))
        if (k.name == "tube_grip" || k.name == "tube_tail") ends.push_back(k);
      for (Check& k : c.tube.checks)
        for (const Check& e : ends)
          if (k.name == e.name && !k.at) k = e;
    }
    Check k = choice.check;
    c.tube.checks.push_back(k.on(c.id));
  }
}

/// Each tube against the mould block (bending/block_fit.h): inside it between its ends, and each
/// end leaving square through a straight of at least [mold] fitting_length.
template <class Channel>
void block_fit_checks(const Job& job, const std::array<double, 6>& block, size_t n,
                      Channel channel) {
  BlockFitOptions o;
  o.block = block;
  o.fitting_length_mm = job.fitting_length_mm;
  o.od_mm = job.tube_od_mm;
  for (size_t i = 0; i < n; ++i) {
    const CadChannel c = channel(i);
    for (Check& k : block_fit_checks(c.id, c.tube.fit.path, o)) c.tube.checks.push_back(k);
  }
}

/// The summary `run` and `bend` print on stdout, a row per channel: cut length, bends, Re,
/// pressure drop, and its worst clearance (the one with the least margin over its limit) with
/// what it is to. The failed checks follow on stderr.
template <class Channel>
std::string channel_summary(size_t n, Channel channel, const std::vector<CoolantFlow>& flows) {
  // Padded to w characters (UTF-8: "°" is one).
  auto pad = [](std::string s, size_t w) {
    size_t chars = 0;
    for (unsigned char c : s) chars += (c & 0xC0) != 0x80;
    if (chars < w) s.append(w - chars, ' ');
    return s + " ";
  };
  std::string out = pad("channel", 10) + pad("cut length", 12) + pad("bends", 6) + pad("Re", 7) +
                    pad("pressure drop", 14) + pad("rise", 9) + "worst clearance\n";
  for (size_t i = 0; i < n; ++i) {
    const CadChannel c = channel(i);
    const Check* worst = nullptr;
    for (const Check& k : c.tube.checks) {
      const bool clearance = k.name == "tube_part_steel" || k.name == "tube_gap" ||
                             k.name.rfind("ejector_pin", 0) == 0 ||
                             k.name.rfind("keep_out", 0) == 0;
      if (clearance && (!worst || k.value - k.limit < worst->value - worst->limit)) worst = &k;
    }
    out +=
        pad(c.id, 10) + pad(short_number(c.tube.fit.lra.cut_length_mm, 5) + " mm", 12) +
        pad(std::to_string(c.tube.fit.path.bends()), 6) +
        pad(i < flows.size() ? short_number(std::round(flows[i].flow.reynolds), 6) : "-", 7) +
        pad(i < flows.size() ? short_number(flows[i].flow.pressure_drop_kpa, 3) + " kPa" : "-",
            14) +
        pad(i < flows.size() && flows[i].rise_c ? short_number(*flows[i].rise_c, 2) + " °C" : "-",
            9) +
        (worst ? short_number(worst->value, 3) + " mm to " + (worst->to.empty() ? "?" : worst->to) +
                     " (" + worst->name + (worst->pass ? "" : ", FAILS") + ")"
               : std::string("-")) +
        "\n";
  }
  return out;
}

/// A channel's `flow` block in report.json.
nlohmann::json flow_json(const CoolantFlow& f, double max_rise_c) {
  const FlowResult& r = f.flow;
  nlohmann::json j = {{"water_temp_c", f.water_c},
                      {"flow_lpm", r.flow_lpm},
                      {"velocity_m_s", r.velocity_m_s},
                      {"reynolds", r.reynolds},
                      {"critical_reynolds_curved", r.critical_reynolds},
                      {"turbulent_curved", r.turbulent_curved},
                      {"turbulent_straight", r.turbulent_straight},
                      {"regime", r.regime},
                      {"friction_straight", r.straight_friction},
                      {"pressure_drop_kpa", r.pressure_drop_kpa},
                      {"straight_kpa", r.straight_kpa},
                      {"coil_kpa", r.coil_kpa},
                      {"bends_kpa", r.bends_kpa},
                      {"discrete_bends", r.discrete_bends},
                      {"coil_mm", r.coil_mm},
                      {"tightest_curvature_ratio", r.tightest_delta}};
  if (f.heat_w) j["heat_w"] = *f.heat_w;
  // Without a part (`bend`) the heat is unknown: the contract's key, as null.
  j["coolant_rise_c"] = f.rise_c ? nlohmann::json(*f.rise_c) : nlohmann::json(nullptr);
  // What the flow would have to be for the rise to meet the limit (the rise goes as 1/flow).
  if (f.rise_c && *f.rise_c > 0) j["flow_for_max_rise_lpm"] = r.flow_lpm * *f.rise_c / max_rise_c;
  return j;
}

/// report.json's `step`: the files written and, per channel, its solids' volumes.
nlohmann::json step_json(const StepExportResult& r) {
  nlohmann::json j;
  j["files"] = nlohmann::json::array();
  if (r.tubes_written) j["files"].insert(j["files"].end(), {"tubes.step", "bores.step"});
  if (r.axes_written) j["files"].insert(j["files"].end(), {"axes.step", "axes.igs"});
  j["channels"] = nlohmann::json::array();
  for (size_t i = 0; i < r.tubes.size(); ++i) {
    const StepShape &t = r.tubes[i], &b = r.bores[i];
    nlohmann::json c = {{"channel", t.name},
                        {"written", t.written && b.written},
                        {"centre_line_mm", t.centre_line_mm},
                        {"tube_volume_mm3", t.volume_mm3},
                        {"tube_exact_volume_mm3", t.exact_volume_mm3},
                        {"bore_volume_mm3", b.volume_mm3},
                        {"bore_exact_volume_mm3", b.exact_volume_mm3}};
    if (!t.problem.empty()) c["problem"] = t.problem;
    j["channels"].push_back(c);
  }
  return j;
}

/// Every file written so far into the staging folder, by name, for report.html's links; the maps'
/// and drawings' texts to inline.
std::vector<PageFile> page_files(const StagedDirectory& out) {
  std::vector<PageFile> files;
  for (const auto& e : fs::recursive_directory_iterator(out.path())) {
    if (!e.is_regular_file()) continue;
    PageFile f;
    f.name = e.path().lexically_relative(out.path()).generic_string();
    if (f.name.size() > 4 && f.name.compare(f.name.size() - 4, 4, ".svg") == 0) {
      std::ifstream in(e.path(), std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      f.svg = text.str();
    }
    files.push_back(std::move(f));
  }
  std::sort(files.begin(), files.end(),
            [](const PageFile& a, const PageFile& b) { return a.name < b.name; });
  return files;
}

/// Everything `run` writes: tube tables, working surfaces, axes, regions, the maps and the report.
void write_outputs(const StagedDirectory& out, const Job& job, const LoadedPart& part,
                   const PartDesign& d, const Tubes& tubes,
                   const std::optional<TubeSuggestion>& suggestion,
                   const std::optional<StepExportResult>& step,
                   const std::vector<CoolantFlow>& flows, const HeatShares& heat,
                   const DeltaTMap& delta_t, const Check& delta_t_check, Stopwatch& clock) {
  for (size_t i = 0; i < tubes.designs.size(); ++i)
    write_tube_tables(out, d.channels[i].id, tubes.designs[i]);
  std::vector<PlySurface> ply;
  std::string regions = "surface,face,region\n";
  for (const auto& s : d.surfaces) {
    ply.push_back({s.name, &s.mesh, &s.design.bdm.distance, &s.design.face_region});
    const std::string rows = regions_csv(s.name, s.design.face_region);
    regions += rows.substr(rows.find('\n') + 1);
  }
  write_file(out.file("working_surfaces.ply"), working_surfaces_ply(ply));
  write_file(out.file("axes.csv"), axes_csv(d.channels));
  write_file(out.file("regions.csv"), regions);
  clock.lap("write");
  MapOptions map_options;
  map_options.draw = vec(job.draw);
  for (const auto& s : d.surfaces) {
    std::vector<MapChannel> map;
    for (size_t i = 0; i < d.channels.size(); ++i)
      if (d.channel_surface[i] == s.name)
        map.push_back(map_channel(d.channels[i], tubes.designs[i].checks, s.design.checks));
    write_file(out.file("maps/" + s.name + ".svg"),
               surface_map_svg({s.name, &s.mesh, &s.design.bdm.distance, &s.design.face_region},
                               map, map_options));
  }
  // Eq. 1 on the part: the judged vertices' values, the others grey.
  {
    std::vector<double> judged = delta_t.delta_t_c;
    for (size_t v = 0; v < judged.size(); ++v)
      if (!delta_t.judged[v]) judged[v] = std::numeric_limits<double>::quiet_NaN();
    write_file(
        out.file("part_delta_t.ply"),
        part_map_ply(part.mesh, judged, "delta_t",
                     "SpiralCool Eq. 1 mold temperature difference, degC (NaN: not judged)"));
    std::vector<MapChannel> lines;
    for (size_t i = 0; i < tubes.designs.size(); ++i)
      lines.push_back({d.channels[i].id,
                       sample_path(tubes.designs[i].fit.path, tubes.designs[i].fit.lra, 2.0),
                       {},
                       {}});
    // The worst place, when it fails, marked as the surface maps mark a failed check.
    if (!delta_t_check.pass && delta_t_check.at && !lines.empty())
      lines.front().marks.push_back({*delta_t_check.at, "mold_delta_t"});
    MapOptions o = map_options;
    o.value_name = "mold ΔT, Eq. 1";
    o.value_unit = "°C";
    o.standoff_limit_mm = HUGE_VAL;
    write_file(out.file("maps/part_delta_t.svg"),
               surface_map_svg({"part", &part.mesh, &judged, nullptr}, lines, o));
  }
  clock.lap("maps");
  nlohmann::json report = part_report(job.echo, part.source, part.mesh, d, tubes.designs,
                                      tube_options(job), tubes.routes, clock.ms());
  if (suggestion) report["tube_suggestion"] = tube_suggestion_json(*suggestion);
  if (step) report["step"] = step_json(*step);
  for (size_t i = 0; i < flows.size() && i < report["channels"].size(); ++i) {
    report["channels"][i]["flow"] = flow_json(flows[i], job.max_coolant_rise_c);
    if (i < heat.covered_mm2.size())
      report["channels"][i]["flow"]["covered_area_mm2"] = heat.covered_mm2[i];
  }
  report["heat"] = {{"part_volume_mm3", heat.part.volume_mm3},
                    {"part_mass_kg", heat.part.mass_kg},
                    {"sensible_j", heat.part.sensible_j},
                    {"latent_j", heat.part.latent_j},
                    {"latent_included", job.latent_heat},
                    {"per_cycle_j", heat.part.per_cycle_j},
                    {"power_w", heat.part.power_w},
                    {"shared_by", heat.shared_by}};
  report["heat"]["mold_delta_t"] = {
      {"max_c", delta_t.max_c},
      {"mean_c", delta_t.mean_c},
      {"share_above_limit", delta_t.share_above},
      {"limit_c", job.max_delta_t},
      {"judged_vertices", delta_t.judged_count},
      {"judged_without_channel", delta_t.judged_without_channel},
      {"c_p_used", eq1_specific_heat(job)},
      {"c_p", job.latent_heat ? "effective: c_p + latent / (T_melt - T_eject)"
                              : "the plastic's c_p (sensible heat only)"},
      {"judged_by", "each part vertex against the tubes of its own half"},
      {"vertices", delta_t.delta_t_c.size()},
      {"map", "maps/part_delta_t.svg"},
      {"ply", "part_delta_t.ply"}};
  report["checks"].push_back(check_json(delta_t_check));
  write_file(out.file("report.json"), report.dump(2) + "\n");
  write_file(out.file("report.html"), report_html(report, page_files(out)));
}

/// Names every failed check on stderr; 1 when one failed, else 0.
int failed_checks(const Console& console, const PartDesign& d, const Tubes& tubes,
                  const Check& part_check) {
  console.failed(part_check);
  bool pass = part_check.pass;
  for (size_t i = 0; i < tubes.designs.size(); ++i) {
    console.failed(tubes.designs[i], d.channels[i].id);
    pass = pass && tubes.designs[i].pass();
  }
  for (const auto& s : d.surfaces)
    for (const auto& c : s.design.checks) console.failed(c, s.name);
  return pass && all_checks_pass(d) ? 0 : 1;
}

}  // namespace

int run_run(const RunFlags& f, const CommonFlags& common) {
  if (f.list_keys) {
    std::cout << job_keys_table();
    return 0;
  }
  const Console console(common.quiet);
  Stopwatch clock;
  const Job job = run_job(f, console);
  StagedDirectory out(job.out_dir, run_inputs(job, f));

  console.progress("reading " + job.part());
  const LoadedPart part = load_part(job, f, console);
  clock.lap("read_part");

  PartPipelineOptions options = part_options(job);
  options.progress = console.progress_sink();
  console.progress("design rules (Eq. 1-2)");
  PartDesign design = part_design(part, options, console);
  clock.skip();  // the part pipeline times its own stages

  console.progress("legs, tubes and bending tables");
  ChannelTubesOptions tube_options_with_progress =
      channel_tubes_options(job, design, options, part.mesh);
  tube_options_with_progress.progress = console.progress_sink();
  Tubes tubes = channel_tubes(design, tube_options_with_progress, job, part, options);
  clock.lap("tubes");
  // Each channel as the checks and the CAD exports take it.
  const auto channel = [&](size_t i) {
    return CadChannel{design.channels[i].id, tubes.designs[i], design.channels[i].points};
  };
  console.progress("coverage, clearances, block and fittings, bend sequence, flow and heat");
  measure_built_coverage(design, tubes, options);
  clock.lap("built_coverage");
  // One closest-point query on the part for the clearances and Eq. 1.
  const ClosestPointQuery on_part(part.mesh);
  tube_clearance_checks(job, &part.mesh, options.keep_outs, tubes.designs.size(), channel,
                        &on_part);
  block_fit_checks(job, design.block, tubes.designs.size(), channel);
  bend_sequence_checks(job, tubes.designs.size(), channel);
  clock.lap("clearances");
  const HeatShares heat = heat_shares(job, part, design);
  const std::vector<CoolantFlow> flows =
      coolant_flows(job, tubes.designs.size(), channel, &heat.heat_w);
  const DeltaTMap delta_t = mold_delta_t(job, part, design, tubes, on_part);
  Check delta_t_check = Check::at_most("mold_delta_t", delta_t.max_c, job.max_delta_t);
  if (delta_t.judged_count == 0 && delta_t.judged_without_channel == 0) {
    // Nothing a channel is meant to reach: not a pass.
    delta_t_check.pass = false;
    delta_t_check.to = "part: no vertex judged (no working surface to cool it)";
  } else if (delta_t.judged_without_channel > 0) {
    delta_t_check.pass = false;
    delta_t_check.to = "part: " + std::to_string(delta_t.judged_without_channel) +
                       " judged vertices have no channel in their half";
  } else {
    delta_t_check.near(delta_t.at, "part");
  }
  clock.lap("flow_and_heat");

  const std::optional<TubeSuggestion> suggestion =
      tube_suggestion(job, part, design, options, console);
  clock.lap("tube_suggestion");

  std::optional<StepExportResult> step;
  if (job.step) {
    step = write_step_outputs(out, job, part.source, tubes.designs.size(), channel, console);
    clock.lap("step");
  }
  if (job.drawings) {
    write_drawings(out, job, part.source, f.job, tubes.designs.size(), channel, console);
    console.progress("overviews of the mold halves");
    write_overviews(out, job, part, design, tubes, options);
    clock.lap("drawings");
  }

  console.progress("tables, maps, report.json and report.html");
  write_outputs(out, job, part, design, tubes, suggestion, step, flows, heat, delta_t,
                delta_t_check, clock);
  out.commit();
  console.progress("wrote " + job.out_dir);
  console.summary(channel_summary(tubes.designs.size(), channel, flows));
  return failed_checks(console, design, tubes, delta_t_check);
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

/// The job as `bend` runs it: the job file's [tube] and [bender] (or the defaults), then the
/// flags over them.
Job bend_job(const BendFlags& f) {
  Job job = f.job.empty() ? embedded_job("helmet") : read_job(f.job);
  // A flag over the job's key: set, and named by the flag in messages.
  auto flag = [&job](const char* key, const char* name, auto& field, const auto& value) {
    field = value;
    job.given[key] = name;
  };
  if (f.od_mm) flag("tube.od", "--od", job.tube_od_mm, *f.od_mm);
  if (f.wall_mm) flag("tube.wall", "--wall", job.tube_wall_mm, *f.wall_mm);
  if (f.min_clr_mm) flag("bender.min_clr", "--min-clr", job.min_clr_mm, *f.min_clr_mm);
  if (f.tolerance_mm) flag("bender.tolerance", "--tolerance", job.tolerance_mm, *f.tolerance_mm);
  if (f.min_straight_mm)
    flag("bender.min_straight", "--min-straight", job.min_straight_mm, *f.min_straight_mm);
  if (!f.process.empty()) flag("bender.process", "--process", job.bender_process, f.process);
  if (!f.dies.empty()) flag("bender.dies", "--die", job.dies_mm, f.dies);
  if (f.clamp_mm) flag("bender.clamp", "--clamp", job.clamp_mm, *f.clamp_mm);
  // bend lays out nothing: the bore is the tube's, whatever flags changed it.
  if (job.tube_inner_mm() > 0) job.bore_mm = job.tube_inner_mm();
  check_job(job);
  echo_job(job);
  return job;
}

}  // namespace

int run_bend(const BendFlags& f, const CommonFlags& common) {
  const Console console(common.quiet);
  const Job job = bend_job(f);
  std::vector<fs::path> inputs = {f.axes};
  if (!f.job.empty()) inputs.push_back(f.job);
  StagedDirectory out(f.out, inputs);
  const auto axes = read_axes_csv(f.axes);
  const TubeOptions o = tube_options(job);
  std::vector<BentChannel> bent;
  for (const auto& [id, points] : axes) {
    console.progress("bending " + id);
    try {
      bent.push_back({id, design_tube(points, o)});
    } catch (const InputError& e) {
      throw bending_error(e, job, "", f.axes + ": channel " + id + ": ");
    }
  }
  const auto channel = [&](size_t i) {
    return CadChannel{bent[i].id, bent[i].tube, axes[i].second};
  };
  tube_clearance_checks(job, nullptr, {}, bent.size(), channel);
  // Before the tables: it may turn the machine's order round.
  bend_sequence_checks(job, bent.size(), channel);
  for (const BentChannel& c : bent) write_tube_tables(out, c.id, c.tube);
  std::optional<StepExportResult> step;
  if (job.step) step = write_step_outputs(out, job, f.axes, bent.size(), channel, console);
  if (job.drawings) write_drawings(out, job, f.axes, f.job, bent.size(), channel, console);
  const std::vector<CoolantFlow> flows = coolant_flows(job, bent.size(), channel);
  nlohmann::json report = bend_report(f.axes, job.echo, bent, o);
  for (size_t i = 0; i < flows.size() && i < report["channels"].size(); ++i)
    report["channels"][i]["flow"] = flow_json(flows[i], job.max_coolant_rise_c);
  if (step) report["step"] = step_json(*step);
  write_file(out.file("report.json"), report.dump(2) + "\n");
  out.commit();
  console.progress("wrote " + f.out);
  console.summary(channel_summary(bent.size(), channel, flows));
  bool pass = true;
  for (const BentChannel& c : bent) {
    console.failed(c.tube, c.id);
    pass = pass && c.tube.pass();
  }
  return pass ? 0 : 1;
}

}  // namespace spiralcool::cli
