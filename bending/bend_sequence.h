#pragma once
/// \file bend_sequence.h
/// Whether a tube can be bent in one pass from a given end: as the bender feeds the stock through
/// its head, the part of the tube already bent swings round with every bend and rotation, rigidly
/// fixed to the tube at the head, while the stock still to be bent runs straight back from the
/// head along the feed axis. The already bent part must never pass through that straight stock,
/// nor through the head's envelope around it. A flat spiral bent from its outer end inward fails
/// (its finished outer turns enclose the head, and the straight stock must cross them); bent from
/// its inner end outward it passes. See docs/bend-sequence.md.

#include <string>

#include "bending/tube_path.h"
#include "core/check.h"
#include "core/geometry.h"

namespace spiralcool {

struct BendSequenceOptions {
  double od_mm = 12;
  /// The bending head's envelope: a cylinder of this radius around the feed axis, reaching
  /// head_length_mm back from the bending point along the stock. A radius at most OD/2 (the
  /// default 0) leaves the stock alone.
  double head_radius_mm = 0;
  double head_length_mm = 0;
  double sample_mm = 1.0;  ///< the head's positions and the bent part's samples along the tube
  /// The cut length's allowances beyond the tube's ends (MachineOptions): the one at the end bent
  /// last is stock behind the head too.
  double grip_mm = 0, tail_mm = 0;
};

struct BendSequenceResult {
  bool clear = true;
  /// Least gap between the bent part's wall and the stock's wall or the head's envelope (mm,
  /// negative where they overlap). Only what comes within one OD of them is measured: a tube that
  /// stays farther away has gap_mm = od_mm.
  double gap_mm = 0;
  int bend = 0;  ///< in machine order (the machine table's row): the bend being made, 0 = none
  double head_at_mm = 0;   ///< the head's place along the tube from the machine's start
  Vec3 at = Vec3::Zero();  ///< the bent part's point nearest the stock or head (the tube's frame)
  std::string to;          ///< "the stock" or "the bending head"
};

/// Walks the head along the tube's exact centre line (its straights and arcs), from its start
/// (`from_start`) or its end, and measures at each place the bent part against the straight stock
/// still behind the head (the rest of the cut length) and the head's envelope. The first place
/// whose gap is negative is reported, with its bend; else the least gap over the whole pass.
/// A grid of the samples bent so far, and each place's stock searched only within their bounding
/// box: for a flat spiral about L^1.25 in its length L (each place's stock crosses the part bent;
/// tests/bench/checks_bench.cpp).
BendSequenceResult bend_sequence(const TubePath& path, bool from_start,
                                 const BendSequenceOptions& options);

enum class BendFrom { kAuto, kStart, kEnd };

/// The end a tube is bent from, and its `bend_sequence` check.
struct BendEndChoice {
  bool from_start = true;
  BendSequenceResult start, end;  ///< the pass from each end (an end not tried: clear, gap 0)
  /// value the least gap (mm) of the chosen pass, limit 0; at its place, `to` what it meets,
  /// `bend` the machine's bend where it first collides.
  Check check;
};

/// kStart and kEnd take that end. kAuto takes the start when its pass is clear, else the end when
/// that one is, else the end whose first collision comes later in its pass (more of the tube is
/// made before it).
BendEndChoice choose_bend_end(const TubePath& path, BendFrom from,
                              const BendSequenceOptions& options);

}  // namespace spiralcool
