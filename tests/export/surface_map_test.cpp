#include "export/surface_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/samples/shapes.h"
#include "export/export_error.h"

using namespace spiralcool;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// How often `what` occurs in `text`.
size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

/// The element that starts with `start` (a <g …>), up to its matching </g>; empty when absent.
std::string group(const std::string& svg, const std::string& start) {
  const size_t begin = svg.find(start);
  if (begin == std::string::npos) return {};
  int depth = 0;
  for (size_t at = begin; at < svg.size(); ++at) {
    if (svg.compare(at, 2, "<g") == 0 && (svg[at + 2] == ' ' || svg[at + 2] == '>')) ++depth;
    if (svg.compare(at, 4, "</g>") == 0 && --depth == 0) return svg.substr(begin, at + 4 - begin);
  }
  return {};
}

/// Tags balance, one root element named svg: an empty string, or what is wrong.
std::string xml_problem(const std::string& svg) {
  std::vector<std::string> open;
  int roots = 0;
  for (size_t at = svg.find('<'); at != std::string::npos; at = svg.find('<', at + 1)) {
    if (svg.compare(at, 2, "<?") == 0) {
      at = svg.find("?>", at);
      continue;
    }
    if (svg.compare(at, 4, "<!--") == 0) {
      at = svg.find("-->", at);
      continue;
    }
    const size_t end = svg.find('>', at);
    if (end == std::string::npos) return "a tag is not closed";
    const std::string tag = svg.substr(at + 1, end - at - 1);
    if (tag.find('<') != std::string::npos) return "'<' inside a tag";
    if (tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return "</" + tag.substr(1) + "> unmatched";
      open.pop_back();
    } else {
      const std::string name = tag.substr(0, tag.find_first_of(" />"));
      if (open.empty()) {
        ++roots;
        if (name != "svg") return "root element " + name;
      }
      if (tag.back() != '/') open.push_back(name);
    }
    at = end;
  }
  if (!open.empty()) return "<" + open.back() + "> not closed";
  if (roots != 1) return std::to_string(roots) + " root elements";
  return {};
}

/// The points of the polylines of one class in `svg`, in order.
std::vector<std::vector<std::pair<double, double>>> polylines(const std::string& svg,
                                                              const std::string& cls) {
  std::vector<std::vector<std::pair<double, double>>> out;
  const std::string start = "<polyline class=\"" + cls + "\" points=\"";
  for (size_t at = svg.find(start); at != std::string::npos; at = svg.find(start, at + 1)) {
    const size_t b = at + start.size(), e = svg.find('"', b);
    std::istringstream in(svg.substr(b, e - b));
    std::vector<std::pair<double, double>> line;
    double x, y;
    char comma;
    while (in >> x >> comma >> y) line.push_back({x, y});
    out.push_back(line);
  }
  return out;
}

/// The numbers of the colour bar's tick labels, top of the list first.
std::vector<double> ticks(const std::string& svg) {
  const std::string bar = group(svg, "<g id=\"colour-bar\""), start = "<text class=\"tick\"";
  std::vector<double> out;
  for (size_t at = bar.find(start); at != std::string::npos; at = bar.find(start, at + 1)) {
    const size_t b = bar.find('>', at) + 1;
    out.push_back(std::stod(bar.substr(b, bar.find('<', b) - b)));
  }
  return out;
}

/// A hemisphere of radius 40 with its exact boundary distance and two regions.
struct Dome {
  Mesh mesh = make_hemisphere(40.0, {4.0, 0.2, 3});
  std::vector<double> bdm;
  std::vector<int> region;
  Dome() {
    for (auto v : mesh.vertices()) {
      const Vec3& p = mesh.point(v);
      bdm.push_back(40.0 * (kPi / 2 - std::acos(std::clamp(p.z() / p.norm(), -1.0, 1.0))));
    }
    for (auto f : mesh.faces()) {
      Vec3 c = Vec3::Zero();
      for (auto v : mesh.fv_range(f)) c += mesh.point(v) / 3;
      region.push_back(c.x() < 0 ? 1 : c.z() > 30 ? 0 : 2);
    }
  }
  MapSurface surface() const { return {"cavity", &mesh, &bdm, &region}; }
};

