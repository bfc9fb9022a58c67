#include "export/report.h"

#include "core/contours.h"

namespace spiralcool {

namespace {
/// JSON numbers: finite values as they are, infinities as null (JSON has no inf).
nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}
}  // namespace

bool all_checks_pass(const SurfaceDesign& d) {
  for (const auto& c : d.checks)
    if (!c.pass) return false;
  return true;
}

nlohmann::json surface_report(const SurfaceReportInputs& in, const Mesh& mesh,
                              const MeshRepairs& repairs, const SurfaceDesign& d) {
  using nlohmann::json;
  json r;
  r["version"] = SPIRALCOOL_VERSION;
  r["command"] = in.command;
  r["inputs"] = in.inputs;
  r["surface"] = {{"source", in.surface},
                  {"vertices", mesh.n_vertices()},
                  {"faces", mesh.n_faces()},
                  {"area_mm2", num(d.area_mm2)},
                  {"boundary_loops", boundary_loop_count(mesh)},
                  {"average_edge_mm", num(average_edge_length(mesh))},
                  {"repairs",
                   {{"welded_vertices", repairs.welded_vertices},
                    {"dropped_degenerate_faces", repairs.dropped_degenerate_faces},
                    {"dropped_duplicate_faces", repairs.dropped_duplicate_faces},
                    {"flipped_faces", repairs.flipped_faces},
                    {"triangulated_polygons", repairs.triangulated_polygons},
                    {"dropped_unused_vertices", repairs.dropped_unused_vertices},
                    {"weld_tolerance_mm", num(repairs.weld_tolerance_mm)},
                    {"warnings", repairs.warnings}}}};
  r["bdm"] = {{"max_mm", num(d.bdm.max_distance)},
              {"graph_nodes", d.bdm.graph_nodes},
              {"refine", in.inputs.value("refine", 3)}};
  r["topology"] = {{"omega_mm", in.inputs.value("pitch_mm", 0.0)},
                   {"omega_simple", d.topology.simple},
                   {"levels_checked", d.topology.levels_checked}};
  if (!d.topology.simple)
    r["topology"]["first_split"] = {{"level", d.topology.first_split_level},
                                    {"bdm_mm", d.topology.first_split_value},
                                    {"loops", d.topology.loops_at_split}};
  json regions = json::array();
  if (!d.channels.empty())
    regions.push_back({{"id", 1}, {"faces", mesh.n_faces()}, {"area_mm2", num(d.area_mm2)}});
  r["regions"] = regions;
  json channels = json::array();
  double uncovered = d.channels.empty() ? d.area_mm2 : 0.0;
  for (const auto& c : d.channels) {
    channels.push_back({{"id", c.id},
                        {"region", c.region},
                        {"points", c.points.size()},
                        {"axis_length_mm", num(c.length_mm)},
                        {"turns", c.turns},
                        {"min_turn_radius_mm", num(c.min_turn_radius_mm)},
                        {"end", to_string(c.end)},
                        {"end_bdm_mm", num(c.end_value_mm)},
                        {"area_inside_last_turn_mm2", num(c.area_inside_mm2)},
                        {"spacing_within_tolerance", num(c.spacing_share)},
                        {"min_self_distance_mm", num(c.min_self_distance_mm)}});
    uncovered += c.area_inside_mm2;
  }
  r["channels"] = channels;
  r["area_left_inside_mm2"] = num(uncovered);
  json checks = json::array();
  for (const auto& c : d.checks) {
    json j = {{"name", c.name},
              {"value", num(c.value)},
              {"limit", num(c.limit)},
              {"compare", c.compare},
              {"pass", c.pass}};
    if (!c.channel.empty()) j["channel"] = c.channel;
    checks.push_back(j);
  }
  r["checks"] = checks;
  r["coverage"] = {{"surface", num(d.coverage.share())},
                   {"eligible_area_mm2", num(d.coverage.eligible_area_mm2)},
                   {"covered_area_mm2", num(d.coverage.covered_area_mm2)}};
  json timing;
  double total = 0;
  for (const auto& [stage, ms] : d.timing_ms) {
    timing[stage] = ms;
    total += ms;
  }
  timing["total"] = total;
  r["timing_ms"] = timing;
  return r;
}

}  // namespace spiralcool
