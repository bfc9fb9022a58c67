#include "export/bend_report.h"

#include "export/report.h"

namespace spiralcool {

nlohmann::json bend_report(const std::string& axes, const nlohmann::json& job,
                           const std::vector<BentChannel>& channels, const TubeOptions& options) {
  nlohmann::json list = nlohmann::json::array(), checks = nlohmann::json::array();
  for (const BentChannel& c : channels) {
    list.push_back({{"id", c.id},
                    {"axis_length_mm", c.tube.fit.axis_length_mm},
                    {"tube", tube_block(c.tube, options)}});
    append_tube_checks(checks, c.tube, c.id);
  }
  return {{"version", SPIRALCOOL_VERSION},
          {"command", "bend"},
          {"inputs", {{"axes", axes}, {"tube", job.at("tube")}, {"bender", job.at("bender")}}},
          {"channels", list},
          {"checks", checks}};
}

}  // namespace spiralcool