/// A spiral on the sphere of radius r (just above the dome's surface), from polar angle θ0 to θ1.
MapChannel spiral(const std::string& id, double r, double theta0, double theta1, double turns) {
  MapChannel c;
  c.id = id;
  for (int i = 0; i <= 400; ++i) {
    const double t = i / 400.0, th = theta0 + (theta1 - theta0) * t, ph = 2 * kPi * turns * t;
    c.points.push_back(
        r * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
  }
  return c;
}

}  // namespace

TEST(SurfaceMap, IsOneBalancedSvgElement) {
  const Dome d;
  std::vector<MapChannel> channels = {spiral("cavity-1", 40.2, 0.3, 1.3, 3)};
  channels[0].marks.push_back({channels[0].points[100], "tube_min_clr"});
  const std::string svg = surface_map_svg(d.surface(), channels);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(svg.rfind("</svg>\n"), svg.size() - 7);
  EXPECT_NE(svg.find("<text class=\"title\""), std::string::npos);
  EXPECT_NE(svg.find(">cavity</text>"), std::string::npos);
  EXPECT_NE(svg.find(">boundary distance (mm)</text>"), std::string::npos);
  EXPECT_NE(svg.find(" mm</text></g>"), std::string::npos);  // the scale bar
  EXPECT_NE(svg.find(">top, seen from +z</text>"), std::string::npos);
  // The side view looks along the shorter of the dome's two (nearly equal) widths.
  EXPECT_TRUE(svg.find(">side, seen from +x</text>") != std::string::npos ||
              svg.find(">side, seen from \u2212y</text>") != std::string::npos);
}

TEST(SurfaceMap, EveryFaceIsOnePathInEachView) {
  const Dome d;
  MapOptions all;
  all.cull_hidden = false;
  const std::string svg = surface_map_svg(d.surface(), {}, all);
  for (const char* view : {"<g id=\"top-view\"", "<g id=\"side-view\""}) {
    const std::string faces = group(group(svg, view), "<g class=\"faces\"");
    ASSERT_FALSE(faces.empty()) << view;
    EXPECT_EQ(count(faces, "<path "), d.mesh.n_faces()) << view;
    EXPECT_EQ(count(faces, "z\"/>"), d.mesh.n_faces()) << view;  // each a closed triangle
  }
}

TEST(SurfaceMap, FacesHiddenWhollyAreLeftOut) {
  const Dome d;
  const std::string svg = surface_map_svg(d.surface(), {});
  // From above nothing of a dome is hidden; from the side its far half is.
  const std::string top = group(group(svg, "<g id=\"top-view\""), "<g class=\"faces\"");
  const std::string side = group(group(svg, "<g id=\"side-view\""), "<g class=\"faces\"");
  EXPECT_EQ(count(top, "<path "), d.mesh.n_faces());
  EXPECT_LT(count(side, "<path "), 0.7 * d.mesh.n_faces());
  EXPECT_GT(count(side, "<path "), 0.45 * d.mesh.n_faces());
}

TEST(SurfaceMap, OnePolylinePerChannelWhereNothingHidesIt) {
  const Dome d;
  const std::vector<MapChannel> channels = {spiral("cavity-1", 40.2, 0.3, 0.8, 2),
                                            spiral("cavity-2", 40.2, 1.0, 1.4, 1.5)};
  const std::string svg = surface_map_svg(d.surface(), channels);
  const std::string top = group(svg, "<g id=\"top-view\"");
  const auto lines = polylines(top, "axis");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].size(), channels[0].points.size());
  EXPECT_EQ(count(top, "<polyline "), 2u);  // nothing behind, nothing standing off
  EXPECT_EQ(count(top, "<g class=\"channel\""), 2u);
  // Each id written at its inlet, in both views.
  EXPECT_EQ(count(svg, ">cavity-1</text>"), 2u);
  EXPECT_EQ(count(svg, ">cavity-2</text>"), 2u);
}

