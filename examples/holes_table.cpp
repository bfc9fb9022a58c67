// Prints, for the holed and far-from-round surfaces of the holes issue (annulus, plate with three
// holes, L, three lobes; W = 20, no bend radius), each channel's spacing share within
// W ± 10 %, its smallest turn separation in pitches, the surface's coverage, the channel count and
// the run time; with a directory argument it also writes a top view of each layout as SVG
// (outline, region borders, axes, inlets green, outlets red): the table in docs/holes.md.
//   Run: build/examples/holes_table [SVG_DIR]

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/samples/shapes.h"
#include "core/surface/surface_pipeline.h"

namespace {

using namespace spiralcool;

/// Top view (x right, y up) of the surface's boundary, the borders between regions, and the axes.
void write_svg(const std::string& path, const Mesh& mesh, const SurfaceDesign& d) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (auto v : mesh.vertices()) {
    const Vec3& p = mesh.point(v);
    x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
  }
  const double pad = 5;
  std::ofstream out(path);
  out << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='" << x0 - pad << " " << -y1 - pad << " "
      << x1 - x0 + 2 * pad << " " << y1 - y0 + 2 * pad << "'>\n<rect x='" << x0 - pad << "' y='"
      << -y1 - pad << "' width='" << x1 - x0 + 2 * pad << "' height='" << y1 - y0 + 2 * pad
      << "' fill='white'/>\n";
  auto line = [&](const Vec3& a, const Vec3& b, const char* colour, double width) {
    out << "<line x1='" << a.x() << "' y1='" << -a.y() << "' x2='" << b.x() << "' y2='" << -b.y()
        << "' stroke='" << colour << "' stroke-width='" << width << "'/>\n";
  };
  for (auto e : mesh.edges()) {
    const auto h = mesh.halfedge_handle(e, 0);
    const auto f = mesh.face_handle(h), g = mesh.face_handle(mesh.opposite_halfedge_handle(h));
    const Vec3 a = mesh.point(mesh.from_vertex_handle(h)), b = mesh.point(mesh.to_vertex_handle(h));
    if (!f.is_valid() || !g.is_valid())
      line(a, b, "black", 0.8);
    else if (d.decomposition.face_region[f.idx()] != d.decomposition.face_region[g.idx()])
      line(a, b, "#999", 0.5);
  }
  for (const auto& r : d.decomposition.regions)
    for (int e : r.cut_edges) {
      const auto h = mesh.halfedge_handle(mesh.edge_handle(e), 0);
      line(mesh.point(mesh.from_vertex_handle(h)), mesh.point(mesh.to_vertex_handle(h)), "orange",
           0.6);
    }
  const char* colours[] = {"#1f5fbf", "#bf1f5f", "#2f8f2f", "#8f5f1f", "#5f1fbf", "#1f8f8f"};
  for (size_t k = 0; k < d.channels.size(); ++k) {
    const auto& pts = d.channels[k].points;
    out << "<polyline fill='none' stroke='" << colours[k % 6] << "' stroke-width='0.7' points='";
    for (const Vec3& p : pts) out << p.x() << "," << -p.y() << " ";
    out << "'/>\n";
    if (pts.empty()) continue;
    out << "<circle cx='" << pts.front().x() << "' cy='" << -pts.front().y()
        << "' r='2' fill='green'/>\n<circle cx='" << pts.back().x() << "' cy='" << -pts.back().y()
        << "' r='2' fill='red'/>\n";
  }
  out << "</svg>\n";
}

}  // namespace

int main(int argc, char** argv) {
  const std::string svg_dir = argc > 1 ? argv[1] : "";
  struct Case {
    const char* name;
    Mesh mesh;
  };
  const Case cases[] = {
      {"annulus", make_annulus(100.0, 40.0, {2.5, 0.2, 11})},
      {"plate",
       make_plate_with_holes(200.0, {{60, 60, 20}, {145, 55, 15}, {100, 135, 25}}, {2.5, 0.2, 13})},
      {"L", make_l_shape(200.0, {2.5, 0.25, 9})},
      {"lobes", make_trefoil(100.0, 0.5, {2.5, 0.2, 7})},
      // Not a target: holes 1.75·W from the edges leave gaps that hold no whole number of lanes.
      {"plate-near-edges",
       make_plate_with_holes(200.0, {{55, 55, 20}, {145, 70, 15}, {90, 145, 25}}, {2.5, 0.2, 13})},
  };
  const double W = 20.0;
  std::printf(
      "surface,regions,channels,per channel: linking / turns / spacing %% / separation W,"
      "coverage %%,ms\n");
  for (const Case& c : cases) {
    SurfacePipelineOptions o;
    o.spiral.pitch_mm = W;
    const auto t0 = std::chrono::steady_clock::now();
    const SurfaceDesign d = design_surface(c.mesh, o);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::string channels;
    for (const auto& ch : d.channels) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s%s / %d / %.1f / %.2f", channels.empty() ? "" : "; ",
                    ch.linking.c_str(), ch.turns, 100 * ch.spacing_share,
                    ch.turn_separation_mm / W);
      channels += buf;
    }
    std::printf("%s,%zu,%zu,%s,%.1f,%.0f\n", c.name, d.decomposition.regions.size(),
                d.channels.size(), channels.c_str(), 100 * d.coverage.share(), ms);
    if (!svg_dir.empty()) write_svg(svg_dir + "/" + c.name + ".svg", c.mesh, d);
  }
}
