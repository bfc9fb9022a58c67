#pragma once
/// \file output_dir.h
/// All-or-nothing output: files are written into a hidden staging folder beside the destination and
/// moved into place only when every one of them is complete, so an interrupted or failed run never
/// leaves a directory (or file) that looks finished.

#include <filesystem>
#include <string>
#include <vector>

namespace spiralcool {

/// A staging directory for `final_dir`. Write files into path(); commit() swaps it in for
/// final_dir (replacing an older result); destruction without commit() removes it.
class StagedDirectory {
 public:
  /// \throw ExportError when the staging folder cannot be created.
  /// \throw InputError when final_dir is or contains one of `inputs` (it would be replaced).
  StagedDirectory(const std::filesystem::path& final_dir,
                  const std::vector<std::filesystem::path>& inputs);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  const std::filesystem::path& path() const { return staging_; }
  std::filesystem::path file(const std::string& name) const { return staging_ / name; }
  void commit();

 private:
  std::filesystem::path final_, staging_;
  bool committed_ = false;
};

/// Writes `content` to `path` through a temporary sibling and a rename.
/// \throw InputError when path is one of `inputs`; ExportError when writing fails.
void write_file_atomically(const std::filesystem::path& path, const std::string& content,
                           const std::vector<std::filesystem::path>& inputs);

/// Writes `content` to `path` (inside a staging directory), checking the stream.
/// \throw ExportError on failure.
void write_file(const std::filesystem::path& path, const std::string& content);

}  // namespace spiralcool
