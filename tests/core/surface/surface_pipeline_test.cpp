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

/// W = 20 and a bender of radius 36.
SurfacePipelineOptions bent_at_36() {
  SurfacePipelineOptions o;
  o.spiral.pitch_mm = 20.0;
  o.spiral.bend_radius_mm = 36.0;
  return o;
}

/// The surface designed (at bent_at_36) with `flag` off, then on.
std::pair<SurfaceDesign, SurfaceDesign> designs_without_and_with(
    const Mesh& m, bool SurfacePipelineOptions::*flag) {
  SurfacePipelineOptions o = bent_at_36();
  o.*flag = false;
  SurfaceDesign without = design_surface(m, o);
  o.*flag = true;
  return {std::move(without), design_surface(m, o)};
}

}  // namespace

TEST(SurfacePipeline, DiskGetsOneChannel) {
  expect_design({"disk", make_disk(100.0, {2.5, 0.3, 3}), 20.0, 1});
}
TEST(SurfacePipeline, DumbbellGetsTwoChannels) {
  expect_design({"dumbbell", make_dumbbell(50.0, 70.0, 16.0, {2.5, 0.2, 5}), 20.0, 2});
}
/// The holes issue's targets, without bender (bend radius 0): every channel keeps 90 % of its
/// length with a neighbouring turn within W ± 10 %, no two of its turns come closer than W/2, and
/// 90 % of the area farther than W/2 from the boundary lies within 0.6·W of an axis.
void expect_even_turns(const Case& c) {
  SurfacePipelineOptions o;
  o.spiral.pitch_mm = c.pitch;
  const SurfaceDesign d = design_surface(c.mesh, o);
  EXPECT_GE(d.channels.size(), c.min_channels) << c.name;
  expect_on_surface_uncrossed(c.mesh, d, c.name);
  for (const auto& ch : d.channels) {
    EXPECT_GE(ch.spacing_share, 0.90)
        << c.name << " channel " << ch.id << " (" << ch.linking << ")";
    EXPECT_GE(ch.turn_separation_mm, 0.5 * c.pitch) << c.name << " channel " << ch.id;
    EXPECT_EQ(ch.drag_failures, 0) << c.name << " channel " << ch.id;
  }
  EXPECT_GE(d.coverage.share(), 0.90) << c.name;
  for (const auto& check : d.checks) {
    if (check.name == "turn_separation_mm" || check.name == "coverage") {
      EXPECT_TRUE(check.pass) << c.name << ": " << check.name << " " << check.value;
    }
  }
}

TEST(SurfacePipeline, AnnulusGetsRingsRoundItsHole) {
  // Left uncut: three rings round the hole (r = 90, 70, 50), one lane change each. Cut open, its
  // spiral had turns 0.05·W apart.
  const Mesh ring = make_annulus(100.0, 40.0, {2.5, 0.2, 11});
  expect_even_turns({"annulus", ring, 20.0, 1});
  SurfacePipelineOptions o;
  o.spiral.pitch_mm = 20.0;
  const SurfaceDesign d = design_surface(ring, o);
  ASSERT_EQ(d.decomposition.regions.size(), 1u);
  EXPECT_TRUE(d.decomposition.regions[0].rings);
  EXPECT_EQ(d.decomposition.holes_cut, 0);
  ASSERT_EQ(d.channels.size(), 1u);
  EXPECT_EQ(d.channels[0].linking, "rings");
  EXPECT_EQ(d.channels[0].turns, 3);
}
TEST(SurfacePipeline, PlateWithThreeHolesIsEvenlySpaced) {
  // Holes of radius 15–25, each two pitches from the nearest edge.
  expect_even_turns(
      {"plate with three holes",
       make_plate_with_holes(200.0, {{60, 60, 20}, {145, 55, 15}, {100, 135, 25}}, {2.5, 0.2, 13}),
       20.0, 2});
}
TEST(SurfacePipeline, LShapeIsEvenlySpaced) {
  // §3's spiral keeps 76 % of the L's length within W ± 10 %; the winding field 96 %, but with
  // turns 2.4 mm apart along the arms' ridge. The rings keep the pitch and their distance.
  expect_even_turns({"L", make_l_shape(200.0, {2.5, 0.25, 9}), 20.0, 1});
}
TEST(SurfacePipeline, ThreeLobesAreEvenlySpaced) {
  expect_even_turns({"three lobes", make_trefoil(100.0, 0.5, {2.5, 0.2, 7}), 20.0, 1});
}

