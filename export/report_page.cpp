#include "export/report_page.h"

#include "export/svg_text.h"

#include <algorithm>
#include <utility>

namespace spiralcool {

namespace {

using nlohmann::json;

std::string esc(const std::string& s) {
  return xml_escape(s);
}

/// A JSON number with `d` decimals, "–" when absent.
std::string num(const json& j, const char* key, int d) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return "–";
  return fixed(j[key].get<double>(), d);
}

std::string str(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key)) return "";
  if (j[key].is_string()) return j[key].get<std::string>();
  return j[key].dump();
}

std::string percent(double v) {
  return fixed(100.0 * v, 1) + " %";
}

const char* kStyle =
    "body{font-family:'DejaVu Sans',Arial,sans-serif;margin:24px auto;max-width:1180px;"
    "color:#111;line-height:1.4}\n"
    "h1{font-size:24px;margin:0 0 4px}h2{font-size:19px;margin:28px 0 8px;border-bottom:"
    "2px solid #c8753a;padding-bottom:3px}h3{font-size:15px;margin:16px 0 6px}\n"
    "table{border-collapse:collapse;margin:6px 0 12px;font-size:13px}\n"
    "th,td{border:1px solid #bbb;padding:3px 8px;text-align:right}th{background:#f3ede8}\n"
    "td.l,th.l{text-align:left}\n"
    ".pass{color:#176317;font-weight:bold}.fail{color:#b00000;font-weight:bold}\n"
    ".verdict{font-size:17px;padding:8px 12px;border-radius:4px;display:inline-block;"
    "margin:8px 0}\n"
    ".ok{background:#e3f3e3}.bad{background:#f8e0e0}\n"
    "figure{margin:10px 0 18px}figcaption{font-size:13px;color:#444}\n"
    "img{max-width:100%;border:1px solid #ccc}\n"
    ".grid{display:flex;flex-wrap:wrap;gap:12px}.grid figure{flex:1 1 540px}\n"
    "code{font-size:12px}\n";

/// Where a check concerns: its channel or surface, and its place.
std::string check_place(const json& c) {
  std::string s = str(c, "channel");
  if (s.empty()) s = str(c, "surface");
  if (c.contains("bend") && c["bend"].is_number() && c["bend"].get<int>() > 0)
    s += ", bend " + std::to_string(c["bend"].get<int>());
  if (c.contains("at") && c["at"].is_array() && c["at"].size() == 3 && c["at"][0].is_number() &&
      c["at"][1].is_number() && c["at"][2].is_number())
    s += " at (" + fixed(c["at"][0].get<double>(), 1) + ", " + fixed(c["at"][1].get<double>(), 1) +
         ", " + fixed(c["at"][2].get<double>(), 1) + ")";
  if (!str(c, "to").empty()) s += " to " + str(c, "to");
  return s;
}

