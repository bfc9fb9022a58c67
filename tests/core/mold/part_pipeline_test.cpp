#include "core/mold/part_pipeline.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/geometry.h"
#include "core/samples/parts.h"
#include "tests/core/mold/self_intersection.h"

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

/// Distance from p to the part by brute force over every triangle: independent of both the level
/// set and the k-d tree the offset is built with.
double brute_distance(const Mesh& part, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (auto f : part.faces()) {
    const auto c = face_points(part, f);
    best = std::min(best, point_triangle_distance(p, c[0], c[1], c[2]));
  }
  return best;
}

/// Smallest interior angle (degrees) of every face: near-regular triangles keep it above 10°.
double smallest_angle(const Mesh& m) {
  double worst = 180;
  for (auto f : m.faces()) {
    const auto c = face_points(m, f);
    for (int i = 0; i < 3; ++i) {
      const Vec3 a = (c[(i + 1) % 3] - c[i]).normalized(), b = (c[(i + 2) % 3] - c[i]).normalized();
      worst = std::min(worst, std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180.0 / M_PI);
    }
  }
  return worst;
}

}  // namespace

TEST(PartPipeline, HelmetOffsetLiesAtTheChannelDepth) {
  const double lm = 12.7;
  OffsetOptions o;
  o.distance_mm = lm;
  o.voxel_mm = 2.5;
  const OffsetResult off = offset_surface(helmet(), o);
  EXPECT_TRUE(off.signed_distance);
  EXPECT_EQ(boundary_loop_count(off.mesh), 0);  // closed round the closed part
  // Every 50th vertex, by brute force: within 2 % of l_m.
  double worst = 0;
  for (size_t i = 0; i < off.mesh.n_vertices(); i += 50) {
    const double d =
        brute_distance(helmet(), off.mesh.point(off.mesh.vertex_handle(static_cast<int>(i))));
    worst = std::max(worst, std::abs(d - lm));
  }
  ::testing::Test::RecordProperty("worst_offset_error_mm", std::to_string(worst));
  EXPECT_LT(worst, 0.02 * lm);
  // Near-regular triangles about a voxel across, and no face crossing another.
  EXPECT_NEAR(average_edge_length(off.mesh), 2.5, 0.5);
  EXPECT_GT(smallest_angle(off.mesh), 10.0);
  EXPECT_EQ(fixtures::self_intersections(off.mesh), 0);
}

TEST(PartPipeline, PhoneCoverOffsetIsCleanAtItsCreases) {
  // The ribs and bosses make concave corners, where the projection onto l_m moves vertices most.
  const Mesh cover = make_phone_cover_part();
  OffsetOptions o;
  o.distance_mm = 11.0;
  o.voxel_mm = 21.4 / 8;
  const OffsetResult off = offset_surface(cover, o);
  EXPECT_EQ(boundary_loop_count(off.mesh), 0);
  EXPECT_GT(smallest_angle(off.mesh), 10.0);
  EXPECT_EQ(fixtures::self_intersections(off.mesh), 0);
  double worst = 0;
  for (size_t i = 0; i < off.mesh.n_vertices(); i += 25)
    worst = std::max(
        worst, std::abs(brute_distance(
                            cover, off.mesh.point(off.mesh.vertex_handle(static_cast<int>(i)))) -
                        11.0));
  ::testing::Test::RecordProperty("worst_offset_error_mm", std::to_string(worst));
  EXPECT_LT(worst, 0.02 * 11.0);
}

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
  for (const auto& c : d.channels)
    for (const Vec3& p : c.points)
      for (const KeepOut& z : o.keep_outs)
        // distance_to_keep_out is measured from the pin's surface: the axis must stay clearance
        // + tube radius beyond it.
        ASSERT_GE(distance_to_keep_out(z, p), z.clearance_mm + o.tube_radius_mm) << c.id;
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

TEST(PartPipeline, SelfIntersectionCheckFindsACrossing) {
  // Two triangles piercing each other, and two apart: the check must see the first pair only.
  const Mesh crossing =
      make_mesh({{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {2, 2, -5}, {3, 2, 5}, {2, 3, 5}},
                {{0, 1, 2}, {3, 4, 5}});
  EXPECT_EQ(fixtures::self_intersections(crossing), 1);
  const Mesh apart = make_mesh({{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {2, 2, 1}, {3, 2, 5}, {2, 3, 5}},
                               {{0, 1, 2}, {3, 4, 5}});
  EXPECT_EQ(fixtures::self_intersections(apart), 0);
}
