#pragma once
/// \file materials.h
/// The material library of the design rules: mould steels and alloys, and plastics, in SI units
/// (kg/m³, J/(kg·K), W/(m·K), °C). Every value's source is in docs/design-rules.md.

#include <optional>
#include <string>
#include <vector>

namespace spiralcool {

struct MoldMaterial {
  std::string name;
  double density = 0;        ///< kg/m³
  double specific_heat = 0;  ///< J/(kg·K)
  double conductivity = 0;   ///< W/(m·K)
};

struct PlasticMaterial {
  std::string name;
  double density = 0;        ///< kg/m³
  double specific_heat = 0;  ///< J/(kg·K)
  double melt_temp = 0;      ///< °C, melt temperature entering the cavity
  /// °C: the temperature at which the part is rigid enough to eject. Known only where a source
  /// gives it (the paper's PP and ABS); the job file must give it for the others.
  std::optional<double> eject_temp;
  /// J/kg: the heat of crystallisation a molded part gives up, X_c·ΔH_f,100 (0 for amorphous
  /// plastics). Only used when the job asks for it ([process] latent_heat).
  double latent_heat = 0;
};

/// The library's mould materials: P20, H13, 1.2738, 7075, BeCu.
const std::vector<MoldMaterial>& mold_materials();
/// The library's plastics: PP, ABS, PC, PA6, POM, HDPE, PS, PC/ABS.
const std::vector<PlasticMaterial>& plastics();

/// By name, ignoring case, spaces, hyphens and dots, with common aliases ("1.2311" for P20,
/// "1.2344" for H13, "aluminium 7075", "C17200", "nylon 6", "acetal", "PE-HD").
std::optional<MoldMaterial> find_mold_material(const std::string& name);
std::optional<PlasticMaterial> find_plastic(const std::string& name);

}  // namespace spiralcool
