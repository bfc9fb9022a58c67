// The plugin's table of entry points (step_api.h): what the CLI reaches through dlopen.

#include "step/step_api.h"

extern "C" const spiralcool::StepApi* spiralcool_step_api_v1() {
  static const spiralcool::StepApi api{&spiralcool::read_step_part, &spiralcool::write_step_files,
                                       &spiralcool::tube_views};
  return &api;
}
