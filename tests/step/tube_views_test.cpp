#include "step/tube_views.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>

using namespace spiralcool;

namespace {

const ViewAxes kTop{{0, 0, 1}, {1, 0, 0}};
const ViewAxes kFront{{0, -1, 0}, {1, 0, 0}};

double length(const std::vector<Polyline2>& lines) {
  double l = 0;
  for (const Polyline2& p : lines)
    for (size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

/// A U: out along +X, round a 180° turn of two 90° bends (CLR 36), back along −X, its far leg 8 mm
/// higher so that seen from the front it lies two thirds behind the near one.
ViewedTube u_tube() {
  ViewedTube t;
  t.path.points = {{0, 0, 0}, {150, 0, 0}, {150, 100, 8}, {0, 100, 8}};
  t.path.clr = {0, 36, 36, 0};
  t.od_mm = 12;
  t.wall_mm = 1;
  return t;
}

}  // namespace

TEST(TubeViews, AStraightTubeSeenFromAboveIsItsOutlineAndEnds) {
  ViewedTube t;
  t.path.points = {{0, 0, 0}, {200, 0, 0}};
  t.path.clr = {0, 0};
  const std::vector<TubeViews> r = tube_views({t}, {kTop});
  ASSERT_EQ(r.size(), 1u);
  ASSERT_TRUE(r[0].problem.empty()) << r[0].problem;
  const HiddenLineView& v = r[0].views[0];
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const Polyline2& l : v.visible)
    for (const Eigen::Vector2d& p : l) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  // The outline is the two lines y = ±r along the tube, the ends the circles seen edge on.
  EXPECT_NEAR(lo.x(), 0, 1e-6);
  EXPECT_NEAR(hi.x(), 200, 1e-6);
  EXPECT_NEAR(lo.y(), -6, 1e-6);
  EXPECT_NEAR(hi.y(), 6, 1e-6);
  EXPECT_GE(length(v.visible), 2 * 200 - 1e-6);
  // No seam drawn along it: its seam is marked as smooth as the faces round it.
  EXPECT_LT(length(v.smooth), 1e-6);
}

TEST(TubeViews, ALegBehindTheOtherIsDrawnHiddenWhereItIsBehind) {
  const std::vector<TubeViews> r = tube_views({u_tube()}, {kFront, kTop});
  ASSERT_TRUE(r[0].problem.empty()) << r[0].problem;
  // From the front the far leg's lower outline (z = 2) runs inside the near leg's (|z| ≤ 6) over
  // the straight's 114 mm: hidden. From above nothing of the tube lies behind the tube.
  EXPECT_GT(length(r[0].views[0].hidden), 100.0);
  EXPECT_LT(length(r[0].views[1].hidden), 0.25 * length(r[0].views[0].hidden));
  // The tangent lines: where each of the two bends begins and ends, seen from above.
  EXPECT_GT(length(r[0].views[1].smooth), 3 * 12.0);
}

TEST(TubeViews, TheLinesDoNotDependOnTheThreadCount) {
  const std::vector<ViewedTube> tubes = {u_tube(), u_tube()};
  const std::vector<TubeViews> many = tube_views(tubes, {kFront, kTop});
  std::vector<TubeViews> one;
  tbb::task_arena(1).execute([&] { one = tube_views(tubes, {kFront, kTop}); });
  for (size_t i = 0; i < tubes.size(); ++i)
    for (size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(one[i].views[k].visible, many[i].views[k].visible);
      EXPECT_EQ(one[i].views[k].hidden, many[i].views[k].hidden);
      EXPECT_EQ(one[i].views[k].smooth, many[i].views[k].smooth);
    }
}

TEST(TubeViews, ATubeThatCannotBeMadeSaysWhyAndTheOthersAreDrawn) {
  ViewedTube bad = u_tube();
  bad.path.clr[1] = 5;  // inside the tube's outer radius
  const std::vector<TubeViews> r = tube_views({bad, u_tube()}, {kTop});
  EXPECT_NE(r[0].problem.find("bend 1"), std::string::npos) << r[0].problem;
  EXPECT_TRUE(r[0].views.empty());
  EXPECT_TRUE(r[1].problem.empty());
  EXPECT_EQ(r[1].views.size(), 1u);
}
