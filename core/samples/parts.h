#pragma once
/// \file parts.h
/// The embedded parts `spiralcool run` knows by name, generated procedurally and
/// deterministically: closed, outward-oriented triangle meshes in millimetres, draw direction +Z,
/// open side of the shell towards −Z, rim on z = 0.

#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool {

/// A helmet-like shell after the paper's case study I: the half-ellipsoid of 229.8 × 316.6 × 157.0
/// mm (its outer surface) with a 2.5 mm wall.
Mesh make_helmet_part();

/// A cover after the paper's case study II: a shell with the envelope of its Table 4,
/// 219.4 × 45.76 × 69.68 mm, 2 mm wall, its inside stiffened by two cross ribs and four bosses,
/// so that the core side's working surface needs decomposition.
Mesh make_phone_cover_part();

/// The names of the embedded parts ("helmet", "phone-cover").
std::vector<std::string> embedded_part_names();

/// The embedded part of that name. \throw InputError for an unknown name.
Mesh make_embedded_part(const std::string& name);

}  // namespace spiralcool
