#include "export/tube_drawing.h"

#include <gtest/gtest.h>

#include <cmath>

#include "export/export_error.h"
#include "tests/export/occurrences.h"

using namespace spiralcool;
using spiralcool::testing::has_iso_date;
using spiralcool::testing::occurrences;

namespace {

/// A tube with `bends` 90° bends in the plane z = 0, a square wave of 100 mm steps, CLR 36, and
/// its four views as the outline rectangles of its centre line's box (stand-ins for the
/// hidden-line removal's lines).
TubeDrawing square_wave(size_t bends) {
  TubeDrawing d;
  d.channel = "core-1";
  d.part = "helmet";
  d.job = "job.toml";
  d.tool = "SpiralCool 9.9.9";
  d.material = "Cu-DHP R220";
  d.process = "freeform";
  Vec3 p(0, 0, 0);
  d.path.points.push_back(p);
  d.path.clr.push_back(0);
  for (size_t i = 0; i <= bends; ++i) {
    p += i % 2 == 0 ? Vec3(100, 0, 0) : Vec3(0, i % 4 == 1 ? 100 : -100, 0);
    d.path.points.push_back(p);
    d.path.clr.push_back(i < bends ? 36 : 0);
  }
  d.lra = lra_from_path(d.path);
  for (const LraRow& r : d.lra.rows) d.machine.rows.push_back({r.bend, r.l, r.r, r.a, r.clr});
  d.machine.cut_length_mm = d.lra.cut_length_mm;
  for (const DrawingAxes& a : drawing_views()) {
    DrawingView v;
    v.axes = a;
    const Vec3 up = a.toward_viewer.cross(a.right);
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    for (const Vec3& q : d.path.points) {
      const Eigen::Vector2d x(q.dot(a.right), q.dot(up));
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    v.visible.push_back({lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}, lo});
    d.views.push_back(v);
  }
  return d;
}

}  // namespace

TEST(TubeDrawing, TheViewsAreFirstAngleFrontSideTopIsometric) {
  const std::vector<DrawingAxes> v = drawing_views();
  ASSERT_EQ(v.size(), 4u);
  // Front looks along +Y with Z up; the left side view along +X with Z up; top along −Z.
  EXPECT_EQ(v[0].toward_viewer, Vec3(0, -1, 0));
  EXPECT_EQ(v[0].toward_viewer.cross(v[0].right), Vec3(0, 0, 1));
  EXPECT_EQ(v[1].toward_viewer, Vec3(-1, 0, 0));
  EXPECT_EQ(v[1].toward_viewer.cross(v[1].right), Vec3(0, 0, 1));
  EXPECT_EQ(v[2].toward_viewer, Vec3(0, 0, 1));
  EXPECT_EQ(v[2].toward_viewer.cross(v[2].right), Vec3(0, 1, 0));
  for (const DrawingAxes& a : v) {
    EXPECT_NEAR(a.toward_viewer.norm(), 1, 1e-12);
    EXPECT_NEAR(a.right.norm(), 1, 1e-12);
    EXPECT_NEAR(a.toward_viewer.dot(a.right), 0, 1e-12);
  }
  EXPECT_GT(v[3].toward_viewer.cross(v[3].right).z(), 0);  // the isometric keeps Z up
}

TEST(TubeDrawing, SheetOneHasTheViewsDimensionsDataAndTitleBlock) {
  const TubeDrawing d = square_wave(5);
  const std::vector<std::string> sheets = tube_drawing_svg(d);
  ASSERT_EQ(sheets.size(), 2u);  // six table rows fit on one table sheet
  const std::string& s = sheets[0];
  EXPECT_EQ(
      s.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"420mm\" height=\"297mm\"", 0), 0u);
  for (const char* v : {"FRONT", "LEFT SIDE", "TOP", "ISOMETRIC"})
    EXPECT_NE(s.find(">" + std::string(v) + "<"), std::string::npos) << v;
  // Overall dimensions: the top view's box is 300 × 100 (the centre line's), the front's
  // 300 × 0 and the side's 100 × 0.
  EXPECT_NE(s.find(">300.0</text>"), std::string::npos);
  EXPECT_NE(s.find(">100.0</text>"), std::string::npos);
  // Every bend numbered on the top view: 1 … 5.
  EXPECT_EQ(occurrences(s, "class=\"bn\""), 5u);
  // Title block and data.
  for (const char* t : {">helmet<", ">core-1<", ">job.toml<", ">SpiralCool 9.9.9<", "1 / 2  A3",
                        ">freeform<", ">Cu-DHP R220<", "first angle"})
    EXPECT_NE(s.find(t), std::string::npos) << t;
  EXPECT_NE(s.find(">" + std::string("36.0 mm") + "<"), std::string::npos);  // CLR (min)
  // No date or time anywhere.
  EXPECT_FALSE(has_iso_date(s));
  // The same bytes every time.
  EXPECT_EQ(tube_drawing_svg(d), sheets);
}

TEST(TubeDrawing, TheTableSheetsHoldEveryRowOfTheLraAndMachineTables) {
  const TubeDrawing d = square_wave(200);  // 201 rows: more than one sheet holds
  const std::vector<std::string> sheets = tube_drawing_svg(d);
  ASSERT_GE(sheets.size(), 3u);
  size_t rows = 0;
  for (size_t k = 1; k < sheets.size(); ++k) {
    rows += occurrences(sheets[k], "<text class=\"tab\"") / 8;
    EXPECT_NE(sheets[k].find(std::to_string(k + 1) + " / " + std::to_string(sheets.size())),
              std::string::npos);
  }
  EXPECT_EQ(rows, d.lra.rows.size());
  // Bend 200's straight before it and its angle, as the LRA table has them.
  EXPECT_NE(sheets.back().find(">200<"), std::string::npos);
  EXPECT_NE(sheets.back().find(">90.00<"), std::string::npos);
  // With more bends than labels, every k-th is numbered on the view, and the last.
  const size_t labels = occurrences(sheets[0], "class=\"bn\"");
  EXPECT_LE(labels, 49u);
  EXPECT_GE(labels, 40u);
  EXPECT_NE(sheets[0].find(">200</text>"), std::string::npos);
}

TEST(TubeDrawing, A4IsAnOption) {
  TubeDrawingOptions o;
  o.a4 = true;
  const std::string s = tube_drawing_svg(square_wave(3), o)[0];
  EXPECT_NE(s.find("width=\"297mm\" height=\"210mm\""), std::string::npos);
  EXPECT_NE(s.find("A4 landscape"), std::string::npos);
}

TEST(TubeDrawing, ViewsOutOfOrderAreRefused) {
  TubeDrawing d = square_wave(3);
  std::swap(d.views[0], d.views[1]);
  EXPECT_THROW(tube_drawing_svg(d), ExportError);
  d.views.pop_back();
  EXPECT_THROW(tube_drawing_svg(d), ExportError);
}
