#include "core/surface/ridge_pass.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/samples/shapes.h"
#include "core/surface/boundary_distance.h"
#include "core/surface/surface_pipeline.h"

using namespace spiralcool;

namespace {

/// A strip 200 × 40 mm: narrower than two bend radii of 36, so no spiral turn fits.
Mesh strip() {
  return make_grid_region(0, 0, 200, 40, [](double, double) { return true; }, {2.0, 0.2, 7});
}

}  // namespace

TEST(RidgePass, RunsAlongAStripsMiddleFromEndToEnd) {
  const Mesh m = strip();
  const auto bdm = boundary_distance(m).distance;
  SpiralOptions o;
  o.pitch_mm = 20;  // margin 10
  const SpiralResult r = ridge_pass(m, bdm, o);
  ASSERT_EQ(r.turns(), 1);
  EXPECT_EQ(r.end, SpiralEnd::kRidge);
  // On the crest: the BDM's ridge of a strip is its middle line, y = 20, between the points where
  // the two ends' distance reaches the margin, x = 10 … 190 (a strip's BDM near its end is the
  // distance to the end, so the ridge forks into the corners there).
  size_t on_middle = 0;
  for (const auto& p : r.points) on_middle += std::abs(p.position.y() - 20) < 2.5;
  EXPECT_GT(on_middle, 0.8 * static_cast<double>(r.points.size()));
  for (double b : r.bdm) EXPECT_GE(b, o.margin() - 1e-9);
  const double along = std::abs(r.points.back().position.x() - r.points.front().position.x());
  EXPECT_GT(along, 160.0);
  EXPECT_LT(r.length_mm, 1.15 * 200.0);
}

TEST(RidgePass, AStripNarrowerThanTwoBendRadiiGetsAPassInsteadOfNoChannel) {
  SurfacePipelineOptions o;
  o.spiral.pitch_mm = 20;
  o.spiral.bend_radius_mm = 36;
  const SurfaceDesign d = design_surface(strip(), o);
  ASSERT_EQ(d.channels.size(), 1u);
  EXPECT_EQ(d.channels[0].linking, "ridge pass");
  EXPECT_GE(d.channels[0].tightest_radius_mm, 36.0);
  EXPECT_GT(d.coverage.share(), 0.5);
  // Without the pass (drag linking alone) the strip has none, and says why.
  o.linking = Linking::kDrag;
  const SurfaceDesign none = design_surface(strip(), o);
  EXPECT_TRUE(none.channels.empty());
  EXPECT_EQ(none.outcomes[0].status, "no bendable turn");
}
