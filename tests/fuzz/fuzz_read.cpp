// libFuzzer targets for every reader SpiralCool opens on a user's behalf: one source, one target
// per format (SPIRALCOOL_FUZZ_FORMAT: obj, stl, ply, off, step, toml). Each input is written to a
// file of that extension and read as the tool reads it. The contract allows a reader one way to
// refuse a file: spiralcool::InputError with its one-line message. Anything else — a crash, a
// sanitizer report, another exception, a hang past libFuzzer's -timeout — is a finding.
//
// Built by .ci/setup fuzz with clang (-DSPIRALCOOL_FUZZ=ON); docs/robustness.md.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "core/errors.h"

#if defined(SPIRALCOOL_FUZZ_MESH)
#include "core/mesh/mesh_io.h"
#elif defined(SPIRALCOOL_FUZZ_STEP)
#include "step/step_part.h"
#elif defined(SPIRALCOOL_FUZZ_JOB)
#include "cli/job_file.h"
#endif

namespace {

/// One scratch file per process, reused for every input.
const std::string& scratch_path() {
  static const std::string path = "/tmp/spiralcool_fuzz_" + std::to_string(getpid()) + "." +
                                  std::string(SPIRALCOOL_FUZZ_FORMAT);
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = scratch_path();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  if (size) std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
#if defined(SPIRALCOOL_FUZZ_MESH)
    spiralcool::read_mesh(path);
#elif defined(SPIRALCOOL_FUZZ_STEP)
    // Below libFuzzer's -timeout (10 s): a hang is the reader's refusal, not the harness's kill.
    spiralcool::StepReadOptions o;
    o.time_limit_s = 5;
    spiralcool::read_step_part(path, o);
#elif defined(SPIRALCOOL_FUZZ_JOB)
    spiralcool::cli::read_job(path);
#endif
  } catch (const spiralcool::InputError&) {
    // The one allowed refusal.
  }
  return 0;
}
