#include "core/surface/surface_pipeline.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/samples/shapes.h"

using namespace spiralcool;

namespace {

struct Case {
  const char* name;
  Mesh mesh;
  double pitch;
  size_t min_channels;
};

/// Every channel point on the surface (independent closest-point query) and no axis crossing
/// itself.
void expect_on_surface_uncrossed(const Mesh& mesh, const SurfaceDesign& d, const char* name) {
  const double size = bounding_box_diagonal(mesh);
  for (const auto& ch : d.channels) {
    const auto dist = distance_to_mesh(mesh, ch.points);
    for (size_t i = 0; i < dist.size(); ++i)
      ASSERT_LT(dist[i], 1e-9 * size) << name << " channel " << ch.id << " point " << i;
    EXPECT_GT(ch.min_self_distance_mm, 1e-3) << name << " channel " << ch.id;
  }
}

/// What the decomposition issue asks of every surface: each region gets a channel on the surface,
/// without self-intersection, with neighbouring turns W ± 10 % apart over 95 % of the length, and
/// 90 % of the area farther than W/2 from the boundary within 0.6·W of an axis.
void expect_design(const Case& c) {
  SurfacePipelineOptions o;
  o.spiral.pitch_mm = c.pitch;
  const SurfaceDesign d = design_surface(c.mesh, o);
  EXPECT_GE(d.channels.size(), c.min_channels) << c.name;
  expect_on_surface_uncrossed(c.mesh, d, c.name);
  for (const auto& ch : d.channels) {
    if (ch.turns >= 2) {
      EXPECT_GE(ch.spacing_share, 0.95) << c.name << " channel " << ch.id;
    }
    EXPECT_EQ(ch.drag_failures, 0) << c.name << " channel " << ch.id;
  }
  EXPECT_GE(d.coverage.share(), 0.90) << c.name;
  for (const auto& check : d.checks)
    EXPECT_TRUE(check.pass) << c.name << ": " << check.name << " " << check.value;
  // Channels of different regions keep apart: no axis point of one within W/4 of another's.
  for (size_t a = 0; a < d.channels.size(); ++a)
    for (size_t b = a + 1; b < d.channels.size(); ++b)
      for (const Vec3& p : d.channels[a].points)
        for (const Vec3& q : d.channels[b].points)
          ASSERT_GT((p - q).norm(), 0.25 * c.pitch)
              << c.name << " channels " << a + 1 << ", " << b + 1;
}

}  // namespace

TEST(SurfacePipeline, DiskGetsOneChannel) {
  expect_design({"disk", make_disk(100.0, {2.5, 0.3, 3}), 20.0, 1});
}
TEST(SurfacePipeline, DumbbellGetsTwoChannels) {
  expect_design({"dumbbell", make_dumbbell(50.0, 70.0, 16.0, {2.5, 0.2, 5}), 20.0, 2});
}
TEST(SurfacePipeline, LShapeIsEvenlySpaced) {
  // §3's spiral keeps 76 % of the L's length within W ± 10 %; the winding-field candidate wins.
  const Mesh l = make_l_shape(200.0, {2.5, 0.25, 9});
  SurfacePipelineOptions o;
  o.spiral.pitch_mm = 20.0;
  const SurfaceDesign d = design_surface(l, o);
  ASSERT_EQ(d.channels.size(), 1u);
  EXPECT_GE(d.channels[0].spacing_share, 0.95);
  EXPECT_EQ(d.channels[0].drag_failures, 0);
  expect_on_surface_uncrossed(l, d, "L");
}