TEST(SurfaceMap, ColourBarEndsAtTheBoundaryDistanceRange) {
  Dome d;
  for (double& b : d.bdm) b += 3.25;  // not from 0, so the lower end is not a lucky default
  double lo = 1e9, hi = -1e9;
  for (double b : d.bdm) lo = std::min(lo, b), hi = std::max(hi, b);
  const std::vector<double> t = ticks(surface_map_svg(d.surface(), {}));
  ASSERT_GE(t.size(), 3u);
  EXPECT_NEAR(t.front(), lo, 0.05);
  EXPECT_NEAR(t.back(), hi, 0.05);
  for (size_t i = 1; i < t.size(); ++i) EXPECT_LT(t[i - 1], t[i]);
}

TEST(SurfaceMap, AConstantDistanceHasOneTick) {
  Dome d;
  d.bdm.assign(d.bdm.size(), 7.0);
  const std::string svg = surface_map_svg(d.surface(), {});
  EXPECT_EQ(ticks(svg), std::vector<double>{7.0});
  EXPECT_EQ(xml_problem(svg), "");
}

TEST(SurfaceMap, OnlyStandoffAboveTheLimitIsDrawnWarm) {
  const Dome d;
  std::vector<MapChannel> channels = {spiral("cavity-1", 40.2, 0.3, 0.9, 2)};
  channels[0].standoff_mm.assign(channels[0].points.size(), 0.4);
  {
    const std::string svg = surface_map_svg(d.surface(), channels);
    EXPECT_EQ(count(svg, "<polyline class=\"standoff\""), 0u);
    EXPECT_EQ(svg.find(">standoff &gt; 0.5 mm</text>"), std::string::npos);
  }
  for (size_t i = 100; i < 150; ++i) channels[0].standoff_mm[i] = 0.8;
  const std::string svg = surface_map_svg(d.surface(), channels);
  const std::string top = group(svg, "<g id=\"top-view\"");
  const auto warm = polylines(top, "standoff");
  ASSERT_EQ(warm.size(), 1u);
  EXPECT_EQ(warm[0].size(), 52u);  // points 99 … 150: every segment touching a standoff point
  EXPECT_EQ(polylines(top, "axis").size(), 2u);  // before and after
  EXPECT_NE(svg.find(">standoff &gt; 0.5 mm</text>"), std::string::npos);
  EXPECT_NE(svg.find(".standoff{fill:none;stroke:#ff7f00"), std::string::npos);
}

TEST(SurfaceMap, SameInputsGiveTheSameBytes) {
  const Dome d;
  std::vector<MapChannel> channels = {spiral("cavity-1", 40.2, 0.3, 1.3, 3)};
  channels[0].standoff_mm.assign(channels[0].points.size(), 1.0);
  channels[0].marks.push_back({channels[0].points[7], "turn_gap_mm"});
  const std::string a = surface_map_svg(d.surface(), channels);
  const Dome again;  // a new mesh from the same generator
  EXPECT_EQ(surface_map_svg(again.surface(), channels), a);
  EXPECT_EQ(a.find("-0.0"), std::string::npos);
}

