#pragma once
/// \file format.h
/// Numbers in messages: the tool's own short format (6 significant digits, no trailing zeros:
/// "4 mm", "12.7 mm", "0.001 mm"), never std::to_string's "4.000000". Files use more digits
/// (export/tables.h, format_number).

#include <cstdio>
#include <string>

namespace spiralcool {

/// `digits` significant digits (6 for messages; the report's one-line texts use fewer).
inline std::string short_number(double v, int digits = 6) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

}  // namespace spiralcool