std::string img(const PageFile& f, const std::string& alt) {
  return "<img alt=\"" + esc(alt) + "\" src=\"data:image/svg+xml;base64," + base64(f.svg) + "\">";
}

}  // namespace

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    out += k[v >> 18];
    out += k[(v >> 12) & 63];
    out += k[(v >> 6) & 63];
    out += k[v & 63];
  }
  if (i < in.size()) {
    unsigned v = static_cast<unsigned char>(in[i]) << 16;
    if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
    out += k[v >> 18];
    out += k[(v >> 12) & 63];
    out += i + 1 < in.size() ? k[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string report_html(const json& r, const std::vector<PageFile>& files) {
  const json& part = r.value("part", json::object());
  const json& design = r.value("design", json::object());
  const json& inputs = r.value("inputs", json::object());
  const json& tube = inputs.value("tube", json::object());
  const json& checks = r.value("checks", json::array());
  const json& channels = r.value("channels", json::array());
  int failed = 0;
  for (const json& c : checks) failed += !c.value("pass", true);
  const std::string part_name = str(part, "source");

  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<title>SpiralCool — " + esc(part_name) + "</title>\n<style>\n" + kStyle + "</style>\n";
  h += "</head>\n<body>\n";
  h += "<h1>SpiralCool — " + esc(part_name) + "</h1>\n";
  h += "<div>spiral conformal cooling channels bent from copper tube · SpiralCool " +
       esc(str(r, "version")) + "</div>\n";
  h += failed == 0 ? "<div class=\"verdict ok\"><span class=\"pass\">Every check passed</span> (" +
                         std::to_string(checks.size()) + " checks).</div>\n"
                   : "<div class=\"verdict bad\"><span class=\"fail\">" + std::to_string(failed) +
                         " of " + std::to_string(checks.size()) +
                         " checks failed</span>: listed under Checks, marked on the maps.</div>\n";
  if (r.contains("tube_suggestion")) {
    const json& s = r["tube_suggestion"];
    const json& g = s.value("suggested", json());
    h += "<p><b>Tube suggestion:</b> the tube asked covers " + num(s, "asked_coverage", 3) +
         " of the worst surface, the target is " + num(s, "target", 3) + "; " +
         (g.is_object()
              ? "a Ø" + num(g, "od_mm", 0) + " × " + num(g, "wall_mm", 1) + " tube would reach " +
                    num(g, "coverage", 3) + ", found by laying the part out again with it."
              : std::string("no smaller standard tube reaches it.")) +
         "</p>\n";
  }

  // ---- Part and job ----
  h += "<h2>Part and job</h2>\n<table>\n";
  auto row = [&](const std::string& k, const std::string& v) {
    h += "<tr><th class=\"l\">" + esc(k) + "</th><td class=\"l\">" + esc(v) + "</td></tr>\n";
  };
  row("part", part_name);
  row("triangles", num(part, "faces", 0));
  row("size (box diagonal)", num(part, "bounding_box_diagonal_mm", 1) + " mm");
  const json& mat = inputs.value("material", json::object());
  row("plastic / mould steel", str(mat.value("plastic", json::object()), "name") + " / " +
                                   str(mat.value("mold", json::object()), "name"));
  row("tube",
      "Ø" + num(tube, "od", 1) + " × " + num(tube, "wall", 1) + " mm, " + str(tube, "material"));
  const json& bender = inputs.value("bender", json::object());
  row("bender", str(bender, "process") + ", min CLR " + num(bender, "min_clr", 1) + " mm");
  h += "</table>\n";

  // ---- Design rules ----
  h += "<h2>Design rules (paper §2.1)</h2>\n<table>\n";
  row("channel depth l_m", num(design, "depth_mm", 2) + " mm (" + str(design, "depth_from") + ")");
  row("pitch W", num(design, "pitch_mm", 2) + " mm (" + str(design, "pitch_from") + ")");
  row("bore D", num(design, "bore_mm", 2) + " mm");
  row("surface temperature difference ΔT", num(design, "delta_t_c", 2) + " °C");
  row("largest standoff", num(design, "max_standoff_mm", 1) + " mm");
  h += "</table>\n";

  // ---- Heat ----
  if (r.contains("heat") && r["heat"].is_object()) {
    const json& heat = r["heat"];
    const json& dt = heat.value("mold_delta_t", json::object());
    h += "<h2>Heat (docs/heat.md)</h2>\n<table>\n";
    row("part", num(heat, "part_mass_kg", 3) + " kg (" + num(heat, "part_volume_mm3", 0) + " mm³)");
    row("heat per cycle", num(heat, "per_cycle_j", 0) + " J" +
                              (heat.value("latent_included", false)
                                   ? " (latent heat " + num(heat, "latent_j", 0) + " J included)"
                                   : " (sensible; latent heat not included)"));
    row("to remove", num(heat, "power_w", 0) + " W, shared by the area each channel covers");
    row("mold ΔT on the part (Eq. 1, locally)",
        "largest " + num(dt, "max_c", 2) + " °C, mean " + num(dt, "mean_c", 2) + " °C; " +
            percent(dt.value("share_above_limit", 0.0)) + " of the judged part above " +
            num(dt, "limit_c", 1) + " °C (maps/part_delta_t.svg)");
    h += "</table>\n";
  }

  // ---- Coverage ----
  h += "<h2>Coverage</h2>\n<table>\n<tr><th class=\"l\">working surface</th><th "
       "class=\"l\">half</th><th>area covered</th><th>of area farther than W/2 from the "
       "edge</th><th>share</th></tr>\n";
  for (const json& s : r.value("surfaces", json::array())) {
    const json& c = s.value("coverage", json::object());
    h += "<tr><td class=\"l\">" + esc(str(s, "name")) + "</td><td class=\"l\">" +
         esc(str(s, "half")) + "</td><td>" + num(c, "covered_area_mm2", 0) + " mm²</td><td>" +
         num(c, "eligible_area_mm2", 0) + " mm²</td><td>" +
         (c.contains("surface") && c["surface"].is_number() ? percent(c["surface"].get<double>())
                                                            : "–") +
         "</td></tr>\n";
  }
  h += "</table>\n";

  // Links to a channel's drawing and tables, those written only.
  auto links = [&](const std::string& id) {
    std::string out;
    for (const auto& link :
         {std::pair<std::string, const char*>{"drawings/" + id + ".svg", "drawing"},
          {"tube_" + id + "_lra.csv", "LRA"},
          {"tube_" + id + "_machine.csv", "machine"}}) {
      // (A structured binding cannot be captured in C++17: clang refuses it.)
      const std::string& name = link.first;
      const char* label = link.second;
      const bool written = std::any_of(files.begin(), files.end(),
                                       [&](const PageFile& f) { return f.name == name; });
      if (!written) continue;
      out +=
          std::string(out.empty() ? "" : " · ") + "<a href=\"" + esc(name) + "\">" + label + "</a>";
    }
    return out;
  };

  // ---- Channels ----
  h += "<h2>Channels</h2>\n<table>\n<tr><th class=\"l\">channel</th><th class=\"l\">half</th>"
       "<th>axis length</th><th>turns</th><th>bends</th><th>cut length</th><th>min CLR</th>"
       "<th>max deviation</th><th>bends / m</th><th>largest standoff</th><th>spacing within "
       "W ± 10 %</th><th>Re</th><th>pressure drop</th><th>coolant rise</th><th "
       "class=\"l\">files</th>"
       "</tr>\n";
  for (const json& c : channels) {
    const json& t = c.value("tube", json::object());
    const json& st = c.value("standoff", json::object());
    const std::string id = str(c, "id");
    h += "<tr><td class=\"l\"><b>" + esc(id) + "</b>" +
         (c.value("pocket", false) ? " (pocket)" : "") + "</td><td class=\"l\">" +
         esc(str(c, "half")) + "</td><td>" + num(c, "axis_length_mm", 0) + " mm</td><td>" +
         num(c, "turns", 0) + "</td><td>" + num(t, "bends", 0) + "</td><td>" +
         num(t, "cut_length_mm", 1) + " mm</td><td>" + num(t, "min_clr_mm", 1) + " mm</td><td>" +
         num(t, "max_deviation_mm", 2) + " mm</td><td>" + num(t, "bends_per_m", 1) + "</td><td>" +
         num(st, "max_mm", 1) + " mm</td><td>" +
         (c.contains("spacing_within_tolerance") && c["spacing_within_tolerance"].is_number()
              ? percent(c["spacing_within_tolerance"].get<double>())
              : "–") +
         "</td><td>" + num(c.value("flow", json::object()), "reynolds", 0) + "</td><td>" +
         num(c.value("flow", json::object()), "pressure_drop_kpa", 1) + " kPa</td><td>" +
         num(c.value("flow", json::object()), "coolant_rise_c", 2) + " °C</td><td class=\"l\">" +
         links(id) + "</td></tr>\n";
  }
  h += "</table>\n";

  // ---- Checks ----
  h += "<h2>Checks</h2>\n<table>\n<tr><th class=\"l\">check</th><th class=\"l\">where</th>"
       "<th>value</th><th>limit</th><th class=\"l\">result</th></tr>\n";
  // Failed first, then the rest, each in the report's order.
  for (int pass = 0; pass < 2; ++pass)
    for (const json& c : checks) {
      if (c.value("pass", true) != (pass == 1)) continue;
      h += "<tr><td class=\"l\">" + esc(str(c, "name")) + "</td><td class=\"l\">" +
           esc(check_place(c)) + "</td><td>" + num(c, "value", 3) + "</td><td>" +
           esc(str(c, "compare")) + " " + num(c, "limit", 3) + "</td><td class=\"l\">" +
           (pass ? "<span class=\"pass\">pass</span>" : "<span class=\"fail\">FAIL</span>") +
           "</td></tr>\n";
    }
  h += "</table>\n";

  // ---- Pictures ----
  h += "<h2>Maps</h2>\n<p>Each working surface along the draw direction, coloured by boundary "
       "distance, with its regions, channels, standoff stretches (thick, warm) and failed checks "
       "(red circles).</p>\n";
  for (const PageFile& f : files)
    if (f.name.rfind("maps/", 0) == 0 && !f.svg.empty())
      h += "<figure>" + img(f, f.name) + "<figcaption><a href=\"" + esc(f.name) + "\">" +
           esc(f.name) + "</a></figcaption></figure>\n";
  h += "<h2>Drawings</h2>\n<div class=\"grid\">\n";
  for (const PageFile& f : files) {
    if (f.name.rfind("drawings/", 0) != 0 || f.svg.empty()) continue;
    // Sheet 1 of each drawing and the half overviews; the table sheets are linked below.
    const std::string stem = f.name.substr(9, f.name.size() - 13);
    const size_t dash = stem.rfind('-');
    if (dash != std::string::npos &&
        stem.find_first_not_of("0123456789", dash + 1) == std::string::npos &&
        dash + 1 < stem.size()) {
      bool is_table_sheet = false;
      for (const json& c : channels) is_table_sheet |= str(c, "id") + stem.substr(dash) == stem;
      if (is_table_sheet) continue;
    }
    h += "<figure>" + img(f, f.name) + "<figcaption><a href=\"" + esc(f.name) + "\">" +
         esc(f.name) + "</a></figcaption></figure>\n";
  }
  h += "</div>\n";

  // ---- Files ----
  h += "<h2>Files</h2>\n<ul>\n";
  for (const PageFile& f : files)
    h += "<li><a href=\"" + esc(f.name) + "\"><code>" + esc(f.name) + "</code></a></li>\n";
  h += "</ul>\n</body>\n</html>\n";
  return h;
}

}  // namespace spiralcool
