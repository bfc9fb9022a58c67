#include "export/report.h"

#include "core/surface/contours.h"

namespace spiralcool {

namespace {
/// JSON numbers: finite values as they are, infinities as null (JSON has no inf).
nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}
}  // namespace

nlohmann::json check_json(const Check& c) {
  nlohmann::json j = {{"name", c.name},
                      {"value", num(c.value)},
                      {"limit", num(c.limit)},
                      {"compare", to_string(c.compare)},
                      {"pass", c.pass}};
  if (!c.channel.empty()) j["channel"] = c.channel;
  if (c.at) j["at"] = {c.at->x(), c.at->y(), c.at->z()};
  if (c.bend > 0) j["bend"] = c.bend;
  if (!c.to.empty()) j["to"] = c.to;
  return j;
}

bool all_checks_pass(const SurfaceDesign& d) {
  return all_pass(d.checks);
}

nlohmann::json surface_report(const SurfaceReportInputs& in, const Mesh& mesh,
                              const MeshRepairs& repairs, const SurfaceDesign& d) {
  using nlohmann::json;
  json r;
  r["version"] = SPIRALCOOL_VERSION;
  r["command"] = in.command;
  r["inputs"] = in.inputs;
  // The contract's `design` block: on a bare surface only the pitch is known, and it was given.
  r["design"] = {{"pitch_mm", in.inputs.value("pitch_mm", 0.0)},
                 {"pitch_from", "given (--pitch)"},
                 {"margin_mm", in.inputs.value("margin_mm", 0.0)},
                 {"margin_from", in.inputs.value("margin_from", std::string())}};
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
  // The decomposition: every split made, and every region with what became of it.
  json splits = json::array();
  for (const auto& sp : d.decomposition.splits)
    splits.push_back({{"depth", sp.depth},
                      {"faces", sp.faces},
                      {"bdm_mm", num(sp.bdm_mm)},
                      {"loops", sp.loops},
                      {"regions", sp.clusters}});
  r["decomposition"] = {{"omega_mm", in.inputs.value("pitch_mm", 0.0)},
                        {"levels_from_mm", in.inputs.value("margin_mm", 0.0)},
                        {"regions", d.decomposition.regions.size()},
                        {"holes_cut", d.decomposition.holes_cut},
                        {"bound_hit", d.decomposition.bound_hit},
                        {"splits", splits}};
  json regions = json::array();
  double uncovered = 0;
  for (size_t i = 0; i < d.decomposition.regions.size(); ++i) {
    const Region& reg = d.decomposition.regions[i];
    const RegionOutcome& out = d.outcomes[i];
    json j = {{"id", reg.id},
              {"faces", reg.faces.size()},
              {"area_mm2", num(reg.area_mm2)},
              {"depth", reg.depth},
              {"split_at_bdm_mm", reg.depth > 0 ? num(reg.split_bdm_mm) : json()},
              {"split_loops", reg.depth > 0 ? json(reg.split_loops) : json()},
              {"holes_cut", reg.holes_cut},
              {"max_bdm_mm", num(reg.max_bdm_mm)},
              {"omega_simple", reg.omega_simple},
              {"rings", reg.rings},
              {"status", out.status},
              {"status_detail", out.detail.empty() ? json() : json(out.detail)},
              {"channel", out.channel.empty() ? json() : json(out.channel)},
              {"pocket_channels", out.pocket_channels},
              {"uncovered_area_mm2", num(out.uncovered_area_mm2)}};
    if (!reg.note.empty()) j["note"] = reg.note;
    regions.push_back(j);
    uncovered += out.uncovered_area_mm2;
  }
  r["regions"] = regions;
  json channels = json::array();
  for (const auto& c : d.channels) {
    channels.push_back({{"id", c.id},
                        {"half", "surface"},
                        {"region", c.region},
                        {"points", c.points.size()},
                        {"axis_length_mm", num(c.length_mm)},
                        {"turns", c.turns},
                        {"linking", c.linking},
                        {"pocket", c.pocket},
                        {"end", to_string(c.end)},
                        {"end_bdm_mm", num(c.end_value_mm)},
                        {"area_inside_last_turn_mm2", num(c.area_inside_mm2)},
                        {"spacing_within_tolerance", num(c.spacing_share)},
                        {"length_with_neighbouring_turn", num(c.neighbour_share)},
                        {"min_self_distance_mm", num(c.min_self_distance_mm)},
                        {"tightest_radius_mm", num(c.tightest_radius_mm)},
                        {"turn_separation_mm", num(c.turn_separation_mm)},
                        {"standoff",
                         {{"max_mm", num(c.max_standoff_mm)},
                          {"length_mm", num(c.standoff_length_mm)},
                          {"at",
                           {num(c.max_standoff_at.x()), num(c.max_standoff_at.y()),
                            num(c.max_standoff_at.z())}}}}});
    if (c.faired)
      channels.back()["fairing"] = {{"max_shift_mm", num(c.fairing_shift_mm)},
                                    {"dropped_at_inlet_mm", num(c.fairing_cut_inlet_mm)},
                                    {"dropped_at_outlet_mm", num(c.fairing_cut_mm)},
                                    {"at",
                                     {num(c.fairing_shift_at.x()), num(c.fairing_shift_at.y()),
                                      num(c.fairing_shift_at.z())}}};
  }
  r["channels"] = channels;
  r["area_without_channel_mm2"] = num(uncovered);
  json checks = json::array();
  for (const auto& c : d.checks) checks.push_back(check_json(c));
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

bool all_checks_pass(const PartDesign& d) {
  for (const auto& s : d.surfaces)
    if (!all_checks_pass(s.design)) return false;
  return true;
}

nlohmann::json tube_block(const TubeDesign& t, const TubeOptions& o) {
  nlohmann::json alternatives = nlohmann::json::array();
  for (const TubeAlternative& a : t.alternatives)
    alternatives.push_back({{"change", a.change},
                            {"value", num(a.value)},
                            {"text", a.text},
                            {"bends", a.bends},
                            {"max_deviation_mm", num(a.max_deviation_mm)}});
  nlohmann::json j = {{"od_mm", o.od_mm},
                      {"wall_mm", o.wall_mm},
                      {"process", to_string(t.process)},
                      {"cut_length_mm", num(t.fit.lra.cut_length_mm)},
                      {"machine_cut_length_mm", num(t.machine.cut_length_mm)},
                      {"bend_from", t.machine.from_start ? "start" : "end"},
                      {"bends", t.fit.path.bends()},
                      {"bends_per_m", num(t.fit.bends_per_m())},
                      {"min_clr_mm", num(t.fit.lra.min_clr_mm)},
                      {"min_straight_mm", num(t.fit.lra.min_straight_mm)},
                      {"max_deviation_mm", num(t.fit.max_deviation_mm)},
                      {"feasible", t.pass()}};
  if (t.process == BendProcess::kRotaryDraw) {
    j["dies_mm"] = o.rotary.dies_mm;
    j["clamp_mm"] = o.rotary.clamp_mm;
  }
  // Only for a tube that cannot be made as configured: the nearest changes that would make it.
  if (!t.pass()) j["alternatives"] = alternatives;
  return j;
}

void append_tube_checks(nlohmann::json& checks, const TubeDesign& t, const std::string& channel) {
  for (Check c : t.checks) checks.push_back(check_json(c.on(channel)));
}

nlohmann::json tube_suggestion_json(const TubeSuggestion& s) {
  using nlohmann::json;
  auto trial = [](const TubeTrial& t) {
    return json{{"od_mm", num(t.tube.od_mm)},
                {"wall_mm", num(t.tube.wall_mm)},
                {"min_clr_mm", num(t.bend_radius_mm)},
                {"pitch_mm", num(t.pitch_mm)},
                {"coverage", num(t.coverage)},
                {"worst_surface_coverage", num(t.worst_surface)},
                {"reaches", t.reaches}};
  };
  json tried = json::array();
  for (const TubeTrial& t : s.tried) tried.push_back(trial(t));
  return {{"asked_coverage", num(s.asked_coverage)},
          {"target", num(s.target)},
          {"tried", tried},
          {"suggested", s.suggested ? trial(*s.suggested) : json(nullptr)}};
}

nlohmann::json part_report(const nlohmann::json& job, const std::string& part_source,
                           const Mesh& part, const PartDesign& d,
                           const std::vector<TubeDesign>& tubes, const TubeOptions& tube_options,
                           const std::vector<ChannelRoute>& routes,
                           const std::map<std::string, double>& extra_timing_ms) {
  using nlohmann::json;
  json r;
  r["version"] = SPIRALCOOL_VERSION;
  r["command"] = "run";
  r["inputs"] = job;
  const DesignRules& dr = d.rules;
  const double margin = job["channel"]["margin"].is_number()
                            ? job["channel"]["margin"].get<double>()
                            : 0.5 * dr.pitch_mm;
  r["design"] = {
      {"bore_mm", job["channel"]["bore"]},
      {"bore_from", "given"},
      {"depth_mm", num(dr.depth_mm)},
      {"depth_from", dr.depth_from},
      {"depth_rule_mm",
       num((1.0 - job["channel"]["depth_reduction"].get<double>()) * dr.diffusion_depth_mm)},
      {"diffusion_depth_mm", num(dr.diffusion_depth_mm)},
      {"pitch_mm", num(dr.pitch_mm)},
      {"pitch_from", dr.pitch_from},
      {"pitch_delta_t_bound_mm", num(dr.pitch_delta_t_mm)},
      {"pitch_cap_mm", num(dr.pitch_cap_mm)},
      {"delta_t_c", num(dr.delta_t)},
      {"delta_t_from", "Eq. 1 with Eq. 2 at depth_mm and pitch_mm, equal ejection temperatures"},
      {"l_a_mm", num(dr.l_a_mm)},
      {"l_b_mm", num(dr.l_b_mm)},
      {"margin_mm", num(margin)},
      {"margin_from", job["channel"]["margin"].is_number() ? "given" : "default: pitch / 2"},
      {"max_standoff_mm", num(d.max_standoff_mm)},
      {"max_standoff_from",
       job["channel"]["max_standoff"].is_number() ? "given" : "default: bend radius / 2"}};
  r["part"] = {{"source", part_source},
               {"vertices", part.n_vertices()},
               {"faces", part.n_faces()},
               {"closed", d.part_closed},
               {"area_mm2", num(d.part_area_mm2)},
               {"bounding_box_diagonal_mm", num(bounding_box_diagonal(part))}};
  r["offset"] = {{"distance_mm", num(dr.depth_mm)},
                 {"field", d.part_closed ? "signed" : "unsigned"},
                 {"faces", d.offset_faces},
                 {"active_voxels", d.offset_voxels}};
  const auto& h = d.halves;
  r["mold_halves"] = {{"parting_height_mm", num(h.parting_height_mm)},
                      {"cavity_area_mm2", num(h.cavity.area_mm2)},
                      {"core_area_mm2", num(h.core.area_mm2)},
                      {"undercut_faces", h.undercut_faces},
                      {"undercut_area_mm2", num(h.undercut_area_mm2)},
                      {"trimmed_area_mm2", num(h.trimmed_area_mm2)},
                      {"dropped_pieces", h.dropped_pieces},
                      {"dropped_piece_area_mm2", num(h.dropped_piece_area_mm2)},
                      {"narrow_pieces", d.narrow_pieces},
                      {"narrow_piece_area_mm2", num(d.narrow_piece_area_mm2)},
                      {"block", d.block},
                      {"keep_out_faces", d.keep_out_faces},
                      {"keep_out_area_mm2", num(d.keep_out_area_mm2)},
                      {"widened_holes", d.widened_holes},
                      {"widened_hole_area_mm2", num(d.widened_hole_area_mm2)},
                      {"crease_cut_mm", num(d.crease_cut_mm)}};
  json surfaces = json::array(), channels = json::array(), checks = json::array();
  json coverage = json::object();
  std::map<std::string, double> timing;
  for (const auto& s : d.surfaces) {
    SurfaceReportInputs in;
    in.command = "run";
    in.surface = s.name;
    in.inputs = {{"pitch_mm", dr.pitch_mm}, {"margin_mm", margin}, {"refine", 3}};
    json block = surface_report(in, s.mesh, MeshRepairs(), s.design);
    block.erase("version");
    block.erase("command");
    block.erase("inputs");
    block.erase("design");
    block["name"] = s.name;
    block["half"] = s.half;
    for (auto& c : block["channels"]) {
      c["half"] = s.half;
      c["surface"] = s.name;
      channels.push_back(c);
    }
    for (auto& c : block["checks"]) {
      c["surface"] = s.name;
      checks.push_back(c);
    }
    coverage[s.name] = block["coverage"]["surface"];
    for (const auto& [stage, ms] : s.design.timing_ms) timing["surface_" + stage] += ms;
    block.erase("timing_ms");
    surfaces.push_back(block);
  }
  for (size_t i = 0; i < channels.size() && i < tubes.size(); ++i) {
    channels[i]["tube"] = tube_block(tubes[i], tube_options);
    if (i < routes.size()) {
      auto leg = [](const Leg& l) {
        return json{{"exit", {num(l.exit.x()), num(l.exit.y()), num(l.exit.z())}},
                    {"face", l.face},
                    {"turn_deg", num(l.turn_deg)},
                    {"length_mm", num(l.length_mm)},
                    {"in_block", l.in_block},
                    {"square", l.square}};
      };
      channels[i]["legs"] = {{"inlet", leg(routes[i].inlet)}, {"outlet", leg(routes[i].outlet)}};
      channels[i]["legs"]["inlet"]["axis_dropped_mm"] = num(routes[i].trimmed_inlet_mm);
      channels[i]["legs"]["outlet"]["axis_dropped_mm"] = num(routes[i].trimmed_outlet_mm);
    }
    append_tube_checks(checks, tubes[i], channels[i]["id"].get<std::string>());
  }
  r["surfaces"] = surfaces;
  r["channels"] = channels;
  r["checks"] = checks;
  r["coverage"] = coverage;
  json t;
  double total = 0;
  for (const auto* m : {&d.timing_ms, &extra_timing_ms})
    for (const auto& [stage, ms] : *m) {
      t[stage] = ms;
      total += ms;
    }
  // surface_*: the split of "surfaces" by stage, already in the total.
  for (const auto& [stage, ms] : timing) t[stage] = ms;
  t["total"] = total;
  r["timing_ms"] = t;
  return r;
}

}  // namespace spiralcool
