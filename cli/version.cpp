// `spiralcool --version`: the tool's version and those of the libraries it was built with, each
// from the library's own version header (OpenCASCADE's through step/step_api.h, which loads nothing
// for it).

#include <OpenMesh/Core/System/config.h>
#include <openvdb/version.h>
#include <tbb/version.h>
#include <toml++/toml.h>
#include <CLI/Version.hpp>
#include <Eigen/Core>

#include <nlohmann/json.hpp>
#include <string>

#include "cli/commands.h"
#include "step/step_api.h"

namespace spiralcool::cli {

namespace {
std::string dotted(int major, int minor) {
  return std::to_string(major) + "." + std::to_string(minor);
}
std::string dotted(int major, int minor, int patch) {
  return dotted(major, minor) + "." + std::to_string(patch);
}
}  // namespace

std::string version_text() {
  std::string text = std::string("spiralcool ") + SPIRALCOOL_VERSION + "\n";
  auto library = [&text](const std::string& name_and_version) {
    text += "  " + name_and_version + "\n";
  };
  library("OpenMesh " + dotted(OM_GET_VER, OM_GET_MAJ));
  library("Eigen " + dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION));
  library(std::string("OpenVDB ") + OPENVDB_LIBRARY_VERSION_STRING);
  library(std::string("TBB ") + TBB_VERSION_STRING);
  library(opencascade_version());
  library(std::string("CLI11 ") + CLI11_VERSION);
  library("nlohmann-json " + dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                                    NLOHMANN_JSON_VERSION_PATCH));
  library("toml++ " + dotted(TOML_LIB_MAJOR, TOML_LIB_MINOR, TOML_LIB_PATCH));
  return text;
}

}  // namespace spiralcool::cli
