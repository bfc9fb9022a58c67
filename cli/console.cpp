#include "cli/console.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <mutex>

#include "export/tables.h"

namespace spiralcool::cli {

Console::Console(bool quiet)
    : quiet_(quiet), progress_(!quiet && ::isatty(2)), start_(std::chrono::steady_clock::now()) {}

void Console::progress(const std::string& what) const {
  if (!progress_) return;
  // Stages tell from several threads at once: one whole line each.
  static std::mutex one_line;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  char at[32];
  std::snprintf(at, sizeof at, "%5.1f s", s);
  const std::lock_guard<std::mutex> lock(one_line);
  std::cerr << "spiralcool: " << at << "  " << what << "\n" << std::flush;
}

void Console::warning(const std::string& what) const {
  if (!quiet_) std::cerr << "warning: " << what << "\n";
}

void Console::suggestion(const std::string& what) const {
  if (!quiet_) std::cerr << "suggestion: " << what << "\n";
}

void Console::failure(const std::string& what) const {
  if (!quiet_) std::cerr << "spiralcool: " << what << "\n";
}

void Console::summary(const std::string& text) const {
  if (!quiet_) std::cout << text << std::flush;
}

void Console::failed(const Check& c, const std::string& surface) const {
  if (quiet_ || c.pass) return;
  const bool at_least = c.compare == Compare::kAtLeast;
  std::cerr << "spiralcool: check " << c.name << (surface.empty() ? "" : " on " + surface)
            << (c.channel.empty() ? "" : " (channel " + c.channel + ")")
            << " failed: " << format_number(c.value) << (at_least ? " < " : " > ")
            << format_number(c.limit);
  // A clearance or fit names where and what it comes near.
  if (c.at)
    std::cerr << " at (" << format_number(c.at->x()) << ", " << format_number(c.at->y()) << ", "
              << format_number(c.at->z()) << ")";
  if (!c.to.empty()) std::cerr << " near " << c.to;
  if (c.bend > 0) std::cerr << ", bend " << c.bend;
  std::cerr << "\n";
}

void Console::failed(const TubeDesign& tube, const std::string& channel) const {
  // Once per limit: a limit the tube is held to as a whole (no place) is named once, its places
  // are in the report; a check that stands alone with its place (a clearance, a fitting, the bend
  // sequence) is named with it.
  for (Check c : tube.checks) {
    bool has_whole = false;
    for (const Check& w : tube.checks) has_whole = has_whole || (w.name == c.name && !w.at);
    if (!c.at || !has_whole) failed(c.on(channel));
  }
}

}  // namespace spiralcool::cli
