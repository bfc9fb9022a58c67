#pragma once
/// \file occurrences.h
/// How often a piece of text occurs in a file SpiralCool wrote (an SVG's elements, a page's rows),
/// and whether it carries a date.

#include <string>

namespace spiralcool::testing {

inline size_t occurrences(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

/// True when the text holds an ISO date 20YY-MM-DD. Scanned by hand: std::regex trips GCC 12's
/// maybe-uninitialized warning inside libstdc++ under the sanitizer build's -Werror.
inline bool has_iso_date(const std::string& text) {
  auto digit = [&](size_t i, char lo, char hi) { return text[i] >= lo && text[i] <= hi; };
  for (size_t i = 0; i + 10 <= text.size(); ++i) {
    if (text[i] == '2' && text[i + 1] == '0' && digit(i + 2, '0', '9') && digit(i + 3, '0', '9') &&
        text[i + 4] == '-' && digit(i + 5, '0', '1') && digit(i + 6, '0', '9') &&
        text[i + 7] == '-' && digit(i + 8, '0', '3') && digit(i + 9, '0', '9'))
      return true;
  }
  return false;
}

}  // namespace spiralcool::testing