TEST(SurfaceMap, TopViewShowsPlusXRightAndPlusYUp) {
  const Mesh disk = make_disk(20.0, {2.0, 0.2, 1});
  const std::vector<double> bdm(disk.n_vertices(), 1.0);
  MapChannel c;
  c.id = "1";
  c.points = {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(10, 10, 0)};
  const std::string svg = surface_map_svg({"disk", &disk, &bdm, nullptr}, {c});
  const auto lines = polylines(group(svg, "<g id=\"top-view\""), "axis");
  ASSERT_EQ(lines.size(), 1u);
  ASSERT_EQ(lines[0].size(), 3u);
  EXPECT_GT(lines[0][1].first, lines[0][0].first + 10);  // +x to the right
  EXPECT_NEAR(lines[0][1].second, lines[0][0].second, 0.1);
  EXPECT_LT(lines[0][2].second, lines[0][1].second - 10);  // +y up (SVG's y grows downwards)
  // Both views share the scale: the line is 10 mm wide in each (along x or y).
  const double mm10 = lines[0][1].first - lines[0][0].first;
  const auto side = polylines(group(svg, "<g id=\"side-view\""), "axis");
  ASSERT_EQ(side.size(), 1u);
  double lo = 1e9, hi = -1e9;
  for (const auto& p : side[0]) lo = std::min(lo, p.first), hi = std::max(hi, p.first);
  EXPECT_NEAR(hi - lo, mm10, 0.2);
}

TEST(SurfaceMap, DrawingDownwardsIsSeenFromBelowWithoutMirroring) {
  const Mesh disk = make_disk(20.0, {2.0, 0.2, 1});
  const std::vector<double> bdm(disk.n_vertices(), 1.0);
  MapChannel c;
  c.id = "1";
  c.points = {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(10, 10, 0)};
  MapOptions o;
  o.draw = -Vec3::UnitZ();
  const std::string svg = surface_map_svg({"disk", &disk, &bdm, nullptr}, {c}, o);
  EXPECT_NE(svg.find(">top, seen from \u2212z</text>"), std::string::npos);
  const auto lines = polylines(group(svg, "<g id=\"top-view\""), "axis");
  ASSERT_EQ(lines.size(), 1u);
  // From below, +x still to the right, so +y points down: a rotation of the view from above by
  // 180° about x, not a mirror image.
  EXPECT_GT(lines[0][1].first, lines[0][0].first + 10);
  EXPECT_GT(lines[0][2].second, lines[0][1].second + 10);
}

TEST(SurfaceMap, ATiltedDrawDirectionIsNamedByItsComponents) {
  const Dome d;
  MapOptions o;
  o.draw = Vec3(1, 0, 1);  // any length
  const std::string svg = surface_map_svg(d.surface(), {spiral("1", 40.2, 0.3, 1.3, 2)}, o);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_NE(svg.find(">top, seen from (0.707, 0, 0.707)</text>"), std::string::npos);
  // Seen at 45°, the dome hides part of its own far side, but far from half of it.
  const size_t drawn =
      count(group(group(svg, "<g id=\"top-view\""), "<g class=\"faces\""), "<path ");
  EXPECT_LT(drawn, d.mesh.n_faces());
  EXPECT_GT(drawn, 0.6 * d.mesh.n_faces());
}

TEST(SurfaceMap, FacesWithoutADistanceAreGrey) {
  Dome d;
  d.bdm[0] = std::numeric_limits<double>::infinity();
  const std::string svg = surface_map_svg(d.surface(), {});
  EXPECT_GT(count(svg, "class=\"n\""), 0u);
  const std::vector<double> t = ticks(svg);  // the range is that of the finite distances
  ASSERT_FALSE(t.empty());
  EXPECT_LT(t.back(), 63.0);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
}

TEST(SurfaceMap, SideViewShowsTheHeightUpwards) {
  const Dome d;
  MapChannel c;
  c.id = "1";
  c.points = {Vec3(0, 0, 40.1), Vec3(0, -40.1, 0)};  // the pole and the equator, facing the viewer
  const std::string svg = surface_map_svg(d.surface(), {c});
  const auto lines = polylines(group(svg, "<g id=\"side-view\""), "axis");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_LT(lines[0][0].second + 40, lines[0][1].second);  // the pole above the equator
}

