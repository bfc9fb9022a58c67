#include "step/tube_solid.h"

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRepOffsetAPI_MakePipe.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <GProp_GProps.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <ShapeFix_Shape.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <gp_Ax2.hxx>
#include <gp_Circ.hxx>
#include <gp_Pln.hxx>

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace spiralcool {

namespace {

constexpr double kPi = 3.14159265358979323846;
/// Straights and arcs shorter than this are left out of the centre line: two bends back to back
/// meet at a tangent point, and OpenCASCADE refuses an edge of zero length.
constexpr double kMinPieceMm = 1e-3;
/// The profile's seam is turned this far from the first straight's reference direction, so that
/// it lies on no view plane of a drawing (occt-notes.md: a seam on a silhouette confuses the
/// hidden-line removal).
constexpr double kSeamTurnDeg = 37.0;
/// A solid whose volume differs more than this from π(r_o² − r_i²)·L was swept wrong.
constexpr double kVolumeTolerance = 0.005;

gp_Pnt pnt(const Vec3& p) {
  return gp_Pnt(p.x(), p.y(), p.z());
}
gp_Vec gvec(const Vec3& v) {
  return gp_Vec(v.x(), v.y(), v.z());
}

/// One piece of the exact centre line: a straight a→b, or an arc a→b leaving a along `tangent`.
struct Piece {
  Vec3 a, b, tangent;
  bool arc = false;
  double length = 0;
};

/// The straights and arcs of a path, from its start to its end, by the contract's LRA formulas.
std::vector<Piece> centre_line_pieces(const TubePath& path) {
  (void)lra_from_path(path);  // refuses what has no centre line, naming the point
  std::vector<Piece> pieces;
  const size_t n = path.points.size();
  Vec3 from = path.points[0];
  for (size_t i = 1; i + 1 < n; ++i) {
    const Vec3 u = (path.points[i] - path.points[i - 1]).normalized();
    const Vec3 v = (path.points[i + 1] - path.points[i]).normalized();
    const double theta = std::acos(std::clamp(u.dot(v), -1.0, 1.0));
    const double t =
        path.clr[i] * half_turn_tan(path.points[i - 1], path.points[i], path.points[i + 1]);
    const Vec3 in = path.points[i] - t * u, out = path.points[i] + t * v;
    // Every piece starts exactly where the one before ended: a straight left out (bends back to
    // back, meeting within rounding) leaves the next arc to start at the last end, else the wire
    // would not join within OpenCASCADE's 1e-7 mm.
    if ((in - from).norm() >= kMinPieceMm) {
      pieces.push_back({from, in, u, false, (in - from).norm()});
      from = in;
    }
    const double arc = path.clr[i] * theta;
    if (arc >= kMinPieceMm) {
      pieces.push_back({from, out, u, true, arc});
      from = out;
    }  // else no turn here to speak of: the straight runs on
  }
  if ((path.points.back() - from).norm() >= kMinPieceMm || pieces.empty())
    pieces.push_back({from, path.points.back(), (path.points.back() - from).normalized(), false,
                      (path.points.back() - from).norm()});
  return pieces;
}

/// The centre line as one G1 wire of lines and circle arcs. Pieces share their end vertices, so
/// the wire is connected exactly. \throw Error naming the piece OpenCASCADE refused.
TopoDS_Wire centre_line_wire(const std::vector<Piece>& pieces) {
  BRepBuilderAPI_MakeWire wire;
  for (size_t k = 0; k < pieces.size(); ++k) {
    const Piece& p = pieces[k];
    TopoDS_Edge edge;
    if (p.arc) {
      GC_MakeArcOfCircle arc(pnt(p.a), gvec(p.tangent), pnt(p.b));
      if (!arc.IsDone()) throw Error("arc " + std::to_string(k + 1) + " cannot be made");
      BRepBuilderAPI_MakeEdge e(arc.Value());
      if (!e.IsDone()) throw Error("arc " + std::to_string(k + 1) + " gives no edge");
      edge = e.Edge();
    } else {
      BRepBuilderAPI_MakeEdge e(pnt(p.a), pnt(p.b));
      if (!e.IsDone()) throw Error("straight " + std::to_string(k + 1) + " gives no edge");
      edge = e.Edge();
    }
    wire.Add(edge);
    if (!wire.IsDone())
      throw Error("piece " + std::to_string(k + 1) + " does not join the one before");
  }
  return wire.Wire();
}

/// A circle of radius r in the plane through p square to `axis`, its seam turned kSeamTurnDeg
/// from a reference direction.
TopoDS_Wire circle_wire(const Vec3& p, const Vec3& axis, double r) {
  const Vec3 ref = std::abs(axis.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  const Vec3 x0 = axis.cross(ref).normalized(), y0 = axis.cross(x0);
  const double a = kSeamTurnDeg * kPi / 180.0;
  const Vec3 x = std::cos(a) * x0 + std::sin(a) * y0;
  const gp_Circ c(gp_Ax2(pnt(p), gp_Dir(gvec(axis)), gp_Dir(gvec(x))), r);
  return BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(c).Edge()).Wire();
}

/// The profile at the start: an annulus (tube) or a disk (inner radius 0: the bore).
TopoDS_Face profile(const Vec3& p, const Vec3& axis, double r_outer, double r_inner) {
  const gp_Pln plane(pnt(p), gp_Dir(gvec(axis)));
  BRepBuilderAPI_MakeFace face(plane, circle_wire(p, axis, r_outer), Standard_True);
  if (r_inner > 0) face.Add(TopoDS::Wire(circle_wire(p, axis, r_inner).Reversed()));
  if (!face.IsDone()) throw Error("its profile cannot be made");
  return face.Face();
}

/// Sweeps one solid along the wire and checks it: valid, and its volume within kVolumeTolerance
/// of the exact one. \throw Error saying what went wrong.
TopoDS_Shape sweep(const TopoDS_Wire& spine, const TopoDS_Face& face, double exact,
                   double& measured) {
  BRepOffsetAPI_MakePipe pipe(spine, face);
  pipe.Build();
  if (!pipe.IsDone()) throw Error("OpenCASCADE rejects its sweep");
  TopoDS_Shape s = pipe.Shape();
  TopoDS_Shape solid;
  for (TopExp_Explorer e(s, TopAbs_SOLID); e.More(); e.Next()) {
    if (!solid.IsNull()) throw Error("its sweep gives more than one solid");
    solid = e.Current();
  }
  if (solid.IsNull()) throw Error("its sweep gives no solid");
  // Two arcs back to back in different planes (a helix's fit) can leave a pcurve of the second
  // torus face off its edge (BRepCheck: InvalidCurveOnSurface). ShapeFix re-fits the pcurves;
  // the result must still pass the analyzer and the volume below.
  if (!BRepCheck_Analyzer(solid).IsValid()) {
    ShapeFix_Shape fix(solid);
    fix.Perform();
    solid = fix.Shape();
  }
  if (!BRepCheck_Analyzer(solid).IsValid()) throw Error("its swept solid is not valid");
  const double v = measured = volume(solid);
  if (!(std::abs(v - exact) <= kVolumeTolerance * exact))
    throw Error("its swept solid has volume " + std::to_string(v) + " mm^3, not " +
                std::to_string(exact));
  return solid;
}

}  // namespace

double volume(const TopoDS_Shape& s) {
  GProp_GProps g;
  BRepGProp::VolumeProperties(s, g);
  return g.Mass();
}

double exact_centre_line_length(const TubePath& path) {
  double length = 0;
  for (const Piece& p : centre_line_pieces(path)) length += p.length;
  return length;
}

TubeSolids make_tube_solids(const TubePath& path, double od_mm, double wall_mm, bool tube,
                            bool bore) {
  TubeSolids out;
  const double ro = 0.5 * od_mm, ri = ro - wall_mm;
  const std::vector<Piece> pieces = centre_line_pieces(path);
  for (const Piece& p : pieces) out.centre_line_mm += p.length;
  out.tube_exact_mm3 = kPi * (ro * ro - ri * ri) * out.centre_line_mm;
  out.bore_exact_mm3 = kPi * ro * ro * out.centre_line_mm;
  // A bend at or inside the tube's outer radius folds the sweep onto itself, which
  // BRepCheck_Analyzer does not see (occt-notes.md): refused here.
  for (size_t i = 1; i <= path.bends(); ++i)
    if (path.clr[i] <= ro)
      throw Error("bend " + std::to_string(i) + " has a radius of " + std::to_string(path.clr[i]) +
                  " mm, not more than the tube's outer radius");
  if (!(ri > 0)) throw Error("its wall leaves no bore");
  out.centre_line = centre_line_wire(pieces);
  const Vec3 start = pieces.front().a;
  const Vec3 axis = (pieces.front().b - pieces.front().a).normalized();
  if (tube)
    out.tube =
        sweep(out.centre_line, profile(start, axis, ro, ri), out.tube_exact_mm3, out.tube_mm3);
  if (bore)
    out.bore =
        sweep(out.centre_line, profile(start, axis, ro, 0), out.bore_exact_mm3, out.bore_mm3);
  return out;
}

}  // namespace spiralcool
