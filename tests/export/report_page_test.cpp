#include "export/report_page.h"

#include <gtest/gtest.h>

using namespace spiralcool;
using nlohmann::json;

namespace {

json small_report() {
  return json{
      {"version", "9.9.9"},
      {"part", {{"source", "box<1>.stl"}, {"faces", 1200}, {"bounding_box_diagonal_mm", 250.0}}},
      {"design", {{"depth_mm", 12.7}, {"pitch_mm", 20.0}, {"bore_mm", 10.0}}},
      {"inputs", {{"tube", {{"od", 12.0}, {"wall", 1.0}, {"material", "Cu-DHP R220"}}}}},
      {"surfaces",
       json::array(
           {{{"name", "cavity"},
             {"half", "cavity"},
             {"coverage",
              {{"covered_area_mm2", 900.0}, {"eligible_area_mm2", 1000.0}, {"surface", 0.9}}}}})},
      {"channels", json::array({{{"id", "cavity-1"},
                                 {"half", "cavity"},
                                 {"axis_length_mm", 1234.5},
                                 {"turns", 4},
                                 {"tube", {{"bends", 40}, {"cut_length_mm", 1300.25}}},
                                 {"flow", {{"reynolds", 14263.4}, {"pressure_drop_kpa", 3.64}}}}})},
      {"checks", json::array({{{"name", "coverage"},
                               {"surface", "cavity"},
                               {"value", 0.9},
                               {"limit", 0.9},
                               {"compare", ">="},
                               {"pass", true}},
                              {{"name", "leg_clearance"},
                               {"channel", "cavity-1"},
                               {"at", {1.0, 2.0, 3.0}},
                               {"to", "part"},
                               {"value", 0.5},
                               {"limit", 3.0},
                               {"compare", ">="},
                               {"pass", false}}})}};
}

}  // namespace

TEST(ReportPage, Base64IsRfc4648) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
}

TEST(ReportPage, SaysWhatFailedFirstAndInlinesThePictures) {
  const std::string map = "<svg xmlns=\"http://www.w3.org/2000/svg\"><rect/></svg>";
  const std::vector<PageFile> files = {{"axes.csv", ""},
                                       {"drawings/cavity-1-2.svg", "<svg>table</svg>"},
                                       {"drawings/cavity-1.svg", "<svg>views</svg>"},
                                       {"maps/cavity.svg", map}};
  const std::string h = report_html(small_report(), files);
  EXPECT_EQ(h.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(h.find("1 of 2 checks failed"), std::string::npos);
  // The failed check first, with its place.
  const size_t fail = h.find("leg_clearance"), pass = h.find("<td class=\"l\">coverage");
  ASSERT_NE(fail, std::string::npos);
  ASSERT_NE(pass, std::string::npos);
  EXPECT_LT(fail, pass);
  EXPECT_NE(h.find("cavity-1 at (1.0, 2.0, 3.0) to part"), std::string::npos);
  // Escaped text; the channel's figures.
  EXPECT_NE(h.find("box&lt;1&gt;.stl"), std::string::npos);
  EXPECT_NE(h.find("1300.2 mm"), std::string::npos);
  EXPECT_NE(h.find("90.0 %"), std::string::npos);
  EXPECT_NE(h.find("<td>14263</td><td>3.6 kPa</td>"), std::string::npos);
  // The map and sheet 1 of the drawing inline; the table sheet only linked.
  EXPECT_NE(h.find("data:image/svg+xml;base64," + base64(map)), std::string::npos);
  EXPECT_NE(h.find(base64("<svg>views</svg>")), std::string::npos);
  EXPECT_EQ(h.find(base64("<svg>table</svg>")), std::string::npos);
  EXPECT_NE(h.find("href=\"drawings/cavity-1-2.svg\""), std::string::npos);
  EXPECT_NE(h.find("href=\"axes.csv\""), std::string::npos);
  // Self-contained: no script, nothing fetched.
  EXPECT_EQ(h.find("<script"), std::string::npos);
  EXPECT_EQ(h.find("src=\"http"), std::string::npos);
  EXPECT_EQ(h.find("href=\"http"), std::string::npos);
  EXPECT_EQ(report_html(small_report(), files), h);
}

TEST(ReportPage, EveryCheckPassingSaysSo) {
  json r = small_report();
  r["checks"].erase(1);
  EXPECT_NE(report_html(r, {}).find("Every check passed"), std::string::npos);
}
