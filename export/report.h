#pragma once
/// \file report.h
/// report.json for the surface commands: inputs as run, the surface and its repairs, topology,
/// channels, checks, coverage and stage timings (contract.md, "report.json").

#include <nlohmann/json.hpp>
#include <string>

#include "core/mesh_io.h"
#include "core/surface_pipeline.h"

namespace spiralcool {

struct SurfaceReportInputs {
  std::string command;    ///< "spiral"
  std::string surface;    ///< file path or embedded surface name
  nlohmann::json inputs;  ///< the options as run, defaults filled in
};

nlohmann::json surface_report(const SurfaceReportInputs& in, const Mesh& mesh,
                              const MeshRepairs& repairs, const SurfaceDesign& design);

/// True when every check passed.
bool all_checks_pass(const SurfaceDesign& design);

}  // namespace spiralcool
