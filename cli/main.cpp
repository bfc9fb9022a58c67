/// spiralcool: spiral conformal cooling channels, from a part (or a working surface) to the copper
/// tubes that make them: design rules, working surfaces, channel axes, legs, bend tables.
/// main() parses, runs, and maps every outcome to the contract's exit status in one place.

#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>

#include "cli/commands.h"
#include "core/errors.h"
#include "export/export_error.h"

namespace {
/// A length in mm: a finite number, > 0 or ≥ 0. ("inf" and "nan" parse as doubles but mean nothing
/// in millimetres, and CLI11's own range checks print the whole double range.)
CLI::Validator length_mm(bool zero_allowed) {
  return CLI::Validator(
      [zero_allowed](std::string& text) {
        double v = 0;
        size_t used = 0;
        try {
          v = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != text.size() || !std::isfinite(v))
          return "'" + text + "' is not a finite number of millimetres";
        if (zero_allowed ? v < 0 : v <= 0)
          return text + " mm: must be " + (zero_allowed ? ">= 0" : "> 0");
        return std::string();
      },
      zero_allowed ? "MM>=0" : "MM>0");
}
/// A length flag that may be left out: `target` holds it only when given (no sentinel value).
CLI::Option* add_length(CLI::App* cmd, const std::string& name, std::optional<double>& target,
                        const std::string& help, bool zero_allowed) {
  return cmd
      ->add_option_function<double>(
          name, [&target](const double& v) { target = v; }, help)
      ->check(length_mm(zero_allowed));
}
}  // namespace

int main(int argc, char** argv) {
  using namespace spiralcool;
  CLI::App app{"spiralcool: spiral conformal cooling channels for injection molds (mm, degrees)"};
  app.require_subcommand(0, 1);
  cli::CommonFlags common;
  bool show_version = false;
  app.add_flag("--version", show_version, "print the version of spiralcool and its libraries");
  app.add_flag("-q,--quiet", common.quiet, "print nothing but errors");

  // What every surface command takes: the surface, the BDM's refinement, and --quiet.
  auto add_surface_flags = [&common](CLI::App* cmd, std::string& surface, int& refine) {
    cmd->add_option("SURFACE", surface, "mesh file (OBJ, STL, PLY, OFF) or embedded surface 'dome'")
        ->required();
    cmd->add_option("--refine", refine, "virtual nodes per edge of the Dijkstra graph")
        ->check(CLI::Range(0, 64))
        ->capture_default_str();
    cmd->add_flag("-q,--quiet", common.quiet, "print nothing but errors");
  };

  cli::BdmFlags bdm;
  auto* bdm_cmd = app.add_subcommand("bdm", "boundary-distance map of an open working surface");
  add_surface_flags(bdm_cmd, bdm.surface, bdm.refine);
  bdm_cmd->add_option("--out", bdm.out, "CSV file to write: vertex,x,y,z,distance")->required();

  cli::SpiralFlags sp;
  auto* sp_cmd = app.add_subcommand("spiral", "spiral channel axes on a given working surface");
  add_surface_flags(sp_cmd, sp.surface, sp.refine);
  sp_cmd->add_option("--pitch", sp.pitch_mm, "W: distance between neighbouring turns, mm")
      ->required()
      ->check(length_mm(false));
  sp_cmd->add_option("--out", sp.out, "output directory (axes.csv, regions.csv, report.json)")
      ->required();
  add_length(sp_cmd, "--margin", sp.margin_mm,
             "m: boundary distance of the outermost turn, mm (default W/2)", true);
  sp_cmd->add_option("--pattern", sp.pattern, "spiral | fermat")->capture_default_str();
  sp_cmd
      ->add_option("--linking", sp.linking,
                   "best | drag (paper §3) | winding (level set of a winding field) | rings "
                   "(contour loops joined by lane changes)")
      ->capture_default_str();
  add_length(sp_cmd, "--min-separation", sp.min_separation_mm,
             "turns of one channel closer than this fail a check, mm (default W/2)", true);
  sp_cmd
      ->add_option("--min-radius", sp.min_radius_mm,
                   "end before a turn tighter than this radius, mm (0 = no limit)")
      ->check(length_mm(true))
      ->capture_default_str();

  cli::RunFlags run;
  auto* run_cmd = app.add_subcommand(
      "run",
      "the pipeline from a part: design rules, working surfaces, channel axes, tubes and their "
      "bending tables");
  run_cmd->add_option("part", run.part,
                      "STEP file (.step, .stp), mesh file (OBJ, STL, PLY, OFF) or embedded part "
                      "(helmet, phone-cover, box, filleted-box, ribbed-box, cup, blob, "
                      "holed-plate); default: the job's [part], else helmet. Given "
                      "with --job, it wins over the job's [part]");
  run_cmd->add_option("--job", run.job, "job file (TOML, docs/job-file.md)");
  run_cmd->add_flag("--list-keys", run.list_keys,
                    "print every job-file key with its default, what it accepts and its meaning");
  run_cmd->add_option("--out", run.out, "output directory (default: the job's [output] dir, out)");
  run_cmd->add_flag("-q,--quiet", common.quiet, "print nothing but errors");

  cli::BendFlags bend;
  auto* bend_cmd =
      app.add_subcommand("bend", "the bending post-processor alone, on axis polylines");
  bend_cmd->add_option("axes", bend.axes, "axes.csv (channel,point,x,y,z)")->required();
  bend_cmd->add_option("--out", bend.out, "output directory (tube tables, report.json)")
      ->required();
  bend_cmd->add_option("--job", bend.job, "job file: its [tube] and [bender] sections");
  add_length(bend_cmd, "--od", bend.od_mm, "tube outer diameter, mm", false);
  add_length(bend_cmd, "--wall", bend.wall_mm, "tube wall, mm", false);
  add_length(bend_cmd, "--min-clr", bend.min_clr_mm,
             "smallest centre-line radius, mm (default 3 x OD)", false);
  add_length(bend_cmd, "--tolerance", bend.tolerance_mm, "centre line within this of the axis, mm",
             false);
  add_length(bend_cmd, "--min-straight", bend.min_straight_mm,
             "shortest straight between bends, mm", true);
  bend_cmd->add_option("--process", bend.process, "freeform (default) or rotary-draw")
      ->check(CLI::IsMember({"freeform", "rotary-draw"}));
  bend_cmd->add_option("--die", bend.dies, "rotary-draw die radius, mm (repeat for several)")
      ->check(length_mm(false));
  add_length(bend_cmd, "--clamp", bend.clamp_mm, "rotary-draw clamp length, mm (default 3 x OD)",
             true);
  bend_cmd->add_flag("-q,--quiet", common.quiet, "print nothing but errors");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << " (see spiralcool --help)\n";
    return 2;
  }
  try {
    if (show_version) {
      std::cout << cli::version_text();
      return 0;
    }
    if (*bdm_cmd) return cli::run_bdm(bdm, common);
    if (*sp_cmd) return cli::run_spiral(sp, common);
    if (*run_cmd) return cli::run_run(run, common);
    if (*bend_cmd) return cli::run_bend(bend, common);
    std::cout << app.help();
    return 0;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const DesignError& e) {
    // A design that cannot be made is found before anything is written (a command moves its files
    // into place only at the end), so it is the input's fault: exit 2. Exit 1 means only "written,
    // and a check failed", which a command returns itself.
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const ExportError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: internal: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "error: internal: " << e.what() << "\n";
    return 3;
  }
}
