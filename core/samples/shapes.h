#pragma once
/// \file shapes.h
/// Generated working surfaces with known answers, for tests, benchmarks and the embedded default
/// job. Every generator is deterministic: the same options give the same mesh, byte for byte, on
/// every machine (its random numbers come from splitmix64, not from <random>'s distributions).
///
/// The triangulations are deliberately irregular: concentric rings of vertices whose counts follow
/// the circumference, a random phase per ring, and a random displacement of every interior vertex.

#include <cstdint>
#include <functional>
#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool {

struct ShapeOptions {
  double edge_mm = 2.0;  ///< target edge length (mm)
  double jitter = 0.25;  ///< displacement of interior vertices, as a fraction of edge_mm (0 = none)
  std::uint64_t seed = 1;  ///< seed of the deterministic random numbers
};

/// Flat disk of the given radius in the plane z = 0, normal +z. Exact boundary distance: R − r.
Mesh make_disk(double radius_mm, const ShapeOptions& options = {});

/// Upper hemisphere (z ≥ 0) of the given radius centred at the origin, bounded by its equator,
/// normal outwards. Exact boundary distance: R(π/2 − θ), θ the polar angle from +z.
Mesh make_hemisphere(double radius_mm, const ShapeOptions& options = {});

/// Square [0, side]² in z = 0 on a jittered grid with random diagonals. Exact boundary distance:
/// distance to the nearest side.
Mesh make_square(double side_mm, const ShapeOptions& options = {});

/// Upper half of the ellipsoid x²/a² + y²/b² + z²/c² = 1 (z ≥ 0), bounded by the ellipse in z = 0,
/// normal outwards: a helmet-like dome.
Mesh make_dome(double a_mm, double b_mm, double c_mm, const ShapeOptions& options = {});

/// A flat two-lobed "peanut": the disk of radius R whose y coordinates are scaled by
/// s(x) = n + (1 − n)(x/R)², with n = neck_ratio, so its middle narrows to a neck of width 2·n·R.
/// Its boundary-distance contours split in two above about n·R: a surface that is not ω-simple.
Mesh make_peanut(double radius_mm, double neck_ratio, const ShapeOptions& options = {});

/// A flat three-lobed disk: radius R scaled by s(φ) = n + (1 − n)(1 + cos 3φ)/2, n = neck_ratio,
/// its lobes' tips at φ = 0°, 120°, 240° reaching R and its necks n·R. Round the centre (out to
/// twenty edges or R/2) the lobes fade into a plain disk scaled by (1 + n)/2, so that every face
/// keeps facing +z; the outline is exactly R·s(φ).
Mesh make_trefoil(double radius_mm, double neck_ratio, const ShapeOptions& options = {});

/// Flat annulus between radii inner_mm and outer_mm (z = 0, normal +z).
Mesh make_annulus(double outer_mm, double inner_mm, const ShapeOptions& options = {});

/// The square [0, side]² without its top-right quarter (an L of two side/2 × side arms).
Mesh make_l_shape(double side_mm, const ShapeOptions& options = {});

/// A flat shape cut from a jittered grid over [x0, x1] × [y0, y1]: the grid cells whose centre
/// satisfies `inside` (cells are added where the shape would otherwise touch itself at a single
/// vertex, so the result is always 2-manifold).
Mesh make_grid_region(double x0, double y0, double x1, double y1,
                      const std::function<bool(double, double)>& inside,
                      const ShapeOptions& options = {});

/// Two disks of radius lobe_mm, centres 2·half_distance_mm apart on the x axis, joined by a strip
/// of width neck_mm: a dumbbell.
Mesh make_dumbbell(double lobe_mm, double half_distance_mm, double neck_mm,
                   const ShapeOptions& options = {});

struct Hole {
  double x_mm = 0, y_mm = 0, radius_mm = 0;
};
/// Square plate [0, side]² with round holes (cells of the grid whose centre lies in a hole are
/// removed; cells are added to a hole where it would otherwise touch the plate at a single vertex).
Mesh make_plate_with_holes(double side_mm, const std::vector<Hole>& holes,
                           const ShapeOptions& options = {});

/// The embedded default working surface: a helmet-like dome of 255.2 × 342.0 × 169.7 mm, about the
/// paper's helmet (229.8 × 316.6 × 157.0 mm) grown by its channel depth l_m = 12.7 mm, with edges
/// of about W/8 = 2.5 mm (≈ 53k triangles, the size of the paper's helmet mesh).
Mesh make_default_dome();

}  // namespace spiralcool
