// SpiralCool as a library, from a part to tube tables and STEP: what `spiralcool run` does, in
// one page. The part is the embedded helmet (the paper's case study I), or a mesh or STEP file
// named on the command line; the files go to OUT_DIR (default example_out).
//   Run: build/examples/part_to_step [PART] [OUT_DIR]
// CI builds it with the rest, so it cannot fall behind the library.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "bending/channel_tubes.h"
#include "bending/tube_design.h"
#include "core/mesh/mesh_io.h"
#include "core/mold/materials.h"
#include "core/mold/part_pipeline.h"
#include "core/samples/parts.h"
#include "export/tables.h"
#include "step/step_part.h"
#include "step/tube_step.h"

using namespace spiralcool;

int main(int argc, char** argv) try {
  const std::string source = argc > 1 ? argv[1] : "helmet";
  const std::filesystem::path out = argc > 2 ? argv[2] : "example_out";

  // 1. The part: a STEP or mesh file, else the embedded helmet.
  Mesh part = source == "helmet"     ? make_embedded_part("helmet")
              : is_step_path(source) ? read_step_part(source).mesh
                                     : read_mesh(source).mesh;

  // 2. Design rules, offset, mould halves, boundary distance, decomposition and spirals: ABS in
  //    P20, a 2.5 mm wall, a 20 s cycle, l_m = 12.7 and W = 20 as in the paper, 12 × 1 tube.
  TubeOptions tube;
  tube.od_mm = 12;
  tube.wall_mm = 1;
  PartPipelineOptions o;
  o.rules.mold = *find_mold_material("P20");
  o.rules.plastic = *find_plastic("ABS");
  o.rules.wall_mm = 2.5;
  o.rules.cycle_s = 20;
  o.rules.bore_mm = tube.od_mm - 2 * tube.wall_mm;
  o.rules.depth_mm = 12.7;
  o.rules.pitch_mm = 20;
  o.surface.spiral.bend_radius_mm = bend_radius_mm(tube);  // no turn tighter than the bender
  o.surface.min_turn_gap_mm = tube.od_mm + 3;              // 3 mm of steel between turns
  o.tube_radius_mm = 0.5 * tube.od_mm;
  const PartDesign d = design_part(part, o);

  // 3. Tubes: each channel's axis with legs out of the block, fitted with straights and arcs.
  ChannelTubesOptions to;
  to.tube = tube;
  to.legs.block = d.block;
  to.legs.bend_radius_mm = bend_radius_mm(tube);
  to.via_mm = 0.25 * to.legs.bend_radius_mm;
  to.draw = o.halves.draw.normalized();
  to.part = &part;
  to.clearance.tube_od_mm = tube.od_mm;
  std::vector<ChannelTubeInput> in;
  for (size_t i = 0; i < d.channels.size(); ++i)
    in.push_back({d.channels[i].id, d.channels[i].points,
                  d.channel_surface[i].rfind("cavity", 0) == 0 ? to.draw : Vec3(-to.draw)});
  const std::vector<ChannelTube> tubes = design_channel_tubes(in, to);

  // 4. Tables and STEP.
  std::filesystem::create_directories(out);
  std::vector<StepTube> cad;
  for (size_t i = 0; i < tubes.size(); ++i) {
    const std::string& id = d.channels[i].id;
    const TubeDesign& t = tubes[i].tube;
    std::ofstream(out / ("tube_" + id + "_lra.csv")) << tube_lra_csv(t.fit.lra);
    std::printf("%-9s %5zu bends, cut length %7.1f mm, smallest CLR %5.1f mm, %s\n", id.c_str(),
                t.fit.path.bends(), t.fit.lra.cut_length_mm, t.fit.lra.min_clr_mm,
                t.pass() ? "within the bender's limits" : "a limit failed");
    cad.push_back({id, t.fit.path, tubes[i].axis, tube.od_mm, tube.wall_mm});
  }
  const StepExportResult step = write_step_files(
      cad, {out / "tubes.step", out / "bores.step", out / "axes.step", out / "axes.igs"});
  for (const std::string& w : step.warnings) std::printf("warning: %s\n", w.c_str());
  std::printf("wrote %zu tubes to %s\n", cad.size(), out.string().c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "error: %s\n", e.what());
  return 2;
}
