#pragma once
/// \file console.h
/// What spiralcool says on stderr besides its one `error:` line: progress (only when a person is
/// watching), warnings, and one line per failed check. `--quiet` silences all of it.

#include <chrono>
#include <functional>
#include <string>

#include "bending/tube_design.h"
#include "core/surface/surface_pipeline.h"

namespace spiralcool::cli {

class Console {
 public:
  explicit Console(bool quiet);
  /// "spiralcool:   3.2 s  what" (the time since the console was made), when stderr is a
  /// terminal and not quiet. Safe to call from several threads; never reaches a file or a pipe.
  void progress(const std::string& what) const;
  /// progress() as a callback for the stages' options (PartPipelineOptions, ChannelTubesOptions);
  /// the console must outlive it.
  std::function<void(const std::string&)> progress_sink() const {
    return [this](const std::string& what) { progress(what); };
  }
  /// "warning: what", unless quiet.
  void warning(const std::string& what) const;
  /// "suggestion: what", unless quiet: a change to the job that would meet a target.
  void suggestion(const std::string& what) const;
  /// "spiralcool: check NAME [on SURFACE] [(channel C)] failed: VALUE < LIMIT", unless quiet or
  /// the check passed. `surface` is empty for a bare surface or a tube.
  void failed(const Check& check, const std::string& surface = "") const;
  /// A design that failed as a whole (no channel at all), on stderr like a failed check.
  void failure(const std::string& what) const;
  /// `text` on stdout, unless quiet: the run's summary table.
  void summary(const std::string& text) const;
  /// The tube's failed checks, once per limit: a check at one place is in the report only.
  void failed(const TubeDesign& tube, const std::string& channel) const;

 private:
  bool quiet_, progress_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace spiralcool::cli