TEST(SurfaceMap, FarFacesArePaintedFirst) {
  // Two disks, 10 mm apart along the draw direction: from the top, every face of the lower one is
  // painted before any of the upper one (told apart by their colour classes).
  const Mesh lower = make_disk(10.0, {2.0, 0.2, 1});
  std::vector<Vec3> points;
  std::vector<Face> faces;
  for (int k = 0; k < 2; ++k) {
    const int base = static_cast<int>(points.size());
    for (auto v : lower.vertices()) points.push_back(lower.point(v) + Vec3(0, 0, 10.0 * (1 - k)));
    for (auto f : lower.faces()) {
      Face t;
      int i = 0;
      for (auto v : lower.fv_range(f)) t[i++] = base + v.idx();
      faces.push_back(t);
    }
  }
  const Mesh two = make_mesh(points, faces);  // the upper disk's vertices first
  std::vector<double> bdm(two.n_vertices(), 0.0);
  for (size_t i = 0; i < lower.n_vertices(); ++i) bdm[i] = 1.0;  // upper: the top colour
  MapOptions all;
  all.cull_hidden = false;
  const MapSurface s{"two", &two, &bdm, nullptr};
  std::string top =
      group(group(surface_map_svg(s, {}, all), "<g id=\"top-view\""), "<g class=\"faces\"");
  ASSERT_NE(top.rfind("class=\"c0\""), std::string::npos);
  ASSERT_NE(top.find("class=\"c63\""), std::string::npos);
  EXPECT_LT(top.rfind("class=\"c0\""), top.find("class=\"c63\""));
  EXPECT_EQ(count(top, "<path "), two.n_faces());
  // The upper disk hides the lower one but for a pixel round its edge: those faces are left out.
  top = group(group(surface_map_svg(s, {}), "<g id=\"top-view\""), "<g class=\"faces\"");
  EXPECT_LT(count(top, "<path "), 1.5 * lower.n_faces());
  EXPECT_GE(count(top, "<path "), lower.n_faces());
}

TEST(SurfaceMap, ChannelBehindTheSurfaceIsDashedOnlyInTheSideView) {
  const Dome d;
  const std::vector<MapChannel> ring = {spiral("1", 40.2, 1.0, 1.0, 1)};  // round at θ = 1 rad
  const std::string svg = surface_map_svg(d.surface(), ring);
  const auto top = polylines(group(svg, "<g id=\"top-view\""), "behind");
  const auto side = polylines(group(svg, "<g id=\"side-view\""), "behind");
  EXPECT_TRUE(top.empty());
  ASSERT_EQ(side.size(), 1u);
  // The far half of the ring (200 of its 400 segments), but for the stretches near the outline
  // of the dome, which are within the depth tolerance of the near side.
  EXPECT_GT(side[0].size(), 150u);
  EXPECT_LE(side[0].size(), 202u);
  EXPECT_NE(svg.find(">behind the surface</text>"), std::string::npos);
}

TEST(SurfaceMap, RegionOutlinesAreDrawnWhereRegionsMeet) {
  Dome d;
  const std::string split = surface_map_svg(d.surface(), {});
  d.region.assign(d.region.size(), 1);
  const std::string one = surface_map_svg(d.surface(), {});
  auto outline_edges = [](const std::string& svg) {  // one M per edge in the outline's path
    const std::string top = group(svg, "<g id=\"top-view\""), start = "<path class=\"outline\"";
    const size_t at = top.find(start);
    return at == std::string::npos ? 0 : count(top.substr(at, top.find("/>", at) - at), "M");
  };
  EXPECT_GT(outline_edges(split), outline_edges(one));  // the boundary alone vs. boundary + borders
  EXPECT_GT(outline_edges(one), 0u);
  // The faces of region 0 are drawn paler, and the legend says so.
  EXPECT_GT(count(split, "class=\"p"), 0u);
  EXPECT_EQ(count(one, "class=\"p"), 0u);
  EXPECT_NE(split.find(">paler: no channel</text>"), std::string::npos);
}

