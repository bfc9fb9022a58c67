#pragma once
/// \file tube_path.h
/// A tube's centre line as the bender sees it (contract.md, "LRA"): the start point, the
/// intersection points of consecutive straights, each with its centre-line radius (CLR), and the
/// end point; and its LRA table — straight, rotation, angle per bend — with the rebuild that turns
/// an LRA table back into points.

#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool {

/// XYZR: points[0] the start, points.back() the end, points[1 … n] the intersection points;
/// clr[i] the radius at points[i] (clr[0] and clr.back() unused, 0).
struct TubePath {
  std::vector<Vec3> points;
  std::vector<double> clr;
  size_t bends() const { return points.size() < 2 ? 0 : points.size() - 2; }
  /// Bends with a centre-line radius below min_clr.
  int bends_tighter_than(double min_clr) const {
    int n = 0;
    for (size_t i = 1; i <= bends(); ++i) n += clr[i] < min_clr;
    return n;
  }
};

/// One row of the LRA table: bend i (from 1) with the straight before it, the rotation of its plane
/// and its angle; the last row carries only `l` (bend = n + 1, r = a = clr = 0).
struct LraRow {
  int bend = 0;
  double l = 0;    ///< mm, tangent point to tangent point
  double r = 0;    ///< degrees, (−180, 180], right-hand about the travel direction; 0 on row 1
  double a = 0;    ///< degrees, (0, 180]
  double clr = 0;  ///< mm
};

struct LraTable {
  std::vector<LraRow> rows;    ///< n bends, then the last straight
  double cut_length_mm = 0;    ///< Σ l + Σ arc lengths
  double min_straight_mm = 0;  ///< smallest l
  double min_clr_mm = 0;       ///< smallest CLR (0 without bends)
};

/// tan(θ/2) of the turn θ at b between the straights a→b and b→c: a bend of radius r there has
/// tangent length r·tan(θ/2).
double half_turn_tan(const Vec3& a, const Vec3& b, const Vec3& c);

/// The LRA table of a path by the contract's formulas. \throw InputError for fewer than two
/// points, a non-finite coordinate, a zero-length segment, a straight reversal (180°: it has no
/// intersection point; split it into two 90° bends) or a negative straight (the tangent lengths of
/// neighbouring bends overlap), naming the point.
LraTable lra_from_path(const TubePath& path);

/// The path of an LRA table, rebuilt alone: from the origin heading +X with the first bend plane's
/// normal +Z; each row advances by its straight and tangent lengths, rotates the bend normal about
/// the heading by r, then turns the heading by a about that normal.
TubePath path_from_lra(const LraTable& table);

/// Largest distance between corresponding points after the best proper rigid motion (rotation and
/// translation, never a reflection; Kabsch): how far an LRA rebuild is from the original.
double rigid_residual(const std::vector<Vec3>& a, const std::vector<Vec3>& b);

}  // namespace spiralcool
