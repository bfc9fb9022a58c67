#pragma once
/// \file output_dir.h
/// All-or-nothing output that never deletes what SpiralCool did not write. Files are written into
/// a hidden staging folder beside the destination and moved into place only when every one of
/// them is complete, so an interrupted or failed run never leaves a directory (or file) that looks
/// finished. Every output directory holds a manifest (kManifest) listing the files SpiralCool
/// wrote there; a later run into it replaces those files, and only those, and keeps every other
/// file. A non-empty directory without a manifest is not SpiralCool's and is refused.

#include <filesystem>
#include <string>
#include <vector>

namespace spiralcool {

/// The manifest's name: one file per output directory, '#' comment lines, then the path of each
/// file SpiralCool wrote there (relative, '/'-separated), one per line.
inline constexpr const char* kManifest = ".spiralcool-manifest";

/// A staging directory for `final_dir`. Write files into path(); commit() moves them into
/// final_dir; destruction without commit() removes them.
class StagedDirectory {
 public:
  /// Checks final_dir before any work is done.
  /// \throw InputError when final_dir is or contains one of `inputs`, exists but is not a
  /// directory (or lies under a file), or is a non-empty directory without a manifest (or with one
  /// that lists a path outside it).
  /// \throw ExportError when the staging folder cannot be created.
  StagedDirectory(const std::filesystem::path& final_dir,
                  const std::vector<std::filesystem::path>& inputs);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  const std::filesystem::path& path() const { return staging_; }
  /// Where to write `name` ('/'-separated, relative: "axes.csv", "maps/cavity.svg"); the folder
  /// it names inside the staging folder is made here. \throw ExportError when it cannot be.
  std::filesystem::path file(const std::string& name) const;

  /// Moves every file written, and the manifest listing them, into final_dir: a new (or empty)
  /// directory, or an earlier output, whose listed files are replaced (those this run did not
  /// write are removed) while every other file stays. On failure the earlier files are put back.
  /// \throw InputError when final_dir holds a file of the same name that SpiralCool did not write
  /// (or no longer qualifies as above); ExportError when a file cannot be moved.
  void commit();

 private:
  std::filesystem::path final_, staging_;
  bool committed_ = false;
};

/// Refuses an output file that is a directory or one of `inputs`, before any work is done.
/// \throw InputError naming the path.
void check_output_file(const std::filesystem::path& path,
                       const std::vector<std::filesystem::path>& inputs);

/// Writes `content` to `path` through a temporary sibling and a rename.
/// \throw InputError as check_output_file(); ExportError when writing fails.
void write_file_atomically(const std::filesystem::path& path, const std::string& content,
                           const std::vector<std::filesystem::path>& inputs);

/// Writes `content` to `path` (inside a staging directory), checking the stream.
/// \throw ExportError on failure.
void write_file(const std::filesystem::path& path, const std::string& content);

}  // namespace spiralcool
