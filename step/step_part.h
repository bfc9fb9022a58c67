#pragma once
/// \file step_part.h
/// STEP parts: read with OpenCASCADE, tessellated with BRepMesh into the mesh type of core, through
/// the same validation and repairs as a mesh file. OpenCASCADE's headers stay in step_part.cpp.

#include <cctype>
#include <filesystem>
#include <string>

#include "core/mesh/mesh_io.h"

namespace spiralcool {

struct StepReadOptions {
  double deflection_mm = 0.1;  ///< BRepMesh linear deflection (chord height), mm
  double angle_deg = 20.0;     ///< BRepMesh angular deflection
  /// The child process that reads the file is stopped after this long (s).
  double time_limit_s = 300.0;
};

/// True for a path ending in .step or .stp (any case). Inline: the CLI asks it of every part
/// without loading the plugin (step_api.h).
inline bool is_step_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".step" || ext == ".stp";
}

/// Reads the solids of a STEP file as one closed mesh (millimetres). The result's format is "step".
/// OpenCASCADE reads and tessellates in a child process (fork): its crash, or its running past
/// options.time_limit_s, is an InputError here like any other refusal. The numbers of the file's
/// DATA section are checked first (a NaN or an infinity hangs OpenCASCADE's transfer).
/// \throw InputError when the file cannot be read as STEP, holds no solid, tessellates to no
/// triangle, crashes or outruns the reader; the message names the file.
MeshReadResult read_step_part(const std::string& path, const StepReadOptions& options = {});

}  // namespace spiralcool
