#include "core/mold/keep_outs.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/samples/shapes.h"

using namespace spiralcool;

TEST(KeepOuts, BoxAndCylinderLeaveNoPointWithinTheirReach) {
  // A flat plate with a box keep-out through its middle and a cylinder standing on it: every point
  // of every face left lies at least clearance + tube radius from each zone.
  const Mesh plate = make_square(200.0, {2.5, 0.25, 3});
  KeepOut box;
  box.kind = KeepOut::Kind::kBox;
  box.name = "keep-out 1";
  box.lo = Vec3(40, 80, -5);
  box.hi = Vec3(70, 120, 5);
  box.clearance_mm = 2;
  KeepOut cyl;
  cyl.name = "keep-out 2";
  cyl.at = Vec3(150, 150, 0);
  cyl.direction = Vec3(0, 0, 1);
  cyl.diameter_mm = 10;
  cyl.clearance_mm = 3;
  const double tube_radius = 6;
  const KeepOutCut cut = cut_keep_outs(plate, {box, cyl}, tube_radius);
  EXPECT_GT(cut.faces_per_zone[0], 0);
  EXPECT_GT(cut.faces_per_zone[1], 0);
  EXPECT_EQ(static_cast<size_t>(cut.removed_faces) + cut.mesh.n_faces(), plate.n_faces());
  for (auto f : cut.mesh.faces()) {
    const auto c = face_points(cut.mesh, f);
    // Corners and centre: distance is 1-Lipschitz, so these stand for the face.
    for (const Vec3& p : {c[0], c[1], c[2], Vec3((c[0] + c[1] + c[2]) / 3)}) {
      ASSERT_GE(distance_to_keep_out(box, p), box.clearance_mm + tube_radius);
      ASSERT_GE(distance_to_keep_out(cyl, p), cyl.clearance_mm + tube_radius);
    }
  }
  // Exact distances: inside a box 0; from a cylinder's axis, the radius less.
  EXPECT_EQ(distance_to_keep_out(box, Vec3(50, 100, 0)), 0.0);
  EXPECT_NEAR(distance_to_keep_out(box, Vec3(80, 100, 0)), 10.0, 1e-12);
  EXPECT_NEAR(distance_to_keep_out(cyl, Vec3(170, 150, 20)), 15.0, 1e-12);
  // The half-line starts at `at`, where the cylinder ends in a flat disk: below it on the axis,
  // the distance is to that disk.
  EXPECT_NEAR(distance_to_keep_out(cyl, Vec3(150, 150, -8)), 8.0, 1e-12);
}

TEST(KeepOuts, BadZonesAreRefused) {
  const Mesh plate = make_square(50.0, {5.0, 0.2, 3});
  KeepOut z;
  z.name = "ejector pin 1";
  z.direction = Vec3::Zero();
  z.diameter_mm = 6;
  EXPECT_THROW(cut_keep_outs(plate, {z}, 6), InputError);
  z.direction = Vec3::UnitZ();
  z.diameter_mm = 0;
  EXPECT_THROW(cut_keep_outs(plate, {z}, 6), InputError);
  KeepOut b;
  b.kind = KeepOut::Kind::kBox;
  b.name = "keep-out 1";
  b.lo = Vec3(10, 10, 10);
  b.hi = Vec3(5, 20, 20);
  EXPECT_THROW(cut_keep_outs(plate, {b}, 6), InputError);
}

TEST(KeepOuts, APinEndsInAFlatDiskAndRunsIntoOneHalf) {
  KeepOut pin;
  pin.at = Vec3(0, 0, 10);
  pin.direction = Vec3(0, 0, -2);  // into the core, need not be unit
  pin.diameter_mm = 6;
  // Beside the pin: radial distance to its surface.
  EXPECT_NEAR(distance_to_keep_out(pin, Vec3(10, 0, 0)), 7.0, 1e-12);
  // Straight above its end: the distance to the disk, not to a ball round `at`.
  EXPECT_NEAR(distance_to_keep_out(pin, Vec3(2, 0, 15)), 5.0, 1e-12);
  // Above and beside: to the disk's rim.
  EXPECT_NEAR(distance_to_keep_out(pin, Vec3(7, 0, 13)), 5.0, 1e-12);
  const Vec3 draw = Vec3::UnitZ();
  EXPECT_TRUE(keep_out_in_half(pin, draw, -1));
  EXPECT_FALSE(keep_out_in_half(pin, draw, +1));
  pin.direction = Vec3(1, 0, 0);  // in the parting plane: both halves
  EXPECT_TRUE(keep_out_in_half(pin, draw, -1) && keep_out_in_half(pin, draw, +1));
  KeepOut box;
  box.kind = KeepOut::Kind::kBox;
  EXPECT_TRUE(keep_out_in_half(box, draw, +1) && keep_out_in_half(box, draw, -1));
}

