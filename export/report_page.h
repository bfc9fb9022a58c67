#pragma once
/// \file report_page.h
/// report.html: the one page a mould designer opens first. It is self-contained: no network, no
/// script, its pictures inlined as data URIs. It holds:
/// - a summary of the part and the job, and whether every check passed;
/// - the design rules;
/// - the coverage per working surface;
/// - a table per channel;
/// - every check with its place;
/// - the maps and drawings inline;
/// - links to every file written.
/// It is made from the report (the same JSON as report.json), so the two never disagree. No date
/// or time: reruns give the same bytes.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace spiralcool {

/// A file the run wrote, for the page's links; `svg` holds the text of a picture to inline
/// (maps/*.svg, drawings/*.svg), else it is empty.
struct PageFile {
  std::string name;  ///< relative, '/'-separated
  std::string svg;
};

/// The page's HTML text. `report` is what report.json holds for `run`.
std::string report_html(const nlohmann::json& report, const std::vector<PageFile>& files);

/// RFC 4648 base64 (for the data URIs).
std::string base64(const std::string& bytes);

}  // namespace spiralcool
