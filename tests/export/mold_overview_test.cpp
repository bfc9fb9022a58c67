#include "export/mold_overview.h"

#include <gtest/gtest.h>

#include "core/samples/shapes.h"
#include "export/export_error.h"
#include "tests/export/occurrences.h"

using namespace spiralcool;
using spiralcool::testing::has_iso_date;
using spiralcool::testing::occurrences;

TEST(MoldOverview, ShowsTheBlockPartTubesPinsAndKeepOuts) {
  const Mesh part = make_hemisphere(100.0, {4.0, 0.3, 5});
  const Mesh surface = make_disk(90.0, {4.0, 0.3, 5});
  MoldOverview o;
  o.half = "core";
  o.part = "dome.stl";
  o.tool = "SpiralCool 9.9.9";
  o.material = "Cu-DHP R220";
  o.toward_viewer = -Vec3::UnitZ();
  o.right = Vec3::UnitX();
  o.part_mesh = &part;
  o.surfaces = {&surface};
  o.block = {-150, -150, -60, 150, 150, 120};
  o.tubes.push_back({"core-1", {{-50, 0, 0}, {0, 50, 0}, {50, 0, 0}}, 141.4, 1});
  KeepOut pin;
  pin.name = "ejector pin 1";
  pin.at = {30, 30, 0};
  pin.diameter_mm = 8;
  pin.clearance_mm = 3;
  KeepOut box;
  box.kind = KeepOut::Kind::kBox;
  box.name = "keep-out 1";
  box.lo = {-80, -80, -10};
  box.hi = {-60, -40, 10};
  o.zones = {pin, box};
  const std::string s = mold_overview_svg(o);
  // The block (300 × 300) fits the A3 sheet's 264 mm of drawing height at 1:2.
  EXPECT_NE(s.find(">1:2<"), std::string::npos);
  EXPECT_NE(s.find("class=\"bl\""), std::string::npos);
  // The hemisphere seen from below: its rim, one outline; the disk's edge.
  EXPECT_GE(occurrences(s, "class=\"po\""), 1u);
  EXPECT_GE(occurrences(s, "class=\"ws\""), 1u);
  // The tube drawn 12 mm wide at 1:2, its id at its inlet; the pin 8 mm and its clearance 14 mm
  // across; the box a rectangle 20 × 40 at 1:2.
  EXPECT_NE(s.find("stroke-width=\"6.00\""), std::string::npos);
  EXPECT_NE(s.find(">core-1<"), std::string::npos);
  EXPECT_NE(s.find("class=\"pin\""), std::string::npos);
  EXPECT_NE(s.find("r=\"2.00\""), std::string::npos);
  EXPECT_NE(s.find("r=\"3.50\""), std::string::npos);
  EXPECT_NE(s.find("width=\"10.00\" height=\"20.00\""), std::string::npos);
  EXPECT_NE(s.find("from below"), std::string::npos);
  EXPECT_NE(s.find(">141.4 mm<"), std::string::npos);
  EXPECT_FALSE(has_iso_date(s));
  EXPECT_EQ(mold_overview_svg(o), s);
}

TEST(MoldOverview, NoPartIsABug) {
  MoldOverview o;
  EXPECT_THROW(mold_overview_svg(o), ExportError);
}