TEST(KeepOuts, APinIsCutWideEnoughForATurnRoundItToBend) {
  // A Ø 6 pin with clearance 3 and a 12 mm tube reaches 12 mm from its axis. A turn round it runs
  // the margin (10) outside the cut and bends at 39 at the tightest: the cut reaches 29 from the
  // axis, and a box keep-out is cut as before.
  const Mesh plate = make_square(200.0, {2.5, 0.25, 3});
  KeepOut pin;
  pin.name = "ejector pin 1";
  pin.at = Vec3(100, 100, 10);
  pin.direction = Vec3(0, 0, -1);
  pin.diameter_mm = 6;
  pin.clearance_mm = 3;
  KeepOut box;
  box.kind = KeepOut::Kind::kBox;
  box.name = "keep-out 1";
  box.lo = Vec3(10, 10, -5);
  box.hi = Vec3(30, 30, 5);
  KeepOutLayout layout;
  layout.bend_radius_mm = 39;
  layout.margin_mm = 10;
  const KeepOutCut plain = cut_keep_outs(plate, {pin, box}, 6.0);
  const KeepOutCut wide = cut_keep_outs(plate, {pin, box}, 6.0, layout);
  EXPECT_EQ(wide.faces_per_zone[1], plain.faces_per_zone[1]);
  auto nearest = [&](const Mesh& m) {
    double d = INFINITY;
    for (auto v : m.vertices()) d = std::min(d, (m.point(v) - pin.at).head<2>().norm());
    return d;
  };
  EXPECT_GE(nearest(plain.mesh), 12.0);
  EXPECT_LT(nearest(plain.mesh), 12.0 + 6.0);  // faces within reach + their size go
  EXPECT_GE(nearest(wide.mesh), 29.0);
  EXPECT_LT(nearest(wide.mesh), 29.0 + 6.0);
}

TEST(KeepOuts, AHoleTooSmallToBendRoundIsWidenedAndAWideOneIsNot) {
  // A plate 200 mm square with a Ø 20 hole at (50, 50) and a Ø 100 hole at (130, 130). A turn
  // round a hole runs the margin (10) outside its edge and bends at 39: the small hole is widened
  // to 29 from its centre, the wide one (radius 50) and the plate's outside stay.
  const Mesh plate = make_plate_with_holes(200.0, {{50, 50, 10}, {130, 130, 50}}, {2.5, 0.25, 3});
  KeepOutLayout layout;
  layout.bend_radius_mm = 39;
  layout.margin_mm = 10;
  const KeepOutCut cut = widen_small_holes(plate, layout);
  ASSERT_EQ(cut.faces_per_zone.size(), 1u);
  EXPECT_GT(cut.removed_area_mm2, 0.0);
  auto nearest = [](const Mesh& m, const Vec3& c) {
    double d = INFINITY;
    for (auto v : m.vertices()) d = std::min(d, (m.point(v) - c).norm());
    return d;
  };
  const Vec3 small(50, 50, 0), wide(130, 130, 0);
  EXPECT_GE(nearest(cut.mesh, small), 29.0);
  EXPECT_LT(nearest(cut.mesh, small), 29.0 + 4.0);  // faces with a corner inside go: an edge more
  EXPECT_NEAR(nearest(cut.mesh, wide), nearest(plate, wide), 1e-9);
  EXPECT_EQ(boundary_loop_count(cut.mesh), boundary_loop_count(plate));
  // Without a bend radius nothing goes.
  const KeepOutCut none = widen_small_holes(plate, KeepOutLayout());
  EXPECT_EQ(none.removed_faces, 0);
  EXPECT_EQ(none.mesh.n_faces(), plate.n_faces());
}
