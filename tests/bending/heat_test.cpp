#include "bending/heat.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/samples/shapes.h"

namespace spiralcool {
namespace {

TEST(Heat, OneHelmetShotOfAbsIs88KilojoulesAnd4Point4KilowattsAt20Seconds) {
  // flow-and-heat.md: 2.54e5 mm³ × 1045 kg/m³ = 0.265 kg; × 1950 J/(kg·K) × (230 − 60) K = 88 kJ.
  PlasticMaterial abs{"ABS", 1045, 1950, 230, 60.0, 0};
  const PartHeat h = part_heat(2.54e5, abs, true, 20);
  EXPECT_NEAR(h.mass_kg, 0.26543, 1e-5);
  EXPECT_NEAR(h.sensible_j, 0.26543 * 1950 * 170, 2);
  EXPECT_NEAR(h.per_cycle_j, 88000, 100);
  EXPECT_NEAR(h.power_w, 4400, 5);
  EXPECT_EQ(h.latent_j, 0.0);  // amorphous
}

TEST(Heat, TheLatentHeatOfASemiCrystallinePlasticIsAddedOnlyWhenAskedFor) {
  PlasticMaterial pp{"PP", 900, 1900, 220, 70.0, 100e3};
  const PartHeat plain = part_heat(1e5, pp, false, 15), latent = part_heat(1e5, pp, true, 15);
  EXPECT_EQ(plain.latent_j, 0.0);
  EXPECT_NEAR(latent.latent_j, 0.09 * 100e3, 1e-6);
  // 9 kJ of 34.65 kJ: about a quarter of the total, as plastwise gives 20–40 %.
  EXPECT_NEAR(latent.per_cycle_j, 0.09 * 1900 * 150 + 9000, 1e-6);
  EXPECT_GT(latent.latent_j / latent.per_cycle_j, 0.2);
  EXPECT_LT(latent.latent_j / latent.per_cycle_j, 0.4);
}

TEST(Heat, APlasticWithoutAnEjectionTemperatureIsRefused) {
  PlasticMaterial pc{"PC", 1200, 1200, 296, std::nullopt, 0};
  EXPECT_THROW(part_heat(1e5, pc, false, 20), std::exception);
  PlasticMaterial cold{"x", 1000, 1000, 50, 60.0, 0};
  EXPECT_THROW(part_heat(1e5, cold, false, 20), std::exception);
}

TEST(Heat, TheCoolantRisesByTheHeatOverItsHeatCapacityFlow) {
  // flow-and-heat.md: 4.4 kW into 42 l/min: 1.5 K; at water's 25 °C values (997.05 kg/m³,
  // 4181 J/(kg·K)) 4400 / (997.05 · 7e-4 · 4181) = 1.508 K.
  EXPECT_NEAR(coolant_rise_at(4400, 42, 25), 4400 / (997.05 * 7e-4 * 4181), 0.003);
  // The fixed-point pass: the inlet's rise sets the mean, the rise is taken again at that mean.
  const CoolantRise r = coolant_rise(4400, 42, 25);
  EXPECT_NEAR(r.mean_c, 25 + 0.5 * coolant_rise_at(4400, 42, 25), 1e-12);
  EXPECT_DOUBLE_EQ(r.rise_c, coolant_rise_at(4400, 42, r.mean_c));
  EXPECT_NEAR(r.rise_c, 1.508, 0.005);
  // Twice the flow, half the rise; no heat, no rise.
  EXPECT_NEAR(coolant_rise(4400, 84, 25).rise_c, 0.5 * r.rise_c, 0.002);
  EXPECT_EQ(coolant_rise(0, 6, 25).rise_c, 0.0);
  // A mean past 60 °C, where water's properties are not known, is refused.
  EXPECT_THROW(coolant_rise(20000, 2, 55), std::exception);
}

TEST(Heat, AClosedPartsVolumeIsWhatItEnclosesAnOpenOnesItsAreaTimesItsWall) {
  // A 10 mm cube, faces outward.
  const std::vector<Vec3> p = {{0, 0, 0},  {10, 0, 0},  {10, 10, 0},  {0, 10, 0},
                               {0, 0, 10}, {10, 0, 10}, {10, 10, 10}, {0, 10, 10}};
  const std::vector<Face> f = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                               {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  const Mesh cube = make_mesh(p, f);
  EXPECT_NEAR(part_volume_mm3(cube, true, 0), 1000.0, 1e-9);
  ShapeOptions o;
  o.jitter = 0;
  EXPECT_NEAR(part_volume_mm3(make_square(100, o), false, 2.5), 25000.0, 1e-6);
}

TEST(Heat, EquationOneOnAPlateUnderStraightChannelsGivesThePapersHelmetValue) {
  // Straight channels W = 20 apart at depth l_m = 12.7 above a flat plate, D = 10: right over a
  // channel l_A = 7.7 mm, midway l_B = √(12.7² + 10²) − 5 = 11.164 mm. With the helmet's factor
  // (4.392 m⁻¹ × 170 K) Eq. 1 gives 2.59 K midway and 0 over a channel.
  ShapeOptions o;
  o.jitter = 0;
  o.edge_mm = 1.0;
  const Mesh plate = make_square(200, o);  // [0, 200]², z = 0
  std::vector<std::vector<Vec3>> lines;
  for (double y = 10; y < 200; y += 20) lines.push_back({{-50, y, 12.7}, {250, y, 12.7}});
  DeltaTMapOptions m;
  m.kelvin_per_mm = 4.392e-3 * 170;
  m.bore_mm = 10;
  for (double x = 60; x <= 140; x += 5)
    for (double y = 60; y <= 140; y += 5) {
      m.surface_points.push_back({x, y, 12.7});
      m.surface_half.push_back(0);
      m.surface_judged.push_back(1);
    }
  m.judged_within_mm = 13;
  const DeltaTMap map = delta_t_map(plate, lines, m, 10.0);
  const double expected = 4.392e-3 * 170 * (std::hypot(12.7, 10.0) - 12.7);
  EXPECT_NEAR(expected, 2.59, 0.005);
  EXPECT_NEAR(map.max_c, expected, 0.01);
  EXPECT_EQ(map.share_above, 0.0);
  EXPECT_GT(map.judged_count, 1000u);
  EXPECT_LT(map.judged_count, plate.n_vertices() / 2);
  for (auto v : plate.vertices()) {
    const Vec3& x = plate.point(v);
    if (std::abs(x.y() - 90) < 1e-9 && std::abs(x.x() - 100) < 1e-9) {
      EXPECT_NEAR(map.delta_t_c[v.idx()], 0.0, 1e-6);  // right under a channel
    }
    if (std::abs(x.y() - 100) < 1e-9 && std::abs(x.x() - 100) < 1e-9) {
      EXPECT_NEAR(map.delta_t_c[v.idx()], expected, 0.01);  // midway
    }
  }
  // One channel fewer in the middle: the plate there runs 8.25 K hotter, above a 5 K limit.
  lines.erase(lines.begin() + 5);  // y = 110
  const DeltaTMap gap = delta_t_map(plate, lines, m, 5.0);
  const double wide = 4.392e-3 * 170 * (std::hypot(12.7, 20.0) - 12.7);
  EXPECT_NEAR(gap.max_c, wide, 0.02);
  EXPECT_NEAR(gap.at.y(), 110, 1.01);
  EXPECT_GT(gap.share_above, 0.0);
}

TEST(Heat, EachFaceOfThePartIsMeasuredAgainstTheTubesOfItsOwnHalf) {
  // A plate with channels above it (the cavity, half 0) and none below (the core, half 1): the
  // vertices whose nearest working surface is the core's are judged without a channel, never
  // measured through the plastic against the cavity's tubes.
  ShapeOptions o;
  o.jitter = 0;
  o.edge_mm = 2.0;
  const Mesh plate = make_square(100, o);
  std::vector<std::vector<Vec3>> lines;
  for (double y = 10; y < 100; y += 20) lines.push_back({{-50, y, 12.7}, {150, y, 12.7}});
  DeltaTMapOptions m;
  m.kelvin_per_mm = 1.0;
  m.bore_mm = 10;
  m.line_half.assign(lines.size(), 0);
  for (double x = 0; x <= 100; x += 2)
    for (double y = 0; y <= 100; y += 2) {
      // The cavity's surface 12.7 mm above; the core's 12 mm below, over the plate's left half.
      m.surface_points.push_back({x, y, 12.7});
      m.surface_half.push_back(0);
      m.surface_judged.push_back(1);
      if (x < 50) {
        m.surface_points.push_back({x, y, -12.0});
        m.surface_half.push_back(1);
        m.surface_judged.push_back(1);
      }
    }
  m.judged_within_mm = 13;
  const DeltaTMap map = delta_t_map(plate, lines, m, 10.0);
  size_t left = 0;
  for (auto v : plate.vertices()) left += plate.point(v).x() < 49;
  EXPECT_GE(map.judged_without_channel, left);
  EXPECT_GT(map.judged_count, 0u);
  for (auto v : plate.vertices()) {
    if (plate.point(v).x() < 49) {
      EXPECT_TRUE(std::isnan(map.delta_t_c[v.idx()]));
    }
  }
}

}  // namespace
}  // namespace spiralcool
