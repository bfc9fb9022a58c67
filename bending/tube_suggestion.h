#pragma once
/// \file tube_suggestion.h
/// When the tube asked cannot cover a working surface, the largest standard copper tube that
/// covers every one of them to the target: each smaller size is laid out for real (design rules,
/// offset, halves, spirals, fairing), from the next size down, until one reaches the coverage
/// target. A smaller tube bends tighter (3 × OD on a free-form bender) and its bore asks for a
/// smaller pitch, so its turns fit where the asked tube's do not; the cost is more tube and more
/// pressure drop, which the designer weighs.

#include <optional>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mold/part_pipeline.h"

namespace spiralcool {

/// A standard copper tube (EN 1057 sizes for cooling lines).
struct StandardTube {
  double od_mm = 0, wall_mm = 0;
};

/// 6 × 1, 8 × 1, 10 × 1, 12 × 1 and 15 × 1 mm, smallest first.
const std::vector<StandardTube>& standard_copper_tubes();

/// Share of the working surfaces' eligible area within reach of a channel, over all surfaces.
double area_weighted_coverage(const PartDesign& design);

/// The lowest coverage of one working surface (of those with eligible area; 1 with none): what
/// the surfaces' coverage checks hold to the target, each on its own.
double worst_surface_coverage(const PartDesign& design);

struct TubeTrial {
  StandardTube tube;
  double bend_radius_mm = 0;  ///< 3 × OD
  double pitch_mm = 0;        ///< W the rules gave for its bore (or the job's)
  double coverage = 0;        ///< area-weighted, as laid
  double worst_surface = 0;   ///< the lowest of one surface (worst_surface_coverage())
  bool reaches = false;       ///< every surface's coverage ≥ the target
};

struct TubeSuggestionOptions {
  double target = 0.9;         ///< the coverage to reach (the surfaces' coverage check)
  double asked_coverage = 0;   ///< what the asked tube covers (area-weighted), for the report
  double asked_od_mm = 12;     ///< sizes below this are tried
  double min_tube_gap_mm = 0;  ///< between neighbouring tubes, as the job has it
  /// The bend radius is at least this (a job's [channel] min_radius), else 3 × OD.
  double min_radius_mm = 0;
};

struct TubeSuggestion {
  double asked_coverage = 0;  ///< what the asked tube covers (TubeSuggestionOptions)
  double target = 0;
  std::vector<TubeTrial> tried;        ///< largest first, up to the first that reaches
  std::optional<TubeTrial> suggested;  ///< the largest that reaches, if any
};

/// Lays `part` out again with each standard tube smaller than the asked one, largest first, with
/// `asked`'s settings but the tube's bore (OD − 2 × wall), bend radius and gap, and stops at the
/// first that reaches the target.
TubeSuggestion suggest_tube(const Mesh& part, const PartPipelineOptions& asked,
                            const TubeSuggestionOptions& options);

}  // namespace spiralcool
