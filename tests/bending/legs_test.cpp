#include "bending/legs.h"

#include <gtest/gtest.h>

#include <cmath>

#include "bending/channel_tubes.h"
#include "bending/tube_path.h"

using namespace spiralcool;

namespace {
LegOptions block_options() {
  LegOptions o;
  o.bend_radius_mm = 40;
  o.block = {-100, -100, -50, 100, 100, 100};
  o.stub_mm = 20;
  return o;
}
}  // namespace

// Out of a horizontal end up to the back face: one 90° arc of the leg's radius whose straights
// cross 40 mm on, then straight through the face at z = 100 and 20 mm beyond.
TEST(Legs, AQuarterTurnUpToTheBackFace) {
  const Leg leg = leg_out(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 1), block_options());
  ASSERT_EQ(leg.path.points.size(), 3u);
  EXPECT_LT((leg.path.points[1] - Vec3(40, 0, 0)).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(leg.path.clr[1], 40.0);
  EXPECT_LT((leg.path.points[2] - Vec3(40, 0, 120)).norm(), 1e-9);
  EXPECT_LT((leg.exit - Vec3(40, 0, 100)).norm(), 1e-6);
  EXPECT_EQ(leg.face, "+z");
  EXPECT_NEAR(leg.turn_deg, 90.0, 1e-9);
  // Arc length 40·π/2, then 60 mm up to the face.
  EXPECT_NEAR(leg.length_mm, 20 * M_PI + 60, 0.05);
  for (const Vec3& p : leg.points) EXPECT_GE(p.z(), -1e-9);
}

// A two-turn leg (first away from the part, a straight, then to the exit) and a reversal, which
// has no crossing point and is made of two halves: both rebuild from their LRA tables.
TEST(Legs, TwoTurnsAndAReversalAreExactXyzr) {
  const LegOptions o = block_options();
  const Leg two = leg_out(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 1), o, Vec3(0, 1, 0), 10);
  ASSERT_EQ(two.path.bends(), 2u);
  const LraTable lra = lra_from_path(two.path);
  EXPECT_NEAR(lra.rows[0].a, 90.0, 1e-9);
  EXPECT_NEAR(lra.rows[1].l, 10.0, 1e-9);  // the straight between the turns
  EXPECT_NEAR(lra.rows[1].a, 90.0, 1e-9);
  EXPECT_LT(rigid_residual(two.path.points, path_from_lra(lra).points), 1e-9);
  const Leg back = leg_out(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(-1, 0, 0), o);
  ASSERT_EQ(back.path.bends(), 2u);
  EXPECT_NEAR(back.turn_deg, 180.0, 1e-9);
  EXPECT_LT(rigid_residual(back.path.points, path_from_lra(lra_from_path(back.path)).points), 1e-9);
}

// Spliced onto a fitted tube whose first and last straights they continue, the legs give one
// tube: its LRA table exists (no overlapping tangents), starts and ends at the legs' tips, and
// the straights through the old end points are straight.
TEST(Legs, LegsSpliceOntoTheTubeWithoutAKink) {
  TubePath tube;
  tube.points = {{0, 0, 0}, {60, 0, 0}, {60, 60, 0}};
  tube.clr = {0, 40, 0};
  LegOptions o = block_options();
  o.block = {-200, -200, -50, 200, 200, 100};
  const Leg in =
      leg_out(tube.points[0], (tube.points[0] - tube.points[1]).normalized(), Vec3(0, 0, 1), o);
  const Leg out =
      leg_out(tube.points[2], (tube.points[2] - tube.points[1]).normalized(), Vec3(0, 0, 1), o);
  const TubePath whole = with_legs(tube, in, out);
  EXPECT_EQ(whole.bends(), 3u);
  const LraTable lra = lra_from_path(whole);
  EXPECT_EQ(whole.points.front(), in.path.points.back());
  EXPECT_EQ(whole.points.back(), out.path.points.back());
  for (size_t i = 1; i + 1 < lra.rows.size(); ++i) EXPECT_GE(lra.rows[i].l, 0.0);
  // The inlet leg's vertex, the tube's start and its first bend are collinear.
  const Vec3 a = whole.points[1], b = tube.points[0], c = whole.points[2];
  EXPECT_LT((b - a).cross(c - b).norm() / ((b - a).norm() * (c - b).norm()), 1e-12);
  EXPECT_NEAR(
      lra.cut_length_mm,
      in.length_mm + o.stub_mm + out.length_mm + o.stub_mm + (lra_from_path(tube).cut_length_mm),
      0.01);  // the legs' lengths are measured on their 1 mm samples
}

