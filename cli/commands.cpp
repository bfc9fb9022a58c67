#include "cli/commands.h"

#include <OpenMesh/Core/System/config.h>
#include <unistd.h>
#include <CLI/Version.hpp>
#include <Eigen/Core>

#include <toml++/toml.h>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/mesh_io.h"
#include "core/shapes.h"
#include "core/surface_pipeline.h"
#include "export/output_dir.h"
#include "export/report.h"
#include "export/tables.h"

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
  o.spiral.margin_mm = f.margin_mm;
  o.spiral.min_radius_mm = f.min_radius_mm;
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
      if (!c.pass)
        std::cerr << "spiralcool: check " << c.name
                  << (c.channel.empty() ? "" : " (channel " + c.channel + ")")
                  << " failed: " << format_number(c.value) << " " << (c.compare == ">=" ? "<" : ">")
                  << " " << format_number(c.limit) << "\n";
    return 1;
  }
  return 0;
}

}  // namespace spiralcool::cli
