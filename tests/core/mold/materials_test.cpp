#include "core/mold/materials.h"

#include <gtest/gtest.h>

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
