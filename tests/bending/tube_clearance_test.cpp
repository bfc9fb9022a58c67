#include "bending/tube_clearance.h"

#include <gtest/gtest.h>

#include "core/samples/shapes.h"

using namespace spiralcool;

namespace {

TubePath polyline(const std::vector<Vec3>& points, double clr) {
  TubePath p;
  p.points = points;
  p.clr.assign(points.size(), clr);
  p.clr.front() = p.clr.back() = 0;
  return p;
}

const Check* find(const std::vector<Check>& checks, const std::string& name,
                  const std::string& channel) {
  for (const Check& c : checks)
    if (c.name == name && c.channel == channel) return &c;
  return nullptr;
}

}  // namespace

TEST(TubeClearance, TwoTubesSideBySideKeepTheirGapOrSayWhereNot) {
  TubeClearanceOptions o;  // OD 12, gap 3
  for (double apart : {20.0, 14.0}) {
    const std::vector<ClearanceTube> tubes = {{"a", polyline({{0, 0, 0}, {200, 0, 0}}, 0)},
                                              {"b", polyline({{0, apart, 0}, {200, apart, 0}}, 0)}};
    const std::vector<Check> c = tube_clearances(tubes, o);
    for (const char* id : {"a", "b"}) {
      const Check* g = find(c, "tube_gap", id);
      ASSERT_NE(g, nullptr) << id;
      EXPECT_NEAR(g->value, apart - 12, 1e-9) << apart;
      EXPECT_EQ(g->pass, apart - 12 >= 3) << apart;
      EXPECT_EQ(g->to, std::string("channel ") + (id[0] == 'a' ? "b" : "a"));
      ASSERT_TRUE(g->at.has_value());
      EXPECT_NEAR(g->at->y(), id[0] == 'a' ? 0 : apart, 1e-9);
    }
  }
}

TEST(TubeClearance, ATurnThatComesBackBesideItselfIsFoundButItsOwnBendsAreNot) {
  // Out along x, round a rectangle with bends of CLR 36, and back along x 14 mm from where it
  // began: its last straight passes its first 2 mm wall to wall.
  TubeClearanceOptions o;
  const TubePath p = polyline(
      {{0, 0, 0}, {300, 0, 0}, {300, 150, 0}, {-20, 150, 0}, {-20, 14, 0}, {200, 14, 0}}, 36);
  const std::vector<Check> checks = tube_clearances({{"s", p}}, o);
  const Check* g = find(checks, "tube_gap", "s");
  ASSERT_NE(g, nullptr);
  EXPECT_NEAR(g->value, 2, 1e-6);
  EXPECT_FALSE(g->pass);
  EXPECT_EQ(g->to, "itself");
  // The same rectangle closed 30 mm away passes: the bends themselves are never counted.
  const TubePath wide = polyline(
      {{0, 0, 0}, {300, 0, 0}, {300, 150, 0}, {-20, 150, 0}, {-20, 30, 0}, {200, 30, 0}}, 36);
  const std::vector<Check> wide_checks = tube_clearances({{"s", wide}}, o);
  const Check* w = find(wide_checks, "tube_gap", "s");
  ASSERT_NE(w, nullptr);
  EXPECT_TRUE(w->pass) << w->value;
  EXPECT_NEAR(w->value, 18, 1e-6);
}

TEST(TubeClearance, EveryPinHasItsOwnCheckNamedAfterItPassingOrNot) {
  TubeClearanceOptions o;
  KeepOut far, near;
  far.name = "ejector pin 1";
  far.at = {100, 30, 10};
  far.diameter_mm = 6;
  far.clearance_mm = 3;
  near = far;
  near.name = "ejector pin 2";
  near.at = {150, 10, 10};
  o.zones = {far, near};
  const std::vector<Check> c = tube_clearances({{"a", polyline({{0, 0, 0}, {200, 0, 0}}, 0)}}, o);
  const Check* p1 = find(c, "ejector_pin_1", "a");
  const Check* p2 = find(c, "ejector_pin_2", "a");
  ASSERT_NE(p1, nullptr);
  ASSERT_NE(p2, nullptr);
  // Wall to the pin's surface: 30 − 3 − 6 = 21 and 10 − 3 − 6 = 1, against the clearance 3.
  EXPECT_NEAR(p1->value, 21, 1e-6);
  EXPECT_TRUE(p1->pass);
  EXPECT_NEAR(p2->value, 1, 1e-6);
  EXPECT_FALSE(p2->pass);
  EXPECT_EQ(p2->to, "ejector pin 2");
  EXPECT_NEAR(p2->at->x(), 150, 1.0);
}

TEST(TubeClearance, TheWallKeepsItsSteelToThePart) {
  // A tube 15 mm above a flat part: 15 − 6 = 9 mm of steel; 8 mm above: 2 mm, too little.
  const Mesh part = make_square(300.0, {3.0, 0.2, 3});
  TubeClearanceOptions o;
  o.part = &part;
  for (double z : {15.0, 8.0}) {
    const std::vector<Check> c =
        tube_clearances({{"a", polyline({{50, 150, z}, {250, 150, z}}, 0)}}, o);
    const Check* s = find(c, "tube_part_steel", "a");
    ASSERT_NE(s, nullptr);
    EXPECT_NEAR(s->value, z - 6, 1e-6);
    EXPECT_EQ(s->pass, z - 6 >= 3);
    EXPECT_EQ(s->to, "part");
  }
}

TEST(TubeClearance, ZoneNamesBecomeCheckNames) {
  EXPECT_EQ(zone_check_name("ejector pin 1"), "ejector_pin_1");
  EXPECT_EQ(zone_check_name("keep-out 2"), "keep_out_2");
}