TEST(SurfaceMap, FailedChecksAreRedCirclesWithTheirLabel) {
  const Dome d;
  std::vector<MapChannel> channels = {spiral("core-1", 40.2, 0.3, 1.3, 3)};
  channels[0].marks = {{channels[0].points[150], "tube_min_clr"},
                       {channels[0].points[300], "leg_clearance"}};
  const std::string svg = surface_map_svg(d.surface(), channels);
  EXPECT_EQ(count(svg, "<circle class=\"mark"), 2u * 2u + 1u);  // in each view, and the legend
  EXPECT_EQ(count(svg, ">tube_min_clr</text>"), 2u);
  EXPECT_EQ(count(svg, ">leg_clearance</text>"), 2u);
  EXPECT_NE(svg.find(">failed check (2 places)</text>"), std::string::npos);
  EXPECT_EQ(
      surface_map_svg(d.surface(), {spiral("core-1", 40.2, 0.3, 1.3, 3)}).find("failed check"),
      std::string::npos);
  // Many places close together: a circle each, but labels only where they do not overlap.
  channels[0].marks.clear();
  for (int i = 100; i < 140; ++i) channels[0].marks.push_back({channels[0].points[i], "tube_tail"});
  const std::string many = surface_map_svg(d.surface(), channels);
  EXPECT_EQ(count(many, "<circle class=\"mark"), 2u * 40u + 1u);
  EXPECT_GE(count(many, ">tube_tail</text>"), 2u);
  EXPECT_LT(count(many, ">tube_tail</text>"), 20u);
  EXPECT_NE(many.find(">failed check (40 places)</text>"), std::string::npos);
}

TEST(SurfaceMap, NamesAreEscaped) {
  Dome d;
  MapSurface s = d.surface();
  s.name = "a<b & \"c\"";
  const std::string svg = surface_map_svg(s, {spiral("x<1>", 40.2, 0.3, 1.3, 1)});
  EXPECT_NE(svg.find(">a&lt;b &amp; &quot;c&quot;</text>"), std::string::npos);
  EXPECT_NE(svg.find(">x&lt;1&gt;</text>"), std::string::npos);
  EXPECT_EQ(xml_problem(svg), "");
}

TEST(SurfaceMap, FiftyThousandFacesStayAFewMegabytes) {
  const Mesh big = make_hemisphere(150.0, {2.45, 0.2, 1});
  ASSERT_GT(big.n_faces(), 45000u);
  std::vector<double> bdm;
  for (auto v : big.vertices()) bdm.push_back(big.point(v).z());
  const std::string svg = surface_map_svg({"big", &big, &bdm, nullptr}, {});
  EXPECT_LT(svg.size(), 8u << 20) << svg.size();
}

TEST(SurfaceMap, RefusesInputsThatDoNotFit) {
  Dome d;
  MapSurface s = d.surface();
  std::vector<double> short_bdm(d.bdm.begin(), d.bdm.end() - 1);
  s.bdm = &short_bdm;
  EXPECT_THROW(surface_map_svg(s, {}), ExportError);
  s = d.surface();
  std::vector<int> short_region(d.region.begin(), d.region.end() - 1);
  s.face_region = &short_region;
  EXPECT_THROW(surface_map_svg(s, {}), ExportError);
  MapChannel c = spiral("1", 40.2, 0.3, 1.3, 1);
  c.standoff_mm = {1.0, 2.0};
  EXPECT_THROW(surface_map_svg(d.surface(), {c}), ExportError);
  MapOptions o;
  o.draw = Vec3::Zero();
  EXPECT_THROW(surface_map_svg(d.surface(), {}, o), ExportError);
  s = d.surface();
  s.mesh = nullptr;
  EXPECT_THROW(surface_map_svg(s, {}), ExportError);
}
