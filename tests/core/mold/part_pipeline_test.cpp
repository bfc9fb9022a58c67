#include "core/mold/part_pipeline.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/geometry.h"
#include "core/samples/parts.h"

using namespace spiralcool;

namespace {

PartPipelineOptions helmet_options() {
  PartPipelineOptions o;
  o.rules.mold = *find_mold_material("P20");
  o.rules.plastic = *find_plastic("ABS");
  o.rules.wall_mm = 2.5;
  o.rules.cycle_s = 20;
  o.rules.bore_mm = 10;
  o.rules.depth_mm = 12.7;
  o.rules.pitch_mm = 20;
  return o;
}

const Mesh& helmet() {
  static const Mesh m = make_helmet_part();
  return m;
}

}  // namespace

TEST(PartPipeline, HelmetHasOneCoveredCavityAndOneCoveredCoreSurface) {
  const PartDesign d = design_part(helmet(), helmet_options());
  ASSERT_EQ(d.surfaces.size(), 2u);
  EXPECT_EQ(d.surfaces[0].name, "cavity");
  EXPECT_EQ(d.surfaces[1].name, "core");
  EXPECT_EQ(d.halves.undercut_faces, 0);
  for (const auto& s : d.surfaces) {
    EXPECT_GE(s.design.channels.size(), 1u) << s.name;
    EXPECT_GE(s.design.coverage.share(), 0.9) << s.name;
    for (const auto& c : s.design.checks) EXPECT_TRUE(c.pass) << s.name << " " << c.name;
  }
  EXPECT_EQ(d.channels.front().id, "cavity-1");
  EXPECT_EQ(d.channels.back().id, "core-1");
  EXPECT_EQ(d.rules.pitch_from, "given");
  EXPECT_NEAR(d.rules.diffusion_depth_mm, 12.714, 0.001);
}

TEST(PartPipeline, PhoneCoverCoreIsSplitIntoSeveralRegions) {
  PartPipelineOptions o = helmet_options();
  o.rules.plastic = *find_plastic("PP");
  o.rules.wall_mm = 2.0;
  o.rules.cycle_s = 14.97;
  o.rules.bore_mm = 8;
  o.rules.depth_mm = 11.0;
  o.rules.pitch_mm = 21.4;
  const PartDesign d = design_part(make_phone_cover_part(), o);
  int cavity = 0, core = 0;
  size_t core_regions = 0;
  for (const auto& s : d.surfaces) {
    (s.half == "cavity" ? cavity : core) += static_cast<int>(s.design.channels.size());
    if (s.half == "core") core_regions += s.design.decomposition.regions.size();
  }
  EXPECT_GE(cavity, 1);
  EXPECT_GE(core, 2);
  EXPECT_GE(core_regions, 2u);
}

TEST(PartPipeline, ChannelsKeepClearOfEjectorPins) {
  PartPipelineOptions o = helmet_options();
  o.tube_radius_mm = 6.0;
  KeepOut pin;
  pin.name = "ejector pin 1";
  pin.at = Vec3(0, 0, 154.5);  // on the inside of the crown
  pin.direction = -Vec3::UnitZ();
  pin.diameter_mm = 6;
  pin.clearance_mm = 3;
  KeepOut pin2 = pin;
  pin2.name = "ejector pin 2";
  pin2.at = Vec3(40, 60, 140);
  pin2.diameter_mm = 8;
  o.keep_outs = {pin, pin2};
  const PartDesign d = design_part(helmet(), o);
  EXPECT_GT(d.keep_out_faces, 0);
  // The pins run into the core (direction −draw) and end on the part: they cut the core's surface
  // only; the cavity's lies beyond the part, where no pin reaches.
  o.keep_outs.clear();
  const PartDesign without = design_part(helmet(), o);
  auto cavity_faces = [](const PartDesign& p) {
    size_t n = 0;
    for (const auto& s : p.surfaces) n += s.half == "cavity" ? s.mesh.n_faces() : 0;
    return n;
  };
  EXPECT_EQ(cavity_faces(d), cavity_faces(without));
  o.keep_outs = {pin, pin2};
  for (const auto& c : d.channels) {
    if (c.id.rfind("core", 0) != 0) continue;
    // distance_to_keep_out is measured from the pin's surface: the axis must stay clearance + tube
    // radius beyond it.
    for (const Vec3& p : c.points)
      for (const KeepOut& z : o.keep_outs)
        ASSERT_GE(distance_to_keep_out(z, p), z.clearance_mm + o.tube_radius_mm) << c.id;
  }
}

TEST(PartPipeline, BadPartsAndSettingsAreRefused) {
  PartPipelineOptions o = helmet_options();
  o.halves.draw = Vec3::Zero();
  EXPECT_THROW(design_part(helmet(), o), InputError);
  o = helmet_options();
  KeepOut far;
  far.name = "ejector pin 1";
  far.at = Vec3(0, 0, 1000);
  far.diameter_mm = 6;
  o.keep_outs = {far};
  EXPECT_THROW(design_part(helmet(), o), InputError);
  // A part smaller than one pitch.
  const Mesh tiny = make_mesh({{0, 0, 0}, {5, 0, 0}, {0, 5, 0}, {0, 0, 5}},
                              {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}});
  EXPECT_THROW(design_part(tiny, helmet_options()), InputError);
  o = helmet_options();
  o.halves.block = std::array<double, 6>{-10, -10, -10, 10, 10, 10};
  EXPECT_THROW(design_part(helmet(), o), InputError);  // the block does not hold the part
}

TEST(PartPipeline, AChannelWhoseInnerEndTheFairingDroppedReportsTheAreaBeyondItsNewEnd) {
  // At the 12 mm tube's bend radius (36 mm) the core's innermost turns on the helmet's crown are
  // tighter than the bender and the fairing drops them: what lies beyond the level the channel
  // now ends on is reported without a channel, not only what lay inside the turn it was laid to.
  PartPipelineOptions o = helmet_options();
  o.surface.spiral.bend_radius_mm = 36;
  o.surface.fill_pockets = false;  // what lies beyond stays bare (no pocket's channel covers it)
  const PartDesign d = design_part(helmet(), o);
  int cut = 0;
  for (const WorkingSurface& s : d.surfaces)
    for (const ChannelAxis& c : s.design.channels) {
      if (!(c.fairing_cut_mm > 0) || c.end == SpiralEnd::kRidge) continue;
      ++cut;
      EXPECT_DOUBLE_EQ(c.end_value_mm, c.bdm.back()) << c.id;
      EXPECT_GE(c.area_inside_mm2, area_above(s.mesh, s.design.bdm.distance, c.bdm.back()) - 1e-6)
          << c.id;
      for (const RegionOutcome& out : s.design.outcomes) {
        if (out.channel == c.id) {
          EXPECT_EQ(out.uncovered_area_mm2, c.area_inside_mm2) << c.id;
        }
      }
    }
  EXPECT_GE(cut, 1);  // the case exists: some channel had its inner end dropped
}
