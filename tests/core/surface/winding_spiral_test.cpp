#include "core/surface/winding_spiral.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry.h"
#include "core/mesh/closest_point.h"
#include "core/samples/shapes.h"
#include "core/surface/axis_quality.h"
#include "core/surface/boundary_distance.h"

using namespace spiralcool;

namespace {

/// The field interpolated at a spiral point, with the seam's jump of the point's face.
double field_at(const Mesh& mesh, const WindingField& w, const std::vector<double>& u,
                const SurfacePoint& p, double W) {
  double F = 0;
  int c = 0;
  for (auto v : mesh.fv_range(mesh.face_handle(p.face))) {
    F += p.barycentric[c] * (u[v.idx()] - W * w.at(mesh, p.face, c));
    ++c;
  }
  return F;
}

}  // namespace

TEST(WindingSpiral, FieldOnADiskIsTheAngle) {
  // On a disk, u = R − r and its gradient lines are the radii: θ constant along them and winding
  // once is the polar angle / 2π, measured from the seam.
  const double R = 100;
  const Mesh disk = make_disk(R, {2.5, 0.3, 3});
  const auto u = boundary_distance(disk).distance;
  const WindingField w = winding_field(disk, u);
  const Vec3 foot = disk.point(disk.vertex_handle(w.seam.front()));
  const double phi0 = std::atan2(foot.y(), foot.x());
  double worst = 0;
  for (auto v : disk.vertices()) {
    const Vec3& p = disk.point(v);
    if (p.head<2>().norm() < 0.2 * R || v.idx() == w.peak) continue;
    double expected = (std::atan2(p.y(), p.x()) - phi0) / (2 * M_PI);
    expected -= std::floor(expected);
    double err = std::abs(w.theta[v.idx()] - expected);
    err = std::min(err, 1.0 - err);  // the seam: 0 and 1 are the same angle
    worst = std::max(worst, err);
  }
  EXPECT_LT(worst, 0.02);
}

TEST(WindingSpiral, DiskSpiralIsALevelSetOnTheSurface) {
  const double W = 20;
  const Mesh disk = make_disk(100.0, {2.5, 0.3, 3});
  const auto u = boundary_distance(disk).distance;
  SpiralOptions o;
  o.pitch_mm = W;
  const SpiralResult s = winding_spiral(disk, u, o);
  const WindingField w = winding_field(disk, u, {0.05, 0.25 * W, true});
  ASSERT_GE(s.turns(), 4);
  EXPECT_EQ(s.drag_failures, 0);
  EXPECT_NEAR(s.bdm.front(), 0.5 * W, 1e-9);  // inlet on u = m
  // Every point lies on u − W·θ ≡ F(inlet) (mod W): one level set, turn after turn.
  const double F0 = field_at(disk, w, u, s.points.front(), W);
  for (size_t i = 0; i < s.points.size(); ++i) {
    const double F = field_at(disk, w, u, s.points[i], W);
    const double k = std::round((F - F0) / W);
    ASSERT_NEAR(F - F0, k * W, 1e-6) << "point " << i;
  }
  // On the mesh, by an independent closest-point query, and never crossing itself.
  const auto axis = positions(s.points);
  const auto dist = distance_to_mesh(disk, axis);
  for (size_t i = 0; i < dist.size(); ++i) ASSERT_LT(dist[i], 1e-9 * 200) << "point " << i;
  EXPECT_GT(min_nonadjacent_distance(axis), 1e-3);
  // Evenly spaced, and the middle reached.
  const auto spacing = neighbour_spacing(axis, s.bdm, W);
  EXPECT_GE(spacing_share_within(axis, spacing, W, 0.1), 0.95);
  EXPECT_GT(s.bdm.back(), 100.0 - 2.0);
  EXPECT_EQ(s.end, SpiralEnd::kPeak);
}

TEST(WindingSpiral, LShapeKeepsTurnsAPitchApart) {
  // The L's contours are not scaled copies of each other (§3's fractions drift there: 76 % of the
  // length within W ± 10 %); a winding field carried along the gradient lines keeps them parallel.
  const double W = 20;
  const Mesh l = make_l_shape(200.0, {2.5, 0.25, 9});
  const auto u = boundary_distance(l).distance;
  SpiralOptions o;
  o.pitch_mm = W;
  WindingFieldOptions wo;
  wo.fix_boundary = false;
  const SpiralResult s = winding_spiral(l, u, o, wo);
  ASSERT_GE(s.turns(), 2);
  const auto axis = positions(s.points);
  const auto spacing = neighbour_spacing(axis, s.bdm, W);
  const double share = spacing_share_within(axis, spacing, W, 0.1);
  ::testing::Test::RecordProperty("l_spacing_share", std::to_string(share));
  EXPECT_GE(share, 0.95);
  EXPECT_GT(min_nonadjacent_distance(axis), 1e-3);
}

TEST(WindingSpiral, MinimumRadiusDropsTightTurns) {
  const double W = 20;
  const Mesh disk = make_disk(100.0, {2.5, 0.3, 3});
  const auto u = boundary_distance(disk).distance;
  SpiralOptions o;
  o.pitch_mm = W;
  o.bend_radius_mm = 35.0;
  const SpiralResult s = winding_spiral(disk, u, o);
  EXPECT_EQ(s.end, SpiralEnd::kMinRadius);
  EXPECT_GE(s.min_turn_radius_mm, 35.0);
  // The area left inside is the disk's inside the last kept turn's end: at least π·35² less the
  // half pitch the spiral climbs in a turn.
  EXPECT_GT(s.area_inside_mm2, M_PI * 25.0 * 25.0);
}

TEST(WindingSpiral, SameInputSameOutput) {
  const Mesh disk = make_disk(60.0, {2.5, 0.3, 5});
  const auto u = boundary_distance(disk).distance;
  SpiralOptions o;
  o.pitch_mm = 12;
  const auto a = winding_spiral(disk, u, o), b = winding_spiral(disk, u, o);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i)
    ASSERT_EQ(a.points[i].position, b.points[i].position);
}
