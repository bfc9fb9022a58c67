#include "export/output_dir.h"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <optional>
#include <set>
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

bool is_empty_directory(const fs::path& dir) {
  std::error_code ec;
  return fs::is_empty(dir, ec) && !ec;
}

/// Something (a file, a folder, a link, even a dangling one) is at p.
bool occupied(const fs::path& p) {
  std::error_code ec;
  return fs::symlink_status(p, ec).type() != fs::file_type::not_found && !ec;
}

/// The files dir's manifest lists (the manifest itself among them); none when it has none.
/// \throw InputError for a manifest that is not a file or lists a path outside the directory.
std::optional<std::set<std::string>> read_manifest(const fs::path& dir, const std::string& shown) {
  const fs::path path = dir / kManifest;
  if (!occupied(path)) return std::nullopt;
  const std::string name = (fs::path(shown) / kManifest).string();
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(path, ec)))
    throw InputError(name + ": is not a file, so this is not a SpiralCool output directory");
  std::ifstream in(path);
  if (!in) throw InputError(name + ": cannot be read");
  std::set<std::string> files = {kManifest};
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const fs::path p(line);
    bool inside = p.is_relative() && !p.empty();
    for (const auto& part : p) inside = inside && part != ".." && part != "." && !part.empty();
    if (!inside)
      throw InputError(name + ": line " + std::to_string(n) + ": '" + line +
                       "' is not a file inside the directory; SpiralCool did not write this list");
    files.insert(p.generic_string());
  }
  return files;
}

/// Every file under root, as '/'-separated paths relative to it, sorted.
std::vector<std::string> files_under(const fs::path& root) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (!e.is_directory()) out.push_back(e.path().lexically_relative(root).generic_string());
  std::sort(out.begin(), out.end());
  return out;
}

void move(const fs::path& from, const fs::path& to, const std::string& shown) {
  std::error_code ec;
  fs::create_directories(to.parent_path(), ec);
  fs::rename(from, to, ec);
  if (ec)
    throw ExportError(shown + ": cannot move " + from.filename().string() + " into place (" +
                      ec.message() + ")");
}

std::string not_ours(const std::string& dir) {
  return dir + ": the directory is not empty and holds no " + std::string(kManifest) +
         ", so SpiralCool did not write it and will not replace what is in it; choose a new or "
         "empty --out";
}

}  // namespace

