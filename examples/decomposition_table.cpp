// Prints, for the generated surfaces of the decomposition tests, the regions, each channel's share
// of its length with neighbouring turns within W ± 10 %, drag failures, how close its turns come
// (turn separation, in pitches) and the coverage: the table in docs/decomposition.md.
//   Run: build/examples/decomposition_table [spiral|fermat]

#include <cstdio>
#include <cstring>
#include <string>

#include "core/samples/shapes.h"
#include "core/surface/surface_pipeline.h"

int main(int argc, char** argv) {
  using namespace spiralcool;
  const bool fermat = argc > 1 && std::strcmp(argv[1], "fermat") == 0;
  struct Case {
    const char* name;
    Mesh mesh;
    double pitch;
  };
  const Case cases[] = {
      {"disk R 100", make_disk(100.0, {2.5, 0.3, 3}), 20.0},
      {"dumbbell", make_dumbbell(50.0, 70.0, 16.0, {2.5, 0.2, 5}), 20.0},
      {"three lobes", make_trefoil(100.0, 0.15, {2.5, 0.2, 7}), 15.0},
      {"L 200", make_l_shape(200.0, {2.5, 0.25, 9}), 20.0},
      {"annulus 40-100", make_annulus(100.0, 40.0, {2.5, 0.2, 11}), 15.0},
      {"plate, 4 holes",
       make_plate_with_holes(200.0, {{50, 50, 12}, {150, 60, 15}, {100, 140, 18}, {40, 160, 10}},
                             {2.5, 0.2, 13}),
       15.0},
      {"embedded dome", make_default_dome(), 20.0},
  };
  std::printf(
      "surface,W,regions,channel linking / spacing %% / drag failures / turn separation W,"
      "coverage %%\n");
  for (const Case& c : cases) {
    SurfacePipelineOptions o;
    o.spiral.pitch_mm = c.pitch;
    if (fermat) o.pattern = Pattern::kFermat;
    const SurfaceDesign d = design_surface(c.mesh, o);
    std::string channels;
    for (const auto& ch : d.channels) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s%s/%.1f/%d/%.2f", channels.empty() ? "" : "; ",
                    ch.linking.c_str(), 100 * ch.spacing_share, ch.drag_failures,
                    ch.turn_separation_mm / c.pitch);
      channels += buf;
    }
    std::printf("%s,%g,%zu,%s,%.1f\n", c.name, c.pitch, d.decomposition.regions.size(),
                channels.c_str(), 100 * d.coverage.share());
  }
}
