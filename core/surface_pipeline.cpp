#include "core/surface_pipeline.h"

#include <chrono>

#include "core/errors.h"

namespace spiralcool {

namespace {
class StageTimer {
 public:
  explicit StageTimer(std::map<std::string, double>& out) : out_(out) {}
  void lap(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    out_[stage] = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
  }

 private:
  std::map<std::string, double>& out_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};
}  // namespace

const char* to_string(SpiralEnd end) {
  switch (end) {
    case SpiralEnd::kNoContour:
      return "surface narrower than the margin";
    case SpiralEnd::kInnermostContour:
      return "innermost contour";
    case SpiralEnd::kMinRadius:
      return "minimum radius";
  }
  return "?";
}

SurfaceDesign design_surface(const Mesh& mesh, const SurfacePipelineOptions& o) {
  const double W = o.spiral.pitch_mm;
  if (!(W > 0)) throw InputError("--pitch: " + std::to_string(W) + " mm; the pitch must be > 0");
  SurfaceDesign d;
  StageTimer timer(d.timing_ms);
  d.area_mm2 = surface_area(mesh);

  BoundaryDistanceOptions bo;
  bo.refine = o.refine;
  d.bdm = boundary_distance(mesh, bo);
  if (!d.bdm.has_boundary)
    throw InputError("the surface is closed (no boundary loop); a working surface must be open");
  timer.lap("boundary_distance");

  d.topology = omega_simple(mesh, d.bdm.distance, W);
  timer.lap("topology");
  d.face_region.assign(mesh.n_faces(), 0);
  if (!d.topology.simple) {
    d.checks.push_back({"omega_simple", 0, 1, ">=", false, ""});
    return d;
  }

  const SpiralResult s = spiral(mesh, d.bdm.distance, o.spiral);
  timer.lap("spiral");
  if (!s.points.empty()) {
    ChannelAxis c;
    c.id = "1";
    c.region = 1;
    for (const auto& p : s.points) c.points.push_back(p.position);
    c.bdm = s.bdm;
    c.length_mm = s.length_mm;
    c.turns = s.turns();
    c.min_turn_radius_mm = s.min_turn_radius_mm;
    c.end_value_mm = s.end_value_mm;
    c.area_inside_mm2 = s.area_inside_mm2;
    c.end = s.end;
    c.drag_failures = s.drag_failures;
    const auto spacing = neighbour_spacing(c.points, c.bdm, W);
    c.spacing_share = spacing_share_within(c.points, spacing, W, o.spacing_tolerance);
    c.min_self_distance_mm = min_nonadjacent_distance(c.points);
    d.channels.push_back(std::move(c));
    std::fill(d.face_region.begin(), d.face_region.end(), 1);
  }
  CoverageOptions co;
  co.radius_mm = o.coverage_radius * W;
  co.min_boundary_mm = 0.5 * W;
  co.resolution_mm = W / 10.0;
  std::vector<std::vector<Vec3>> axes;
  for (const auto& c : d.channels) axes.push_back(c.points);
  d.coverage = coverage(mesh, d.bdm.distance, axes, co);

  auto check = [&](std::string name, double value, double limit, bool at_least,
                   std::string channel) {
    Check c{std::move(name),
            value,
            limit,
            at_least ? ">=" : "<=",
            at_least ? value >= limit : value <= limit,
            std::move(channel)};
    d.checks.push_back(std::move(c));
  };
  check("omega_simple", d.topology.simple ? 1 : 0, 1, true, "");
  for (const auto& c : d.channels) {
    check("turn_spacing", c.spacing_share, o.spacing_min_share, true, c.id);
    // A crossing shows as a zero distance between segments that share no point.
    check("self_distance_mm", c.min_self_distance_mm, 1e-3, true, c.id);
    check("drag_failures", c.drag_failures, 0, false, c.id);
  }
  check("coverage", d.coverage.share(), o.min_coverage, true, "");
  timer.lap("checks");
  return d;
}

}  // namespace spiralcool