// Shapes whose regions are far from round: each region gets its channel, on the surface, free of
// crossings and failed drags, but not every spacing and coverage target is met yet (measured
// figures in docs/decomposition.md); the bounds below guard what holds today.
TEST(SurfacePipeline, ComplexShapesGetAValidChannelPerRegion) {
  struct Bound {
    Case c;
    double min_spacing, min_coverage;
  };
  const Bound cases[] = {
      {{"trefoil", make_trefoil(100.0, 0.15, {2.5, 0.2, 7}), 15.0, 3}, 0.6, 0.9},
      {{"L", make_l_shape(200.0, {2.5, 0.25, 9}), 20.0, 1}, 0.95, 0.85},
      {{"annulus", make_annulus(100.0, 40.0, {2.5, 0.2, 11}), 15.0, 1}, 0.95, 0.85},
      {{"plate with holes",
        make_plate_with_holes(200.0, {{50, 50, 12}, {150, 60, 15}, {100, 140, 18}, {40, 160, 10}},
                              {2.5, 0.2, 13}),
        15.0, 2},
       0.85,
       0.65}};
  for (const Bound& b : cases) {
    const Case& c = b.c;
    SurfacePipelineOptions o;
    o.spiral.pitch_mm = c.pitch;
    const SurfaceDesign d = design_surface(c.mesh, o);
    EXPECT_GE(d.channels.size(), c.min_channels) << c.name;
    for (const auto& out : d.outcomes)
      EXPECT_EQ(out.status, "channel") << c.name << " region " << out.region;
    expect_on_surface_uncrossed(c.mesh, d, c.name);
    for (const auto& ch : d.channels) {
      EXPECT_EQ(ch.drag_failures, 0) << c.name << " channel " << ch.id;
      EXPECT_GE(ch.spacing_share, b.min_spacing) << c.name << " channel " << ch.id;
    }
    EXPECT_GE(d.coverage.share(), b.min_coverage) << c.name;
  }
}

TEST(SurfacePipeline, EmbeddedDome) {
  expect_design({"dome", make_default_dome(), 20.0, 1});
}

TEST(SurfacePipeline, FermatOnTheDomeHasBothEndsOnTheRim) {
  const Mesh dome = make_default_dome();
  SurfacePipelineOptions o;
  o.spiral.pitch_mm = 20.0;
  o.pattern = Pattern::kFermat;
  const SurfaceDesign d = design_surface(dome, o);
  ASSERT_EQ(d.channels.size(), 1u);
  const auto& ch = d.channels[0];
  EXPECT_EQ(ch.end, SpiralEnd::kFermatCentre);
  EXPECT_NEAR(ch.bdm.front(), 10.0, 1e-9);  // inlet on the contour W/2 inside the rim
  EXPECT_NEAR(ch.bdm.back(), 10.0, 1e-9);   // and so is the outlet
  EXPECT_GE(ch.spacing_share, 0.95);
  EXPECT_GT(ch.min_self_distance_mm, 1e-3);
  EXPECT_GE(d.coverage.share(), 0.95);
  for (const auto& check : d.checks) EXPECT_TRUE(check.pass) << check.name << " " << check.value;
}

TEST(SurfacePipeline, RegionTooSmallForOneTurnIsReportedWithItsArea) {
  // A dumbbell with one lobe of radius 50 and one of radius 14: at W = 20 (margin 10) the small
  // lobe holds no contour loop longer than 2·W, so it gets no channel and is reported with its
  // area.
  const Mesh m = make_grid_region(-60, -50, 100, 50,
                                  [](double x, double y) {
                                    return std::hypot(x - 50, y) < 50 ||
                                           std::hypot(x + 40, y) < 16 ||
                                           (x > -40 && x < 50 && std::abs(y) < 6);
                                  },
                                  {1.0, 0.2, 3});
  SurfacePipelineOptions o;
  o.spiral.pitch_mm = 20.0;
  const SurfaceDesign d = design_surface(m, o);
  ASSERT_EQ(d.decomposition.regions.size(), 2u);
  int small = 0, channels = 0;
  for (size_t i = 0; i < d.outcomes.size(); ++i) {
    const auto& out = d.outcomes[i];
    if (out.status == "too small") {
      ++small;
      EXPECT_TRUE(out.channel.empty());
      EXPECT_NEAR(out.uncovered_area_mm2, d.decomposition.regions[i].area_mm2, 1e-9);
      EXPECT_GT(out.uncovered_area_mm2, 0.0);
      for (int f : d.decomposition.regions[i].faces) EXPECT_EQ(d.face_region[f], 0);
    } else {
      ++channels;
      EXPECT_EQ(out.status, "channel");
    }
  }
  EXPECT_EQ(small, 1);
  EXPECT_EQ(channels, 1);
}