TEST(SurfacePipeline, TurnsCloserThanTheSeparationFailItsCheck) {
  // The disk's spiral keeps its turns a pitch apart: held to 1.5 pitches, every candidate is
  // below the limit, the one laid is still the best of them, and the check fails.
  const Mesh disk = make_disk(100.0, {2.5, 0.3, 3});
  SurfacePipelineOptions o;
  o.spiral.pitch_mm = 20.0;
  const SurfaceDesign fine = design_surface(disk, o);
  ASSERT_EQ(fine.channels.size(), 1u);
  EXPECT_NEAR(o.min_separation(), 10.0, 1e-12);
  o.min_separation_mm = 30.0;
  const SurfaceDesign d = design_surface(disk, o);
  ASSERT_EQ(d.channels.size(), 1u);
  const Check* sep = nullptr;
  for (const auto& c : d.checks)
    if (c.name == "turn_separation_mm") sep = &c;
  ASSERT_NE(sep, nullptr);
  EXPECT_FALSE(sep->pass);
  EXPECT_EQ(sep->limit, 30.0);
  EXPECT_NEAR(sep->value, d.channels[0].turn_separation_mm, 1e-12);
  EXPECT_LT(sep->value, 30.0);
  for (const auto& c : fine.checks) {
    if (c.name == "turn_separation_mm") {
      EXPECT_TRUE(c.pass) << c.value;
    }
  }
  // No tubes: no turn gap check.
  for (const auto& c : d.checks) EXPECT_NE(c.name, "turn_gap_mm");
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
      {{"L", make_l_shape(200.0, {2.5, 0.25, 9}), 20.0, 1}, 0.9, 0.9},
      {{"annulus", make_annulus(100.0, 40.0, {2.5, 0.2, 11}), 15.0, 1}, 0.95, 0.85},
      {{"plate with holes",
        make_plate_with_holes(200.0, {{50, 50, 12}, {150, 60, 15}, {100, 140, 18}, {40, 160, 10}},
                              {2.5, 0.2, 13}),
        15.0, 2},
       0.75,
       0.85}};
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
      EXPECT_GE(ch.turn_separation_mm, 0.5 * c.pitch) << c.name << " channel " << ch.id;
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

TEST(SurfacePipeline, ARegionNarrowerThanTwoBendRadiiSaysSo) {
  // A disk 60 mm across at W = 20 holds turns, but none a bender of radius 36 can make: the
  // region's status names that, with its width against 2 × the radius.
  const Mesh m = make_disk(30.0, {1.5, 0.2, 5});
  SurfacePipelineOptions o;
  o.spiral.pitch_mm = 20.0;
  o.spiral.bend_radius_mm = 36.0;
  const SurfaceDesign d = design_surface(m, o);
  ASSERT_EQ(d.outcomes.size(), 1u);
  EXPECT_EQ(d.outcomes[0].status, "no bendable turn");
  EXPECT_NE(d.outcomes[0].detail.find("< 2 × the bend radius, 72 mm"), std::string::npos)
      << d.outcomes[0].detail;
  EXPECT_TRUE(d.channels.empty());
  // Without the bender the same disk gets its spiral.
  o.spiral.bend_radius_mm = 0;
  EXPECT_EQ(design_surface(m, o).outcomes[0].status, "channel");
}

TEST(SurfacePipeline, ASquaresTurnsAreRoundedToTheBenderInsteadOfEndingAtTheFirstCorner) {
  // A 200 mm square at W = 20: its levels are squares with sharp corners, so §3's spiral with a
  // bender of radius 36 stops at the first corner (5 % coverage). On the levels rounded to the
  // radius every turn whose square has room for the fillets is kept: three turns, the innermost
  // on the level of side 100, and no stretch tighter than the bender.
  const Mesh m = make_square(200.0, {2.5, 0.2, 11});
  SurfacePipelineOptions o;
  o.spiral.pitch_mm = 20.0;
  o.spiral.bend_radius_mm = 36.0;
  o.linking = Linking::kDrag;
  const SurfaceDesign d = design_surface(m, o);
  ASSERT_EQ(d.channels.size(), 1u);
  const ChannelAxis& c = d.channels[0];
  EXPECT_EQ(c.linking, "drag, rounded levels");
  EXPECT_GE(c.turns, 3);
  EXPECT_GE(c.tightest_radius_mm, 36.0);
  EXPECT_GE(c.turn_separation_mm, 0.9 * 20.0);
  EXPECT_GT(d.coverage.share(), 0.6);
  // Every point on the square (no standoff room: a surface alone).
  for (const Vec3& p : c.points) EXPECT_NEAR(p.z(), 0.0, 1e-9);
}

