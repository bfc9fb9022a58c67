#pragma once
/// \file step_api.h
/// What SpiralCool asks of OpenCASCADE, behind one door that opens at first use. The step folder is
/// built as a plugin, libspiralcool_step.so beside the spiralcool executable, and loaded (dlopen)
/// only by what reads STEP, writes STEP or draws tubes. `bdm`, `spiral` and `--version` start
/// without loading OpenCASCADE's libraries: mapping and relocating those took 80–90 ms and 50 MB
/// of every start (issue 14). No OpenCASCADE header is included here or in step_api.cpp's
/// callers; the loader links nothing of OpenCASCADE.

#include <string>
#include <vector>

#include "step/step_part.h"
#include "step/tube_step.h"
#include "step/tube_views.h"

namespace spiralcool {

/// The plugin's entry points, the functions of step_part.h, tube_step.h and tube_views.h.
struct StepApi {
  MeshReadResult (*read_step_part)(const std::string& path, const StepReadOptions& options);
  StepExportResult (*write_step_files)(const std::vector<StepTube>& tubes, const StepFiles& files,
                                       const StepExportOptions& options);
  std::vector<TubeViews> (*tube_views)(const std::vector<ViewedTube>& tubes,
                                       const std::vector<ViewAxes>& views,
                                       const HiddenLineOptions& options);
};

/// The plugin's table, loading libspiralcool_step.so on the first call: from the executable's own
/// folder, else by the dynamic loader's search path. Later calls return the same table.
/// \throw Error "libspiralcool_step.so: cannot be loaded: <dlerror>" when it is missing or broken.
const StepApi& step_api();

/// "OpenCASCADE 7.6.3", from its version header alone: the plugin is not loaded for it.
std::string opencascade_version();

}  // namespace spiralcool

/// The plugin's one exported symbol (C linkage, so that dlsym finds it by this name).
extern "C" const spiralcool::StepApi* spiralcool_step_api_v1();
