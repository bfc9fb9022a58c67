#include "step/tube_views.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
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

TEST(TubeViews, ChainingJoinsPiecesEndToEndWhateverTheirOrderAndDirection) {
  // A circle of radius 10 in 36 chords, shuffled, every other one reversed: one closed line.
  std::vector<Polyline2> pieces;
  for (int k = 0; k < 36; ++k) {
    const double a = 2 * M_PI * k / 36, b = 2 * M_PI * (k + 1) / 36;
    Polyline2 l = {{10 * std::cos(a), 10 * std::sin(a)}, {10 * std::cos(b), 10 * std::sin(b)}};
    if (k % 2) std::swap(l[0], l[1]);
    pieces.push_back(l);
  }
  for (int k = 0; k < 36; ++k) std::swap(pieces[k], pieces[(k * 7) % 36]);
  const std::vector<Polyline2> loop = chain_polylines(pieces, 1e-4);
  ASSERT_EQ(loop.size(), 1u);
  EXPECT_EQ(loop[0].size(), 37u);
  EXPECT_LT((loop[0].front() - loop[0].back()).norm(), 1e-9);
  EXPECT_NEAR(length(loop), length(pieces), 1e-9);

  // A T: three pieces meet at the origin, so none joins there; two more continue one arm.
  const std::vector<Polyline2> t = chain_polylines(
      {{{0, 0}, {1, 0}}, {{0, 0}, {-1, 0}}, {{0, 0}, {0, 1}}, {{0, 2}, {0, 1}}, {{0, 2}, {0, 3}}},
      1e-4);
  ASSERT_EQ(t.size(), 3u);
  std::vector<size_t> sizes;
  for (const Polyline2& l : t) sizes.push_back(l.size());
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<size_t>{2, 2, 4}));
  // Ends just outside the tolerance stay apart.
  EXPECT_EQ(chain_polylines({{{0, 0}, {1, 0}}, {{1.001, 0}, {2, 0}}}, 1e-4).size(), 2u);
}