StagedDirectory::StagedDirectory(const fs::path& final_dir, const std::vector<fs::path>& inputs)
    : final_(final_dir) {
  for (const auto& in : inputs)
    if (!in.empty() && is_inside(in, final_dir))
      throw InputError(final_dir.string() + ": the output directory holds the input " +
                       in.string() + ", which would be replaced; choose another --out");
  const fs::path dest = absolute_clean(final_dir);
  std::error_code ec;
  if (occupied(dest)) {
    if (!fs::is_directory(dest, ec))
      throw InputError(final_dir.string() +
                       ": exists and is not a directory; --out names the output directory");
    if (!is_empty_directory(dest) && !read_manifest(dest, final_dir.string()))
      throw InputError(not_ours(final_dir.string()));
  }
  // A file where a folder of the path should be is the user's mistake, not a failure to write.
  for (fs::path p = dest.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
    if (occupied(p)) {
      if (!fs::is_directory(p, ec))
        throw InputError(final_dir.string() + ": " + p.string() +
                         " is a file, so the output directory cannot be made there");
      break;
    }
  fs::create_directories(dest.parent_path(), ec);
  staging_ = dest.parent_path() / ("." + dest.filename().string() + ".partial-" + unique_suffix());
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

fs::path StagedDirectory::file(const std::string& name) const {
  const fs::path p = staging_ / name;
  if (p.parent_path() != staging_) {
    std::error_code ec;
    fs::create_directories(p.parent_path(), ec);
    if (ec)
      throw ExportError((final_ / name).parent_path().string() + ": cannot create the folder (" +
                        ec.message() + ")");
  }
  return p;
}

void StagedDirectory::commit() {
  const std::string shown = final_.string();
  const fs::path dest = absolute_clean(final_);
  std::vector<std::string> written = files_under(staging_);
  {
    std::string list = std::string("# Written by spiralcool ") + SPIRALCOOL_VERSION +
                       ". A later spiralcool run into this directory replaces the files below,\n"
                       "# and only them; it keeps every other file. Without this list, spiralcool "
                       "refuses the directory.\n";
    for (const auto& f : written) list += f + "\n";
    write_file(staging_ / kManifest, list);
    written.push_back(kManifest);
  }
  std::error_code ec;
  if (!occupied(dest)) {
    fs::rename(staging_, dest, ec);
    if (ec) throw ExportError(shown + ": cannot move the output into place (" + ec.message() + ")");
    committed_ = true;
    return;
  }

  // An empty directory, or an earlier output (checked again: it may have changed meanwhile).
  if (!fs::is_directory(dest, ec))
    throw InputError(shown + ": exists and is not a directory; --out names the output directory");
  const std::optional<std::set<std::string>> listed = read_manifest(dest, shown);
  if (!listed && !is_empty_directory(dest)) throw InputError(not_ours(shown));
  const std::set<std::string> ours = listed ? *listed : std::set<std::string>{};
  auto is_folder = [](const fs::path& p) {
    std::error_code e;
    return fs::symlink_status(p, e).type() == fs::file_type::directory;
  };
  for (const auto& f : written) {
    if (occupied(dest / f) && (!ours.count(f) || is_folder(dest / f)))
      throw InputError((final_ / f).string() + ": exists and SpiralCool did not write it (" +
                       kManifest + " does not list it); move it away or choose another --out");
    for (fs::path p = fs::path(f).parent_path(); !p.empty(); p = p.parent_path())
      if (occupied(dest / p) && !is_folder(dest / p))
        throw InputError((final_ / p).string() + ": is in the way of " + f +
                         ", and SpiralCool did not write it; choose another --out");
  }

  // The earlier run's files aside, this run's in; on any failure, everything back.
  const fs::path aside =
      dest.parent_path() / ("." + dest.filename().string() + ".old-" + unique_suffix());
  fs::remove_all(aside, ec);
  std::vector<std::string> set_aside, moved_in;
  try {
    for (const auto& f : ours)
      if (occupied(dest / f) && !is_folder(dest / f)) {
        move(dest / f, aside / f, shown);
        set_aside.push_back(f);
      }
    for (const auto& f : written) {
      move(staging_ / f, dest / f, shown);
      moved_in.push_back(f);
    }
  } catch (const ExportError&) {
    for (const auto& f : moved_in) fs::rename(dest / f, staging_ / f, ec);
    for (const auto& f : set_aside) fs::rename(aside / f, dest / f, ec);
    fs::remove_all(aside, ec);
    throw;
  }
  committed_ = true;
  fs::remove_all(aside, ec);
  fs::remove_all(staging_, ec);
  // Folders that held only the earlier run's files.
  for (const auto& f : set_aside)
    for (fs::path p = fs::path(f).parent_path(); !p.empty(); p = p.parent_path())
      if (is_empty_directory(dest / p)) fs::remove(dest / p, ec);
}

void write_file(const fs::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) throw ExportError(path.string() + ": cannot write the file");
}

void check_output_file(const fs::path& path, const std::vector<fs::path>& inputs) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw InputError(path.string() + ": is a directory; --out names the file to write");
  for (const auto& in : inputs)
    if (!in.empty() && fs::exists(path, ec) && fs::equivalent(in, path, ec))
      throw InputError(path.string() + ": is the input file; refusing to overwrite it");
}

void write_file_atomically(const fs::path& path, const std::string& content,
                           const std::vector<fs::path>& inputs) {
  check_output_file(path, inputs);
  std::error_code ec;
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
