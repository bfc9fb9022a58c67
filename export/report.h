#pragma once
/// \file report.h
/// report.json for the surface commands: inputs as run, the surface and its repairs, topology,
/// channels, checks, coverage and stage timings (contract.md, "report.json").

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "bending/legs.h"
#include "bending/tube_design.h"
#include "bending/tube_suggestion.h"
#include "core/mesh/mesh_io.h"
#include "core/mold/part_pipeline.h"
#include "core/surface/surface_pipeline.h"

namespace spiralcool {

struct SurfaceReportInputs {
  std::string command;    ///< "spiral"
  std::string surface;    ///< file path or embedded surface name
  nlohmann::json inputs;  ///< the options as run, defaults filled in
};

nlohmann::json surface_report(const SurfaceReportInputs& in, const Mesh& mesh,
                              const MeshRepairs& repairs, const SurfaceDesign& design);

/// report.json of `spiralcool run`: the job as run, the design rules with how each value was
/// obtained, the part, the offset and the mould halves, then every working surface with its own
/// surface block (as `spiral` writes it), and the channels and checks of all of them.
nlohmann::json part_report(const nlohmann::json& job, const std::string& part_source,
                           const Mesh& part, const PartDesign& design,
                           const std::vector<TubeDesign>& tubes, const TubeOptions& tube_options,
                           const std::vector<ChannelRoute>& routes,
                           const std::map<std::string, double>& extra_timing_ms);

/// The `tube_suggestion` block: the sizes tried, largest first, and the one suggested (or null).
nlohmann::json tube_suggestion_json(const TubeSuggestion& suggestion);

/// The `tube` block of a channel and its checks, as `run` and `bend` write them.
nlohmann::json tube_block(const TubeDesign& tube, const TubeOptions& options);
void append_tube_checks(nlohmann::json& checks, const TubeDesign& tube, const std::string& channel);

/// One check as report.json lists it: name, value, limit, compare, pass, and where it applies
/// (channel, at, bend, to) where it has them.
nlohmann::json check_json(const Check& check);

/// True when every check of every surface passed.
bool all_checks_pass(const PartDesign& design);

/// True when every check passed.
bool all_checks_pass(const SurfaceDesign& design);

}  // namespace spiralcool