/// A phone cover's ring tube (10 × 1, CLR 30, 90 bends, several nearly straight ones of tens of
/// metres' radius): the exact hidden-line removal's outline tracer did not end on its side view in
/// 8 minutes. Its table from `run` on the cover with the paper's 8 mm bore.
ViewedTube cover_ring() {
  const double rows[][4] = {{169.699996948, 44.3284274162, 22.7225762692, 0},
                            {124.287129286, 44.3284274162, 22.7225762692, 30},
                            {116.750647358, 44.2889029286, 22.72581173, 32.6388360588},
                            {109.337906818, 45.8400007253, 22.7291661391, 30},
                            {87.2468938246, 45.8400001526, 22.7364313999, 57386.5274462},
                            {75.5776587989, 45.8400001526, 22.7375171707, 105208.162595},
                            {-37.2240257165, 45.8400001526, 22.7375003597, 4870.87027555},
                            {-45.3631817232, 45.8532125225, 22.7375005278, 34.5773850637},
                            {-52.2225294503, 47.2833382014, 22.7375112129, 68.4698760219},
                            {-75.1506169752, 54.5467792407, 22.737652024, 98.0882374302},
                            {-88.6699812185, 57.7559559954, 22.7540348044, 31.7398578907},
                            {-99.3430793299, 53.328849425, 22.7097846612, 43.8296300553},
                            {-112.492805643, 47.0864047424, 22.6642873228, 51.6918438185},
                            {-123.342371401, 36.1325381533, 22.685141402, 68.7346590883},
                            {-131.97036208, 23.4166080646, 22.6547390023, 37.365416354},
                            {-134.73388893, 16.0218489871, 22.6053613102, 30.7812564674},
                            {-135.579595524, 10.5473771452, 22.5622568855, 34.8876251373},
                            {-135.874238715, -6.61834033887, 22.5840461446, 76.2453232936},
                            {-135.412769583, -11.7146213683, 22.6216631463, 31.1084185703},
                            {-134.060947968, -20.4212075109, 22.6625652852, 34.7751439087},
                            {-123.425085636, -36.090285259, 22.7261427408, 71.0376822014},
                            {-112.81547215, -46.9949076998, 22.7169431507, 51.8769995933},
                            {-93.1461224686, -56.6601143825, 22.7386652211, 33.292600535},
                            {-84.1673826067, -56.5210353462, 22.737379622, 32.2718495504},
                            {-82.1883968917, -56.3712087522, 22.7373702844, 33.2323266357},
                            {-80.1841582221, -56.0974667113, 22.7373846419, 30.2202645933},
                            {-78.6704133898, -55.8051261058, 22.7374049178, 30.4480554259},
                            {-76.8025753444, -55.3531794776, 22.7374303028, 53.5059676171},
                            {-74.8523902867, -54.8034059119, 22.7374545442, 43.8707622886},
                            {-48.6421226892, -46.1071663633, 22.7374995606, 34.8083637199},
                            {-41.323382626, -45.8400001526, 22.7375003829, 128.774489311},
                            {33.4667228939, -45.8400001526, 22.737500384, 12332.4167123},
                            {42.5943880046, -45.8471261677, 22.7375002688, 35.9308680965},
                            {49.5665177104, -47.194259241, 22.7375010052, 52.7755468398},
                            {72.3773312893, -55.0060085452, 22.7374461256, 193.702505413},
                            {85.2433093338, -58.9091924483, 22.7385728309, 31.2141328316},
                            {99.0802208334, -54.5653130177, 22.7512628423, 40.7753365845},
                            {114.812301504, -45.0967068823, 22.6547793923, 43.2742464746},
                            {121.764589332, -37.5781645505, 22.6915289665, 55.830020086},
                            {131.890556947, -22.8025267342, 22.5676658024, 40.6692989517},
                            {135.623893059, -8.44257392847, 23.1619544383, 35.1044050453},
                            {136.086349437, 7.98329844078, 30.3084232357, 62.9608264705},
                            {133.933036534, 19.3999465654, 37.4756131139, 31.8392347837},
                            {127.301735477, 30.3104320962, 42.2451813505, 51.6005888125},
                            {119.045987093, 40.7366219444, 43.4762370661, 34.8451505527},
                            {113.742042473, 45.8265353367, 43.4685905145, 40.5979276548},
                            {97.9905746108, 55.3869128764, 43.5103785084, 37.0376665367},
                            {84.4444967992, 58.3028270372, 43.5820955379, 31.7919859202},
                            {74.4503906497, 55.659883958, 43.5398476692, 64.9579311762},
                            {70.6300727832, 54.3767746586, 43.5202953501, 271.582419142},
                            {52.5709841051, 48.0285606501, 43.4239461482, 91.9020709106},
                            {48.6185187525, 46.9249075036, 43.4072145211, 33.1402578625},
                            {44.5818844552, 46.0638640604, 43.3941486236, 34.4567676429},
                            {40.7944146523, 45.8697850167, 43.3912035906, 34.3781061802},
                            {37.5493664499, 45.8400001527, 43.3907516419, 549.647558443},
                            {-42.5214892466, 45.8400001527, 43.3907516285, 31.2747507394},
                            {-44.5884560293, 46.016400565, 43.3934284628, 30.0824315187},
                            {-49.1659037928, 46.6356495323, 43.4028258258, 44.6077495532},
                            {-85.9470936754, 57.6000942224, 43.5743577304, 33.2073357867},
                            {-96.3451400554, 54.4942364627, 43.5148501458, 30.4958735145},
                            {-98.7283528552, 53.6238471345, 43.4969118298, 33.650998554},
                            {-112.760612229, 46.9093563687, 43.4976491682, 51.5216909213},
                            {-123.493133514, 36.0303364357, 43.4121523731, 69.8950747609},
                            {-131.038516199, 25.0001585395, 43.5308238527, 33.9569191984},
                            {-133.528299529, 20.1520514876, 43.5871622331, 30.5612579311},
                            {-135.461970154, 12.8827482403, 43.6313920573, 38.4660077149},
                            {-136.067477443, -1.92127386652, 43.6451061091, 130.652845284},
                            {-135.593084523, -9.55446356648, 43.6338393011, 44.0407304955},
                            {-134.588307092, -19.2202310211, 43.6034183083, 35.7554626072},
                            {-125.62898444, -33.4251522296, 43.3943310672, 90.1012272716},
                            {-117.340810462, -42.6112514046, 43.5882027735, 38.8541644437},
                            {-110.799182617, -47.3253313344, 43.4288805684, 67.6940498748},
                            {-96.8496011495, -55.1805896667, 43.497734909, 34.9516191331},
                            {-86.8972540552, -56.4897721425, 43.553752749, 30.4672660677},
                            {-79.1806238519, -55.8817043016, 43.5438040609, 39.3337945628},
                            {-71.315418869, -53.3771999137, 43.5051602797, 673.75287137},
                            {-53.1780994023, -47.4472310855, 43.415094365, 62.7828494054},
                            {-49.5888722637, -46.6382155156, 43.4028645105, 31.6751829947},
                            {-45.259563221, -45.8442273128, 43.3908158646, 35.9539336058},
                            {-36.3140825304, -45.8400001528, 43.3907516392, 24054.0813486},
                            {36.2019163289, -45.8400001528, 43.3907516386, 10948.6105065},
                            {44.9734437674, -45.8472460777, 43.3908616683, 34.1318715436},
                            {51.8852673064, -47.2018778752, 43.4114045548, 60.3578067548},
                            {76.8813174215, -55.4138958887, 43.5362763254, 52.1222920493},
                            {88.5858505815, -57.3092082304, 43.5687428965, 31.0496223427},
                            {97.3986108325, -54.2987965519, 43.5078421754, 32.0799343866},
                            {101.129438972, -52.7579323007, 43.4602842243, 48.3737778398},
                            {115.324941377, -44.7082641292, 43.5201646771, 50.2301309491},
                            {127.286327446, -31.3193752353, 43.4052870756, 73.9245592638},
                            {133.727884192, -20.3367366136, 43.5419764553, 35.0639335548},
                            {141.716752301, 14.0288553557, 43.6882765317, 30},
                            {141.716752301, 14.0288553557, 131.759998322, 0}};
  ViewedTube t;
  for (const auto& r : rows) {
    t.path.points.emplace_back(r[0], r[1], r[2]);
    t.path.clr.push_back(r[3]);
  }
  t.od_mm = 10;
  t.wall_mm = 1;
  return t;
}

