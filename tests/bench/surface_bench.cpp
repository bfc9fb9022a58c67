// Speed of the surface stages on the embedded ~48k-triangle dome (W = 20 mm, k = 3), single thread.
// Run: build/tests/surface_bench   (Release build; see docs/performance.md for the figures)

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "core/samples/shapes.h"
#include "core/surface/boundary_distance.h"
#include "core/surface/contours.h"
#include "core/surface/decomposition.h"
#include "core/surface/spiral.h"
#include "core/surface/surface_pipeline.h"

using namespace spiralcool;

namespace {

const Mesh& dome() {
  static const Mesh mesh = make_default_dome();
  return mesh;
}
const std::vector<double>& dome_bdm() {
  static const std::vector<double> d = boundary_distance(dome()).distance;
  return d;
}
constexpr double kPitch = 20.0;

void peak_rss(benchmark::State& state) {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  state.counters["peak_rss_MB"] = static_cast<double>(u.ru_maxrss) / 1024.0;
  state.counters["faces"] = static_cast<double>(dome().n_faces());
}

void BM_BoundaryDistance(benchmark::State& state) {
  BoundaryDistanceOptions o;
  o.refine = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(boundary_distance(dome(), o));
  peak_rss(state);
}
BENCHMARK(BM_BoundaryDistance)->Arg(3)->Unit(benchmark::kMillisecond);

void BM_TopologyScan(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(omega_simple(dome(), dome_bdm(), kPitch));
  peak_rss(state);
}
BENCHMARK(BM_TopologyScan)->Unit(benchmark::kMillisecond);

void BM_Spiral(benchmark::State& state) {
  SpiralOptions o;
  o.pitch_mm = kPitch;
  for (auto _ : state) benchmark::DoNotOptimize(spiral(dome(), dome_bdm(), o));
  peak_rss(state);
}
BENCHMARK(BM_Spiral)->Unit(benchmark::kMillisecond);

// The target: BDM + contours + spiral together.
void BM_BdmContoursSpiral(benchmark::State& state) {
  SpiralOptions o;
  o.pitch_mm = kPitch;
  for (auto _ : state) {
    const auto bdm = boundary_distance(dome());
    benchmark::DoNotOptimize(omega_simple(dome(), bdm.distance, kPitch));
    benchmark::DoNotOptimize(spiral(dome(), bdm.distance, o));
  }
  peak_rss(state);
}
BENCHMARK(BM_BdmContoursSpiral)->Unit(benchmark::kMillisecond);

// The decomposition issue's target: decomposition plus one spiral per region on a ~50k-triangle
// surface with 3 to 5 regions (a three-lobed plate, W = 15 mm).
const Mesh& lobes() {
  static const Mesh mesh = make_trefoil(130.0, 0.15, {1.45, 0.2, 7});
  return mesh;
}

void BM_DecompositionAndSpirals(benchmark::State& state) {
  DecompositionOptions o;
  o.omega_mm = 15.0;
  SpiralOptions so;
  so.pitch_mm = 15.0;
  size_t regions = 0;
  for (auto _ : state) {
    // The surface's own BDM is part of the work: the decomposition starts from it.
    const auto bdm = boundary_distance(lobes()).distance;
    o.surface_bdm = &bdm;
    const auto d = decompose(lobes(), o);
    for (const auto& r : d.regions) benchmark::DoNotOptimize(spiral(r.mesh.mesh, r.bdm, so));
    regions = d.regions.size();
  }
  state.counters["regions"] = static_cast<double>(regions);
  state.counters["faces"] = static_cast<double>(lobes().n_faces());
}
BENCHMARK(BM_DecompositionAndSpirals)->Unit(benchmark::kMillisecond);

// What `spiralcool spiral` runs per surface: BDM, decomposition, the three spiral candidates per
// region (§3 dragging, winding field with fixed and with free boundary), their spacing and coverage
// measures, and the checks.
void BM_DesignSurface(benchmark::State& state) {
  SurfacePipelineOptions o;
  o.spiral.pitch_mm = 15.0;
  size_t regions = 0;
  for (auto _ : state) {
    const auto d = design_surface(lobes(), o);
    regions = d.decomposition.regions.size();
    benchmark::DoNotOptimize(d.channels.data());
  }
  state.counters["regions"] = static_cast<double>(regions);
  state.counters["faces"] = static_cast<double>(lobes().n_faces());
}
BENCHMARK(BM_DesignSurface)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
