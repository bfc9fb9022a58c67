#pragma once
/// \file ridge_pass.h
/// The channel a region too narrow for a turn at the bender's radius still holds: one pass along
/// its ridge, the crest of its boundary-distance map, from one end to the other (a side wall's
/// band, a rib's top, a rim). A spiral's turn needs a region at least 2R wide; a pass needs only
/// the margin either side, and its ends lie on the outermost level (BDM = margin), where a
/// spiral's inlet would, for the legs.

#include <vector>

#include "core/mesh/mesh.h"
#include "core/surface/spiral.h"

namespace spiralcool {

/// The pass: the path between the two ends of the region's ridge that stays highest on the map
/// (each edge costs its length over the square of its mean BDM), through vertices at least the
/// margin from the boundary. The ends are found by two farthest-point sweeps from the peak along
/// those vertices. The path runs along mesh edges; the fairing rounds it. Empty (no turns) where
/// no vertex lies the margin in, or the ridge is shorter than two pitches.
SpiralResult ridge_pass(const Mesh& mesh, const std::vector<double>& bdm,
                        const SpiralOptions& options);

}  // namespace spiralcool
