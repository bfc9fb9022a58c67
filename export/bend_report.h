#pragma once
/// \file bend_report.h
/// report.json of `spiralcool bend`: the axes file and the job's [tube] and [bender] as run, each
/// channel's tube block, and every tube check (contract.md, "report.json").

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bending/tube_design.h"

namespace spiralcool {

/// One channel of the axes file, bent.
struct BentChannel {
  std::string id;   ///< as in the axes file
  TubeDesign tube;  ///< its fit, tables and checks
};

/// \param axes the axes file as the command line names it
/// \param job the job as run (its echo): the report takes its `tube` and `bender`
nlohmann::json bend_report(const std::string& axes, const nlohmann::json& job,
                           const std::vector<BentChannel>& channels, const TubeOptions& options);

}  // namespace spiralcool
