#pragma once
/// \file tube_step.h
/// The tubes as CAD: `tubes.step` (one hollow solid per channel, swept along the exact straights
/// and arcs of its XYZR path), `bores.step` (the solid each tube takes out of the mould block),
/// `axes.step` and `axes.igs` (each channel's axis and its tube's centre line as curves, for
/// mould-flow import). AP214, millimetres, each shape named after its channel through an XCAF
/// document, and the headers' dates and names fixed so that reruns write the same bytes.
/// OpenCASCADE's headers stay in tube_step.cpp.

#include <filesystem>
#include <string>
#include <vector>

#include "bending/tube_path.h"

namespace spiralcool {

/// One channel's tube.
struct StepTube {
  std::string name;        ///< the channel id, as the shapes are named
  TubePath path;           ///< the tube's XYZR centre line, legs included (mm)
  std::vector<Vec3> axis;  ///< the channel's axis on its working surface (may be empty)
  double od_mm = 12, wall_mm = 1;
};

struct StepFiles {
  std::filesystem::path tubes, bores, axes_step, axes_iges;
};

struct StepExportOptions {
  /// Recorded in the files' headers as the originating system ("SpiralCool 0.4.0").
  std::string system = "SpiralCool";
  /// The part the tubes were made for, recorded in the headers' description.
  std::string part;
};

/// What became of one channel in one file.
struct StepShape {
  std::string name;
  bool written = false;
  std::string problem;          ///< why not (written = false): one line, naming the channel
  double centre_line_mm = 0;    ///< length of the exact centre line (straights + arcs)
  double volume_mm3 = 0;        ///< of the solid as built (0 for curves)
  double exact_volume_mm3 = 0;  ///< π(r_o² − r_i²) × centre line (tube), π r_o² × it (bore)
};

struct StepExportResult {
  std::vector<StepShape> tubes, bores;  ///< one per StepTube, in order
  /// One line each: a channel whose solid could not be built and was left out of the files.
  std::vector<std::string> warnings;
  bool tubes_written = false;  ///< tubes.step and bores.step (some solid could be built)
  bool axes_written = false;   ///< axes.step and axes.igs (some curve)
};

/// The exact centre line of `path` as consecutive pieces, for measuring: the straights' lengths
/// and the arcs' lengths in path order. A straight shorter than 1 µm (two bends back to back) has
/// no piece. \throw InputError as lra_from_path().
double exact_centre_line_length(const TubePath& path);

/// Writes the four files. A channel whose sweep OpenCASCADE rejects (or whose solid is invalid) is
/// left out of tubes.step and bores.step with a warning naming it; its curves are still written.
/// A file that would hold no shape at all is not written (tubes_written, axes_written). \throw
/// Error when a file cannot be written (naming it).
StepExportResult write_step_files(const std::vector<StepTube>& tubes, const StepFiles& files,
                                  const StepExportOptions& options = {});

/// A solid or curve read back from a STEP or IGES file: its name and measures, for the tests and
/// the independent check of what was written.
struct StepShapeRead {
  std::string name;
  int solids = 0;
  int edges = 0;
  bool valid = false;     ///< BRepCheck_Analyzer
  double volume_mm3 = 0;  ///< solids only
  double length_mm = 0;   ///< total edge length (curves)
  int wires = 0;          ///< wires after reconnecting loose edges (curves)
};

/// Reads the named top-level shapes of a file written by write_step_files (STEP by XCAF, IGES by
/// XCAF). \throw InputError when the file cannot be read.
std::vector<StepShapeRead> read_step_shapes(const std::filesystem::path& path);

/// The Boolean argument check (BOPAlgo_ArgumentAnalyzer: self-intersections, small edges) on every
/// solid of a STEP file: slow (seconds per metre of tube), for the tests and an opt-in check.
/// Returns the names of the solids that fail.
std::vector<std::string> boolean_check_step(const std::filesystem::path& path);

}  // namespace spiralcool
