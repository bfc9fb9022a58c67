#include "cli/console.h"

#include <unistd.h>

#include <iostream>

#include "export/tables.h"

namespace spiralcool::cli {

Console::Console(bool quiet) : quiet_(quiet), progress_(!quiet && ::isatty(2)) {}

void Console::progress(const std::string& what) const {
  if (progress_) std::cerr << "spiralcool: " << what << "\n";
}

void Console::warning(const std::string& what) const {
  if (!quiet_) std::cerr << "warning: " << what << "\n";
}

void Console::suggestion(const std::string& what) const {
  if (!quiet_) std::cerr << "suggestion: " << what << "\n";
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
            << format_number(c.limit) << "\n";
}

void Console::failed(const TubeDesign& tube, const std::string& channel) const {
  // Once per limit: each place that breaks one is in the report.
  for (Check c : tube.checks)
    if (!c.at) failed(c.on(channel));
}

}  // namespace spiralcool::cli
