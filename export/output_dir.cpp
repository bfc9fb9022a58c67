#include "export/output_dir.h"

#include <unistd.h>

#include <fstream>
#include <system_error>

#include "core/errors.h"
#include "export/export_error.h"

namespace fs = std::filesystem;

namespace spiralcool {

namespace {

fs::path absolute_clean(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::weakly_canonical(fs::absolute(p), ec);
  return ec ? fs::absolute(p).lexically_normal() : a;
}

bool is_inside(const fs::path& child, const fs::path& parent) {
  const fs::path c = absolute_clean(child), q = absolute_clean(parent);
  auto ci = c.begin();
  for (auto qi = q.begin(); qi != q.end(); ++qi, ++ci) {
    if (qi->empty()) continue;
    if (ci == c.end() || *ci != *qi) return false;
  }
  return true;
}

std::string unique_suffix() {
  return std::to_string(::getpid());
}

}  // namespace

StagedDirectory::StagedDirectory(const fs::path& final_dir, const std::vector<fs::path>& inputs)
    : final_(final_dir) {
  for (const auto& in : inputs)
    if (!in.empty() && is_inside(in, final_dir))
      throw InputError(final_dir.string() + ": the output directory holds the input " +
                       in.string() + ", which would be replaced; choose another --out");
  const fs::path parent = absolute_clean(final_dir).parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  staging_ = parent /
             ("." + absolute_clean(final_dir).filename().string() + ".partial-" + unique_suffix());
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec)
    throw ExportError(final_dir.string() + ": cannot create the output directory (" + ec.message() +
                      ")");
}

StagedDirectory::~StagedDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedDirectory::commit() {
  std::error_code ec;
  const fs::path dest = absolute_clean(final_);
  fs::path old;
  if (fs::exists(dest, ec)) {
    if (!fs::is_directory(dest, ec))
      throw ExportError(final_.string() + ": exists and is not a directory");
    old = dest.parent_path() / ("." + dest.filename().string() + ".old-" + unique_suffix());
    fs::remove_all(old, ec);
    fs::rename(dest, old, ec);
    if (ec)
      throw ExportError(final_.string() + ": cannot replace the old output (" + ec.message() + ")");
  }
  fs::rename(staging_, dest, ec);
  if (ec) {
    if (!old.empty()) fs::rename(old, dest, ec);
    throw ExportError(final_.string() + ": cannot move the output into place (" + ec.message() +
                      ")");
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

void write_file(const fs::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) throw ExportError(path.string() + ": cannot write the file");
}

void write_file_atomically(const fs::path& path, const std::string& content,
                           const std::vector<fs::path>& inputs) {
  std::error_code ec;
  for (const auto& in : inputs)
    if (!in.empty() && fs::exists(path, ec) && fs::equivalent(in, path, ec))
      throw InputError(path.string() + ": is the input file; refusing to overwrite it");
  const fs::path abs = absolute_clean(path);
  fs::create_directories(abs.parent_path(), ec);
  const fs::path tmp =
      abs.parent_path() / ("." + abs.filename().string() + ".partial-" + unique_suffix());
  try {
    write_file(tmp, content);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, abs, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw ExportError(path.string() + ": cannot move the file into place");
  }
}

}  // namespace spiralcool
