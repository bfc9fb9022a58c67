#include "core/mold/crease_split.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mold/mold_halves.h"
#include "core/mold/offset_surface.h"
#include "core/samples/parts.h"
#include "core/samples/shapes.h"

using namespace spiralcool;

namespace {

/// The embedded box's cavity surface at l_m = 10: its top and walls joined by the offset of the
/// top edge, a quarter cylinder of radius 10.
const Mesh& box_cavity() {
  static const Mesh m = [] {
    const Mesh part = make_embedded_part("box");
    OffsetOptions oo;
    oo.distance_mm = 10.0;
    oo.voxel_mm = 2.5;
    const OffsetResult off = offset_surface(part, oo);
    MoldHalvesOptions ho;
    ho.parting_clearance_mm = 10.0;
    return split_mold_halves(off.mesh, part, ho).cavity.mesh;
  }();
  return m;
}

double facing(const Mesh& m, OpenMesh::FaceHandle f) {
  return std::abs(face_normal(m, f).dot(Vec3::UnitZ()));
}

}  // namespace

TEST(CreaseSplit, ABoxsCavityComesApartAlongItsTopEdgeIntoTheTopAndTheWalls) {
  CreaseSplitOptions o;
  o.bend_radius_mm = 30.0;  // a 10 mm tube; the edge turns at radius 10
  const CreaseSplit s = split_at_creases(box_cavity(), o);
  ASSERT_EQ(s.pieces.size(), 2u);
  // One piece faces up everywhere (within the 45° of the cut), the other sideways.
  int up = 0, side = 0;
  for (const Mesh& p : s.pieces) {
    int faces_up = 0;
    for (auto f : p.faces()) faces_up += facing(p, f) >= std::cos(M_PI / 4) - 1e-9;
    if (faces_up == static_cast<int>(p.n_faces())) ++up;
    if (faces_up == 0) ++side;
  }
  EXPECT_EQ(up, 1);
  EXPECT_EQ(side, 1);
  // The cut runs round the top: 2 (160 + 110) mm on the part, out by 10 sin 45° at the offset,
  // with the vertical edges' quarter circles at the corners.
  const double around = 2 * (160 + 110) + 2 * M_PI * 10 * std::sin(M_PI / 4);
  EXPECT_NEAR(s.cut_length_mm, around, 0.1 * around);
  EXPECT_NEAR(s.tight_line_mm, s.line_length_mm, 1e-9);
}

TEST(CreaseSplit, ADomeAndAnEdgeLooserThanTheBenderStayWhole) {
  // A hemisphere of radius 100 turns from top to side at radius 100: looser than 36.
  CreaseSplitOptions o;
  o.bend_radius_mm = 36.0;
  const CreaseSplit dome = split_at_creases(make_hemisphere(100.0, {3.0, 0.2, 3}), o);
  EXPECT_EQ(dome.pieces.size(), 1u);
  EXPECT_GT(dome.line_length_mm, 0.9 * 2 * M_PI * 100 * std::sin(M_PI / 4));
  EXPECT_DOUBLE_EQ(dome.cut_length_mm, 0.0);
  // The box's top edge is looser than a bender of radius 8; without a radius nothing is cut.
  o.bend_radius_mm = 8.0;
  EXPECT_EQ(split_at_creases(box_cavity(), o).pieces.size(), 1u);
  o.bend_radius_mm = 0;
  EXPECT_EQ(split_at_creases(box_cavity(), o).pieces.size(), 1u);
}