TEST(TubeViews, ARingRoundABoxIsDrawnFromEverySide) {
  const ViewedTube ring = cover_ring();
  const ViewAxes side{{-1, 0, 0}, {0, -1, 0}};
  const ViewAxes iso{Vec3(1, -1, 1).normalized(), Vec3(1, 1, 0).normalized()};
  const std::vector<TubeViews> r = tube_views({ring}, {kFront, side, kTop, iso});
  ASSERT_TRUE(r[0].problem.empty()) << r[0].problem;
  ASSERT_EQ(r[0].views.size(), 4u);
  // Seen from the side the outline spans the centre line's y and z ranges plus the radius.
  double y0 = 1e9, y1 = -1e9, z0 = 1e9, z1 = -1e9;
  for (const Vec3& p : ring.path.points) {
    y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
    z0 = std::min(z0, p.z()), z1 = std::max(z1, p.z());
  }
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const Polyline2& l : r[0].views[1].visible)
    for (const Eigen::Vector2d& p : l) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  // The centre line's corner points bound it; the arcs cut inside the corners.
  EXPECT_LE(hi.x() - lo.x(), y1 - y0 + 10 + 0.2);
  EXPECT_LE(hi.y() - lo.y(), z1 - z0 + 10 + 0.2);
  EXPECT_GT(hi.y() - lo.y(), 100);
  for (const HiddenLineView& v : r[0].views) {
    // Chained: the dashes of a hidden line run on across the mesh's segments.
    size_t points = 0;
    for (const Polyline2& l : v.hidden) points += l.size();
    EXPECT_GT(points, 4 * v.hidden.size());
  }
  // Every view draws each side of the tube once, in sight or hidden: visible and hidden lines add
  // up to about twice the centre line's corner polyline seen in that view (arcs cut its corners,
  // end circles and end-on straights add a little).
  const Vec3 downs[3] = {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}};
  for (int k : {0, 1, 2}) {
    double seen = 0;
    for (size_t i = 1; i < ring.path.points.size(); ++i) {
      const Vec3 d = ring.path.points[i] - ring.path.points[i - 1];
      seen += (d - d.dot(downs[k]) * downs[k]).norm();
    }
    const HiddenLineView& v = r[0].views[k];
    const double drawn = length(v.visible) + length(v.hidden);
    EXPECT_GT(drawn, 1.8 * seen) << "view " << k;
    EXPECT_LT(drawn, 2.8 * seen) << "view " << k;
  }
  // The ring's two turns stack up seen from the side: much of it lies behind itself.
  EXPECT_GT(length(r[0].views[1].hidden), 200.0);
}
