#include "core/mold/materials.h"

#include <gtest/gtest.h>

#include <iterator>
#include <optional>
#include <utility>

using namespace spiralcool;

TEST(Materials, EveryLibraryMaterialHasPositiveData) {
  for (const auto& m : mold_materials()) {
    EXPECT_GT(m.density, 1000) << m.name;
    EXPECT_GT(m.specific_heat, 100) << m.name;
    EXPECT_GT(m.conductivity, 1) << m.name;
    EXPECT_TRUE(find_mold_material(m.name)) << m.name;
  }
  for (const auto& p : plastics()) {
    EXPECT_GT(p.density, 800) << p.name;
    EXPECT_GT(p.specific_heat, 900) << p.name;
    EXPECT_GT(p.melt_temp, 150) << p.name;
    EXPECT_TRUE(find_plastic(p.name)) << p.name;
  }
  EXPECT_EQ(find_mold_material("1.2311")->name, "P20");
  EXPECT_EQ(find_mold_material("aluminium 7075")->name, "7075-T6");
  EXPECT_EQ(find_plastic("pc-abs")->name, "PC/ABS");
  EXPECT_FALSE(find_plastic("unobtainium"));
}

TEST(Materials, MoldMaterialsHoldTheValuesOfTheDesignRulesTable) {
  // docs/design-rules.md, "Material library (SI)": name, ρ kg/m³, c J/(kg·K), K W/(m·K).
  struct Row {
    const char* name;
    double density, specific_heat, conductivity;
  };
  const Row table[] = {{"P20", 7800, 460, 29},
                       {"H13", 7800, 460, 24},
                       {"1.2738", 7800, 460, 34},
                       {"7075-T6", 2810, 960, 130},
                       {"BeCu C17200", 8250, 420, 105}};
  ASSERT_EQ(mold_materials().size(), std::size(table));
  for (const Row& row : table) {
    const auto m = find_mold_material(row.name);
    ASSERT_TRUE(m) << row.name;
    EXPECT_EQ(m->name, row.name);
    EXPECT_EQ(m->density, row.density) << row.name;
    EXPECT_EQ(m->specific_heat, row.specific_heat) << row.name;
    EXPECT_EQ(m->conductivity, row.conductivity) << row.name;
  }
}

TEST(Materials, PlasticsHoldTheValuesOfTheDesignRulesTable) {
  // docs/design-rules.md: name, ρ kg/m³, c J/(kg·K), T_melt °C, T_eject °C (only PP and ABS).
  struct Row {
    const char* name;
    double density, specific_heat, melt_temp;
    std::optional<double> eject_temp;
  };
  const Row table[] = {{"PP", 900, 1900, 220, 70.0}, {"ABS", 1045, 1950, 230, 60.0},
                       {"PC", 1200, 1200, 296, {}},  {"PA6", 1130, 1650, 263, {}},
                       {"POM", 1415, 1500, 207, {}}, {"HDPE", 950, 2250, 228, {}},
                       {"PS", 1050, 1300, 227, {}},  {"PC/ABS", 1130, 1250, 273, {}}};
  ASSERT_EQ(plastics().size(), std::size(table));
  for (const Row& row : table) {
    const auto p = find_plastic(row.name);
    ASSERT_TRUE(p) << row.name;
    EXPECT_EQ(p->name, row.name);
    EXPECT_EQ(p->density, row.density) << row.name;
    EXPECT_EQ(p->specific_heat, row.specific_heat) << row.name;
    EXPECT_EQ(p->melt_temp, row.melt_temp) << row.name;
    EXPECT_EQ(p->eject_temp, row.eject_temp) << row.name;
  }
}

TEST(Materials, EveryDocumentedAliasFindsItsMaterial) {
  const std::pair<const char*, const char*> mold[] = {{"1.2311", "P20"},
                                                      {"1.2344", "H13"},
                                                      {"7075", "7075-T6"},
                                                      {"aluminium 7075", "7075-T6"},
                                                      {"aluminum 7075", "7075-T6"},
                                                      {"Al 7075", "7075-T6"},
                                                      {"BeCu", "BeCu C17200"},
                                                      {"C17200", "BeCu C17200"},
                                                      {"beryllium copper", "BeCu C17200"}};
  for (const auto& [alias, name] : mold) {
    const auto m = find_mold_material(alias);
    ASSERT_TRUE(m) << alias;
    EXPECT_EQ(m->name, name) << alias;
  }
  const std::pair<const char*, const char*> plastic[] = {
      {"polypropylene", "PP"}, {"nylon 6", "PA6"},    {"polyamide 6", "PA6"},
      {"acetal", "POM"},       {"PE-HD", "HDPE"},     {"polycarbonate", "PC"},
      {"GPPS", "PS"},          {"polystyrene", "PS"}, {"ABS/PC", "PC/ABS"}};
  for (const auto& [alias, name] : plastic) {
    const auto p = find_plastic(alias);
    ASSERT_TRUE(p) << alias;
    EXPECT_EQ(p->name, name) << alias;
  }
}

TEST(Materials, NamesIgnoreCaseSpacesHyphensAndDots) {
  EXPECT_EQ(find_mold_material("p20")->name, "P20");
  EXPECT_EQ(find_mold_material(" P-20 ")->name, "P20");
  EXPECT_EQ(find_mold_material("h13")->name, "H13");
  EXPECT_EQ(find_mold_material("7075 t6")->name, "7075-T6");
  EXPECT_EQ(find_mold_material("becu c17200")->name, "BeCu C17200");
  EXPECT_EQ(find_plastic("abs")->name, "ABS");
  EXPECT_EQ(find_plastic("Pa 6")->name, "PA6");
  EXPECT_EQ(find_plastic("Nylon-6")->name, "PA6");
  EXPECT_EQ(find_plastic("pc abs")->name, "PC/ABS");
  EXPECT_EQ(find_plastic("HD-PE")->name, "HDPE");
}

TEST(Materials, UnknownNamesAreNotFound) {
  for (const char* name : {"", " ", "P21", "steel", "copper", "1.2312", "7076"})
    EXPECT_FALSE(find_mold_material(name)) << '"' << name << '"';
  for (const char* name : {"", "PE", "PA", "nylon", "PMMA", "unobtainium"})
    EXPECT_FALSE(find_plastic(name)) << '"' << name << '"';
  // The two libraries are apart: a plastic is no mould material, and the other way round.
  EXPECT_FALSE(find_mold_material("ABS"));
  EXPECT_FALSE(find_plastic("P20"));
}
