#pragma once
/// \file colour_map.h
/// The one colour map of SpiralCool's pictures and PLY: matplotlib's viridis (perceptually
/// uniform, readable in grey and by the colour-blind), so that a value has the same colour in
/// maps/*.svg and working_surfaces.ply.

#include <algorithm>
#include <array>

namespace spiralcool {

struct Rgb {
  double r, g, b;  ///< 0 … 255
};

/// viridis at t in [0, 1] (clamped): matplotlib's colours at 0, 0.1, …, 1, linear in between.
inline Rgb viridis(double t) {
  static constexpr std::array<std::array<int, 3>, 11> k = {{{0x44, 0x01, 0x54},
                                                            {0x48, 0x24, 0x75},
                                                            {0x41, 0x44, 0x87},
                                                            {0x35, 0x5f, 0x8d},
                                                            {0x2a, 0x78, 0x8e},
                                                            {0x21, 0x91, 0x8c},
                                                            {0x22, 0xa8, 0x84},
                                                            {0x44, 0xbf, 0x70},
                                                            {0x7a, 0xd1, 0x51},
                                                            {0xbd, 0xdf, 0x26},
                                                            {0xfd, 0xe7, 0x25}}};
  t = std::clamp(t, 0.0, 1.0) * 10.0;
  const int i = std::min(9, static_cast<int>(t));
  const double f = t - i;
  auto mix = [&](int c) { return k[i][c] + f * (k[i + 1][c] - k[i][c]); };
  return {mix(0), mix(1), mix(2)};
}

}  // namespace spiralcool