// Routing picks a way out that keeps clear; where none does, the clash is reported with the
// channel it comes too near, how near, and where.
TEST(Legs, ClashesWithAnotherChannelAreReportedWithTheirPlace) {
  LegOptions o = block_options();
  RouteInput a{"1", {{0, 0, 0}, {-80, 0, 0}}, {}, {}, {Vec3(0, 0, 1)}, {Vec3(0, 0, 1)}};
  // Channel 2 runs right above where channel 1's inlet leg must rise.
  RouteInput b{
      "2", {{-60, -50, 30}, {40, -50, 30}, {40, 50, 30}}, {}, {}, {Vec3(0, 0, 1)}, {Vec3(0, 0, 1)}};
  LegObstacles ob;
  ob.axes = {a.axis, b.axis};
  const auto routes = route_legs({a, b}, o, ob);
  const auto clashes = leg_clashes(routes, ob);
  bool found = false;
  for (const Check& k : clashes) {
    EXPECT_EQ(k.name, "leg_clearance");
    EXPECT_FALSE(k.pass);
    EXPECT_LT(k.value, k.limit);
    EXPECT_EQ(k.limit, 15.0);
    EXPECT_TRUE(k.at.has_value());
    if (k.channel == "1" && k.to.rfind("channel 2 (", 0) == 0) found = true;
  }
  EXPECT_TRUE(found);
  // Alone, channel 1's legs keep clear of everything.
  LegObstacles alone;
  alone.axes = {a.axis};
  EXPECT_TRUE(leg_clashes(route_legs({a}, o, alone), alone).empty());
}

// A leg that cannot keep clear of another channel at first shortens its own axis a tube spacing
// (15 mm) at a time until it can: here channel 2 crosses 20 mm in front of channel 1's inlet,
// where every way out comes within 15 mm of it; shortened, the leg passes it 15 mm or more away.
TEST(Legs, AnEndIsShortenedUntilItsLegKeepsClear) {
  auto line = [](Vec3 a, Vec3 b) {
    std::vector<Vec3> p;
    for (int i = 0; i <= 100; ++i) p.push_back(a + (b - a) * (i / 100.0));
    return p;
  };
  ChannelTubesOptions o;
  o.legs = block_options();
  o.legs.bend_radius_mm = 36;
  o.legs.block = {-200, -200, -50, 400, 200, 100};
  const std::vector<ChannelTubeInput> in = {
      {"1", line({0, 0, 0}, {300, 0, 0}), Vec3::UnitZ(), false},
      {"2", line({-20, -30, 0}, {-20, 30, 0}), Vec3::UnitZ(), false}};
  const auto tubes = design_channel_tubes(in, o);
  ASSERT_EQ(tubes.size(), 2u);
  const double cut = tubes[0].trimmed_inlet_mm;
  EXPECT_TRUE(cut == 15.0 || cut == 30.0 || cut == 45.0) << cut;
  EXPECT_DOUBLE_EQ(tubes[0].trimmed_outlet_mm, 0.0);
  EXPECT_NEAR(tubes[0].axis.front().x(), cut, 3.0);
  double nearest = 1e300;  // independently: the inlet leg to channel 2's axis
  for (const Vec3& p : tubes[0].route.inlet.points)
    for (const Vec3& q : in[1].axis) nearest = std::min(nearest, (p - q).norm());
  EXPECT_GE(nearest, 15.0 - 0.3);  // sampled 0.6 mm apart
  EXPECT_DOUBLE_EQ(tubes[1].trimmed_inlet_mm + tubes[1].trimmed_outlet_mm, 0.0);
  for (const auto& t : tubes) {
    EXPECT_TRUE(t.tube.pass()) << t.route.id;
    for (const auto& c : t.tube.checks)
      if (c.name == "leg_clashes") {
        EXPECT_EQ(c.value, 0.0) << t.route.id;
      }
  }
}

// A channel whose ends sit on its region's boundary (a Fermat channel) leaves through the nearest
// side face of the block, not the back.
TEST(Legs, EndsOnTheBoundaryLeaveThroughTheNearestSide) {
  std::vector<Vec3> axis;
  for (int i = 0; i <= 100; ++i)
    axis.emplace_back(150.0 - i, 15.0 * std::sin(i * M_PI / 100), 0);  // radius ≥ 67 mm
  ChannelTubesOptions o;
  o.legs = block_options();
  o.legs.bend_radius_mm = 36;
  o.legs.block = {-100, -200, -50, 200, 200, 100};
  const auto tubes = design_channel_tubes({{"f", axis, Vec3::UnitZ(), true}}, o);
  ASSERT_EQ(tubes.size(), 1u);
  // The inlet at x = 150 is 50 mm from the +x face; the outlet at x = 50 is 150 mm from −x and
  // +x, 200 from ±y: it takes the first of the nearest, whichever that is, but never the back.
  EXPECT_EQ(tubes[0].route.inlet.face, "+x");
  EXPECT_NE(tubes[0].route.outlet.face, "+z");
  EXPECT_TRUE(tubes[0].tube.pass());
}

