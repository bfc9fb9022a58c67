// Fitting speed of the free-form bending stage: a planar Archimedean spiral axis of about 10 m
// (pitch 20 mm, inner radius 40 mm, points every 2 mm), fitted with min_clr 36 and tolerance 0.5.
//   taskset -c 1 build/tests/bending_bench --benchmark_repetitions=5

#include <benchmark/benchmark.h>

#include <cmath>

#include "bending/arc_fit.h"

namespace {

std::vector<spiralcool::Vec3> ten_metre_spiral() {
  std::vector<spiralcool::Vec3> p;
  const double a = 40, b = 20 / (2 * M_PI);
  double length = 0;
  for (double t = 0; length < 10000;) {
    const double r = a + b * t;
    p.emplace_back(r * std::cos(t), r * std::sin(t), 0.0);
    t += 2.0 / std::hypot(r, b);
    if (p.size() > 1) length += (p.back() - p[p.size() - 2]).norm();
  }
  return p;
}

void BM_FitFreeform10m(benchmark::State& state) {
  const auto axis = ten_metre_spiral();
  spiralcool::FreeformOptions o;
  o.min_clr_mm = 36;
  size_t bends = 0;
  double deviation = 0;
  for (auto _ : state) {
    const auto fit = spiralcool::fit_freeform(axis, o);
    bends = fit.path.bends();
    deviation = fit.max_deviation_mm;
  }
  state.counters["points"] = static_cast<double>(axis.size());
  state.counters["bends"] = static_cast<double>(bends);
  state.counters["deviation_mm"] = deviation;
}
BENCHMARK(BM_FitFreeform10m)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
