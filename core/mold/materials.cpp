#include "core/mold/materials.h"

#include <algorithm>
#include <cctype>
#include <utility>

namespace spiralcool {

namespace {

/// Lower case without spaces, hyphens, dots, slashes and underscores: "PC/ABS" = "pcabs".
std::string key(const std::string& s) {
  std::string k;
  for (unsigned char c : s)
    if (std::isalnum(c)) k.push_back(static_cast<char>(std::tolower(c)));
  return k;
}

template <class M>
std::optional<M> find(const std::vector<M>& library,
                      const std::vector<std::pair<std::string, std::string>>& aliases,
                      const std::string& name) {
  std::string k = key(name);
  for (const auto& [alias, canonical] : aliases)
    if (k == key(alias)) k = key(canonical);
  for (const M& m : library)
    if (key(m.name) == k) return m;
  return std::nullopt;
}

}  // namespace

const std::vector<MoldMaterial>& mold_materials() {
  // Values and their sources: docs/design-rules.md.
  static const std::vector<MoldMaterial> library = {
      {"P20", 7800, 460, 29},      {"H13", 7800, 460, 24},          {"1.2738", 7800, 460, 34},
      {"7075-T6", 2810, 960, 130}, {"BeCu C17200", 8250, 420, 105},
  };
  return library;
}

const std::vector<PlasticMaterial>& plastics() {
  static const std::vector<PlasticMaterial> library = {
      // Latent heats: DSC of molded parts (docs/heat.md): PP 94–112 J/g, PA6 ≈ 70, POM ≈ 160
      // (75–85 % of 190–230… 320 J/g crystalline), HDPE ≈ 200.
      {"PP", 900, 1900, 220, 70.0, 100e3},           {"ABS", 1045, 1950, 230, 60.0, 0},
      {"PC", 1200, 1200, 296, std::nullopt, 0},      {"PA6", 1130, 1650, 263, std::nullopt, 70e3},
      {"POM", 1415, 1500, 207, std::nullopt, 160e3}, {"HDPE", 950, 2250, 228, std::nullopt, 200e3},
      {"PS", 1050, 1300, 227, std::nullopt, 0},      {"PC/ABS", 1130, 1250, 273, std::nullopt, 0},
  };
  return library;
}

std::optional<MoldMaterial> find_mold_material(const std::string& name) {
  static const std::vector<std::pair<std::string, std::string>> aliases = {
      {"1.2311", "P20"},
      {"1.2344", "H13"},
      {"7075", "7075-T6"},
      {"aluminium 7075", "7075-T6"},
      {"aluminum 7075", "7075-T6"},
      {"Al 7075", "7075-T6"},
      {"BeCu", "BeCu C17200"},
      {"C17200", "BeCu C17200"},
      {"beryllium copper", "BeCu C17200"},
  };
  return find(mold_materials(), aliases, name);
}

std::optional<PlasticMaterial> find_plastic(const std::string& name) {
  static const std::vector<std::pair<std::string, std::string>> aliases = {
      {"polypropylene", "PP"}, {"nylon 6", "PA6"},    {"polyamide 6", "PA6"},
      {"acetal", "POM"},       {"PE-HD", "HDPE"},     {"polycarbonate", "PC"},
      {"GPPS", "PS"},          {"polystyrene", "PS"}, {"ABS/PC", "PC/ABS"},
  };
  return find(plastics(), aliases, name);
}

}  // namespace spiralcool
