#pragma once
/// \file occurrences.h
/// How often a piece of text occurs in a file SpiralCool wrote (an SVG's elements, a page's rows).

#include <string>

namespace spiralcool::testing {

inline size_t occurrences(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace spiralcool::testing
