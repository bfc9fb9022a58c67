// Speed of the tube-level checks (issue 13): for one flat spiral tube of 2, 4 and 8 m above a
// plate part, everything `run` measures on a built tube — clearances to the part, two pins and
// itself (bending/tube_clearance), the block fit (bending/block_fit), the bend sequence from both
// ends (bending/bend_sequence, bend_from = auto) and the flow (bending/flow). The fit is made once,
// outside the timing. The growth from 2 to 8 m shows whether the checks stay near linear.
//   taskset -c 1 build/tests/checks_bench --benchmark_repetitions=3

#include <benchmark/benchmark.h>

#include <cmath>

#include "bending/arc_fit.h"
#include "bending/bend_sequence.h"
#include "bending/block_fit.h"
#include "bending/flow.h"
#include "bending/tube_clearance.h"
#include "core/samples/shapes.h"

namespace {

using spiralcool::Vec3;

/// A flat Archimedean spiral from r = 40 mm outward, 20 mm pitch, of `length_mm`, in z = 12.7.
std::vector<Vec3> spiral(double length_mm) {
  std::vector<Vec3> p;
  const double a = 40, b = 20 / (2 * M_PI);
  double length = 0;
  for (double t = 0; length < length_mm;) {
    const double r = a + b * t;
    p.emplace_back(r * std::cos(t), r * std::sin(t), 12.7);
    t += 1.0 / std::hypot(r, b);
    if (p.size() > 1) length += (p.back() - p[p.size() - 2]).norm();
  }
  return p;
}

void BM_TubeChecks(benchmark::State& state) {
  const double length = 1000.0 * static_cast<double>(state.range(0));
  spiralcool::FreeformOptions fo;
  fo.min_clr_mm = 36;
  fo.tolerance_mm = 0.5;
  const spiralcool::TubePath path = spiralcool::fit_freeform(spiral(length), fo).path;
  spiralcool::ShapeOptions so;
  so.edge_mm = 5;
  so.jitter = 0;
  spiralcool::Mesh plate = spiralcool::make_square(500, so);
  for (auto v : plate.vertices()) plate.set_point(v, plate.point(v) - Vec3(250, 250, 0));
  spiralcool::TubeClearanceOptions co;
  co.part = &plate;
  for (int k = 0; k < 2; ++k) {
    spiralcool::KeepOut pin;
    pin.name = "ejector pin " + std::to_string(k + 1);
    pin.at = Vec3(60.0 * k - 30, 10, 0);
    pin.direction = Vec3(0, 0, 1);
    pin.diameter_mm = 6;
    pin.clearance_mm = 3;
    co.zones.push_back(pin);
  }
  spiralcool::BlockFitOptions bo;
  bo.block = {-300, -300, -50, 300, 300, 100};
  spiralcool::BendSequenceOptions bs;
  bs.od_mm = 12;
  spiralcool::FlowOptions flow;
  size_t checks = 0;
  for (auto _ : state) {
    std::vector<spiralcool::Check> c = spiralcool::tube_clearances({{"s", path}}, co);
    for (auto& k : spiralcool::block_fit_checks("s", path, bo)) c.push_back(k);
    c.push_back(spiralcool::choose_bend_end(path, spiralcool::BendFrom::kAuto, bs).check);
    benchmark::DoNotOptimize(spiralcool::tube_flow(path, flow));
    checks = c.size();
  }
  state.counters["checks"] = static_cast<double>(checks);
  state.counters["bends"] = static_cast<double>(path.bends());
}
BENCHMARK(BM_TubeChecks)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);

// The bend sequence alone, from both ends: each head place marches its stock across the tube's
// extent, which grows as the square root of a flat spiral's length.
void BM_BendSequenceBothEnds(benchmark::State& state) {
  spiralcool::FreeformOptions fo;
  fo.min_clr_mm = 36;
  fo.tolerance_mm = 0.5;
  const spiralcool::TubePath path =
      spiralcool::fit_freeform(spiral(1000.0 * static_cast<double>(state.range(0))), fo).path;
  spiralcool::BendSequenceOptions bs;
  bs.od_mm = 12;
  for (auto _ : state)
    benchmark::DoNotOptimize(spiralcool::choose_bend_end(path, spiralcool::BendFrom::kAuto, bs));
}
BENCHMARK(BM_BendSequenceBothEnds)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
