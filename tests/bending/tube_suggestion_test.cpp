#include "bending/tube_suggestion.h"

#include <gtest/gtest.h>

#include "core/samples/parts.h"

using namespace spiralcool;

namespace {

PartPipelineOptions helmet_options(double od_mm) {
  PartPipelineOptions o;
  o.rules.mold = *find_mold_material("P20");
  o.rules.plastic = *find_plastic("ABS");
  o.rules.wall_mm = 2.5;
  o.rules.cycle_s = 20;
  o.rules.bore_mm = od_mm - 2;
  o.rules.depth_mm = 12.7;
  o.rules.pitch_mm = 20;
  o.surface.spiral.bend_radius_mm = 3 * od_mm;
  o.surface.min_turn_gap_mm = od_mm + 2;
  o.tube_radius_mm = 0.5 * od_mm;
  return o;
}

}  // namespace

TEST(TubeSuggestion, TheTableIsTheStandardCopperSizesSmallestFirst) {
  const auto& t = standard_copper_tubes();
  ASSERT_EQ(t.size(), 5u);
  const double od[] = {6, 8, 10, 12, 15};
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(t[i].od_mm, od[i]);
    EXPECT_EQ(t[i].wall_mm, 1.0);
  }
}

TEST(TubeSuggestion, TheLargestSmallerTubeThatReachesTheTargetIsNamed) {
  // A 15 mm tube (R 45) covers the helmet poorly. Held to a target of 0.93, 12 × 1 (R 36) still
  // leaves one surface (the core, round its crown) below it when laid out again, and 10 × 1
  // (R 30) reaches it on both: the suggestion stops there, with each size's figures.
  const Mesh helmet = make_helmet_part();
  const PartPipelineOptions asked = helmet_options(15);
  const PartDesign asked_design = design_part(helmet, asked);
  TubeSuggestionOptions o;
  o.target = 0.93;
  o.asked_od_mm = 15;
  o.min_tube_gap_mm = 2;
  const TubeSuggestion s = suggest_tube(helmet, asked, o);
  EXPECT_LT(worst_surface_coverage(asked_design), o.target);
  ASSERT_EQ(s.tried.size(), 2u);
  EXPECT_EQ(s.tried[0].tube.od_mm, 12);
  EXPECT_FALSE(s.tried[0].reaches);
  EXPECT_LT(s.tried[0].worst_surface, o.target);
  EXPECT_LE(s.tried[0].worst_surface, s.tried[0].coverage);  // the worst is no more than the whole
  // The smaller tube does cover more.
  EXPECT_GT(s.tried[0].coverage, area_weighted_coverage(asked_design));
  EXPECT_EQ(s.tried[1].tube.od_mm, 10);
  EXPECT_EQ(s.tried[1].bend_radius_mm, 30);
  ASSERT_TRUE(s.suggested);
  EXPECT_EQ(s.suggested->tube.od_mm, 10);
  EXPECT_GE(s.suggested->worst_surface, o.target);
  EXPECT_GE(s.suggested->coverage, o.target);
}