TEST(SurfacePipeline, TheMiddleALongPlatesSpiralCannotReachGetsAPocketsPassThePitchFromIt) {
  // A 300 × 120 plate at W = 20 with a bender of radius 36: a turn needs a level 2 × 1.08 R wide,
  // so the spiral runs out of turns about 40 in from the edges and leaves a middle some 220 × 80
  // bare — wider than 2W. That pocket gets a channel of its own (a pass along its ridge), at least
  // the separation limit from the spiral round it, and the coverage rises by what it covers.
  const Mesh m =
      make_grid_region(0, 0, 300, 120, [](double, double) { return true; }, {2.0, 0.2, 7});
  const SurfacePipelineOptions o = bent_at_36();
  const auto [bare, d] = designs_without_and_with(m, &SurfacePipelineOptions::fill_pockets);
  ASSERT_EQ(bare.channels.size(), 1u);
  ASSERT_EQ(d.channels.size(), 2u);
  // The region's own channel is the same either way.
  EXPECT_EQ(d.channels[0].points, bare.channels[0].points);
  EXPECT_FALSE(d.channels[0].pocket);
  const ChannelAxis& p = d.channels[1];
  EXPECT_TRUE(p.pocket);
  EXPECT_EQ(p.region, d.channels[0].region);
  ASSERT_EQ(d.outcomes.size(), 1u);
  EXPECT_EQ(d.outcomes[0].pocket_channels, std::vector<std::string>{p.id});
  // Along the plate's middle line, y = 60 (the pocket is lopsided where the spiral ends), well
  // inside it.
  EXPECT_GT(p.length_mm, 150.0);
  for (const Vec3& q : p.points) {
    EXPECT_NEAR(q.y(), 60.0, 15.0);
    EXPECT_GT(q.x(), 30.0);
    EXPECT_LT(q.x(), 270.0);
  }
  // At least the separation limit (W/2) from every point of the spiral, in fact about W.
  double nearest = 1e9;
  for (const Vec3& q : p.points)
    for (const Vec3& s : d.channels[0].points) nearest = std::min(nearest, (q - s).norm());
  EXPECT_GE(nearest, o.min_separation());
  EXPECT_GE(nearest, 0.8 * 20.0);
  EXPECT_GT(d.coverage.share(), bare.coverage.share() + 0.1);
  // It adds no failed check: the pocket's channel passes its own.
  int failed = 0, failed_bare = 0;
  for (const Check& c : d.checks) failed += !c.pass;
  for (const Check& c : bare.checks) failed_bare += !c.pass;
  EXPECT_LE(failed, failed_bare);
}

TEST(SurfacePipeline, ASpiralWindsRoundAPinsHoleInsteadOfDoublingBackAlongItsCut) {
  // A disk of radius 100 at W = 20, bender radius 36, with one 6 mm hole (a pin's cut) 25 mm off
  // its centre. Cut open, the hole's cut turns the spiral back along it; laid on the distance to
  // the outside alone, the turns pass round the hole, and the spiral ends where it first comes
  // within the margin of it.
  const double cx = 125.0, cy = 100.0, r = 6.0;
  const Mesh m = make_grid_region(0, 0, 200, 200,
                                  [&](double x, double y) {
                                    return std::hypot(x - 100, y - 100) < 100 &&
                                           std::hypot(x - cx, y - cy) > r;
                                  },
                                  {2.0, 0.2, 13});
  const SurfacePipelineOptions o = bent_at_36();
  const auto [cut, d] = designs_without_and_with(m, &SurfacePipelineOptions::round_holes);
  ASSERT_EQ(d.decomposition.holes_cut, 1);
  ASSERT_GE(d.channels.size(), 1u);
  const ChannelAxis& c = d.channels[0];
  EXPECT_EQ(c.linking, "drag, round the holes");
  EXPECT_GE(c.turns, 2u);
  EXPECT_GE(c.turn_separation_mm, 0.9 * 20.0);
  EXPECT_GE(c.tightest_radius_mm, 36.0);
  // No point nearer the hole than the margin (W/2 from its edge).
  for (const Vec3& p : c.points)
    EXPECT_GE(std::hypot(p.x() - cx, p.y() - cy), r + o.spiral.margin() - 0.5);
  EXPECT_GT(d.coverage.share(), cut.coverage.share() + 0.05);
  EXPECT_GT(d.coverage.share(), 0.75);
}
