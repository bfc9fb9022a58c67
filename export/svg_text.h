#pragma once
/// \file svg_text.h
/// Numbers and text as SVG files write them: fixed decimals that never read "-0", and XML
/// escapes. The same inputs give the same bytes.

#include <cstdio>
#include <string>

namespace spiralcool {

/// `decimals` decimals, never "-0" or "-0.0".
inline std::string fixed(double v, int decimals) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  std::string s = b;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  return s;
}

/// & < > " escaped for text and attribute values.
inline std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

}  // namespace spiralcool
