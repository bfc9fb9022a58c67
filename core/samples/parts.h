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

// ---- The suite of sample parts (docs/sample-parts.md) -------------------------------------------
// Level sets on 0.5 mm voxels (the blob 1 mm), extracted: their faces lie within a voxel of the
// dimensions given. All stand on the parting plane z = 0; the shells are open towards −Z.

/// `box`: a rectangular housing 160 × 110 × 45 mm outside, 2.5 mm wall, sharp edges.
Mesh make_box_part();

/// `filleted-box`: the box with its outer edges rounded to 5 mm (the inner ones to 2.5 mm).
Mesh make_filleted_box_part();

/// `ribbed-box`: the box stiffened inside by two ribs 1.8 mm thick and 25 mm deep hanging from its
/// ceiling (z = 42.5): rib A across it at x = −30, rib B from rib A to the +X wall at y = 20; and a
/// boss Ø 12 mm with a blind Ø 6 mm hole, 30 mm tall, at (35, −22).
Mesh make_ribbed_box_part();

/// `cup`: a cup upside down on its rim, Ø 120 mm at the rim (z = 0), Ø 90 mm at the bottom
/// (z = 80), 2.5 mm wall, its bottom edge rounded to 5 mm outside (2.5 mm inside).
Mesh make_cup_part();

/// `blob`: a solid lobed body, r(d) = 70 (1 + 0.18 (sin⁴θ cos 4φ + 0.2 P2(cos θ) + 0.2 sin²θ cos
/// 2φ)) mm round the centre (0, 0, −10) (blob_radius), cut flat by the parting plane z = 0: four
/// lobes with concave notches between them, 165.2 × 155.2 × 62.5 mm.
Mesh make_blob_part();

/// `holed-plate`: a shallow tray 180 × 120 × 15 mm, 2.5 mm wall, its top pierced by a Ø 40 mm hole
/// centred at (−45, 10) and a slot 50 × 14 mm with round ends centred at (45, −25).
Mesh make_holed_plate_part();

/// The blob's radius (mm) in the unit direction d from its centre.
double blob_radius(const Vec3& direction);

/// The names of the embedded parts: "helmet", "phone-cover", then the suite's "box",
/// "filleted-box", "ribbed-box", "cup", "blob", "holed-plate".
std::vector<std::string> embedded_part_names();

/// The embedded part of that name. \throw InputError for an unknown name.
Mesh make_embedded_part(const std::string& name);

}  // namespace spiralcool