// Where no shortening clears an end — a keep-out covers everything above the channel — the axis
// keeps its length, and the clash is reported with the zone's name.
TEST(Legs, AnEndNoShorteningClearsKeepsItsLengthAndIsReported) {
  std::vector<Vec3> axis;
  for (int i = 0; i <= 200; ++i) axis.emplace_back(i, 0, 0);
  ChannelTubesOptions o;
  o.legs = block_options();
  o.legs.bend_radius_mm = 36;
  o.legs.block = {-100, -100, -50, 300, 100, 100};
  KeepOut lid;
  lid.kind = KeepOut::Kind::kBox;
  lid.name = "keep-out 1";
  lid.lo = Vec3(-100, -100, 3);  // 3 mm above the axis: closer than OD/2 = 6 everywhere
  lid.hi = Vec3(300, 100, 100);
  o.zones = {lid};
  const auto tubes = design_channel_tubes({{"1", axis, Vec3::UnitZ(), false}}, o);
  ASSERT_EQ(tubes.size(), 1u);
  EXPECT_EQ(tubes[0].trimmed_inlet_mm, 0.0);
  EXPECT_EQ(tubes[0].trimmed_outlet_mm, 0.0);
  EXPECT_EQ(tubes[0].axis.size(), axis.size());
  bool reported = false;
  for (const auto& c : tubes[0].tube.checks)
    if (c.name == "leg_clearance" && c.to.rfind("keep-out 1", 0) == 0) reported = true;
  EXPECT_TRUE(reported);
  EXPECT_FALSE(tubes[0].tube.pass());
}

// An axis whose last few millimetres hook round far tighter than the bender (where a fairing's cut
// can leave one) is not bent there: that stretch is dropped, the leg starts behind it, and no bend
// of the tube is tighter than min_clr.
TEST(Legs, AHookedEndIsDroppedRatherThanBentTighterThanTheBender) {
  std::vector<Vec3> axis;
  for (int i = 0; i <= 200; ++i) axis.emplace_back(i, 0, 0);
  const double r = 4;  // the hook: 60° on a 4 mm radius
  for (int j = 1; j <= 8; ++j) {
    const double a = (M_PI / 3) * j / 8;
    axis.emplace_back(200 + r * std::sin(a), r * (1 - std::cos(a)), 0);
  }
  ChannelTubesOptions o;
  o.legs = block_options();
  o.legs.bend_radius_mm = 36;
  o.legs.block = {-100, -100, -50, 300, 100, 100};
  o.tube.fit.min_clr_mm = 36;
  const auto tubes = design_channel_tubes({{"1", axis, Vec3::UnitZ(), false}}, o);
  ASSERT_EQ(tubes.size(), 1u);
  const TubePath& p = tubes[0].tube.fit.path;
  for (size_t i = 1; i <= p.bends(); ++i) EXPECT_GE(p.clr[i], 36.0 - 1e-9) << "bend " << i;
  EXPECT_GT(tubes[0].trimmed_outlet_mm, 0.0);
  EXPECT_LT(tubes[0].trimmed_outlet_mm, 20.0);  // the hook and its bend, not the channel
  EXPECT_DOUBLE_EQ(tubes[0].trimmed_inlet_mm, 0.0);
  for (const auto& c : tubes[0].tube.checks) {
    if (c.name == "tube_min_clr") {
      EXPECT_TRUE(c.pass) << c.value;
    }
  }
}

// Two channels whose ends face each other 36 mm apart, 10 mm to the side: each leg, routed alone,
// keeps clear of the other's axis, but the two rise through the same place. The second channel is
// routed again with the first one's legs as obstacles, and then no two legs come closer than
// OD + gap (a pocket's pass beside the spiral round it, on the helmet's crown, is such a pair).
TEST(Legs, LegsThatClashOnlyWithEachOtherAreRoutedApart) {
  auto line = [](Vec3 a, Vec3 b) {
    std::vector<Vec3> p;
    for (int i = 0; i <= 200; ++i) p.push_back(a + (b - a) * (i / 200.0));
    return p;
  };
  ChannelTubesOptions o;
  o.legs = block_options();
  o.legs.bend_radius_mm = 36;
  o.legs.block = {-100, -100, -50, 500, 100, 100};
  const std::vector<ChannelTubeInput> in = {
      {"1", line({0, 0, 0}, {200, 0, 0}), Vec3::UnitZ(), false},
      {"2", line({436, 10, 0}, {236, 10, 0}), Vec3::UnitZ(), false}};
  const auto tubes = design_channel_tubes(in, o);
  ASSERT_EQ(tubes.size(), 2u);
  for (const auto& t : tubes)
    for (const auto& c : t.tube.checks)
      if (c.name == "leg_clashes") {
        EXPECT_EQ(c.value, 0.0) << t.route.id;
      }
  // Independently: the outlet legs, the ones that face each other, and every other pair.
  const double limit = o.clearance.tube_od_mm + o.clearance.min_tube_gap_mm;
  double nearest = 1e300;
  for (const Leg* a : {&tubes[0].route.inlet, &tubes[0].route.outlet})
    for (const Leg* b : {&tubes[1].route.inlet, &tubes[1].route.outlet})
      for (const Vec3& p : a->points)
        for (const Vec3& q : b->points) nearest = std::min(nearest, (p - q).norm());
  EXPECT_GE(nearest, limit - 0.6);  // sampled every step_mm
}
