#include "step/tube_views.h"

#include <tbb/parallel_for.h>
#include <BRepAdaptor_Curve.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_TangentialDeflection.hxx>
#include <HLRAlgo_Projector.hxx>
#include <HLRBRep_PolyAlgo.hxx>
#include <HLRBRep_PolyHLRToShape.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <algorithm>
#include <cmath>
#include <gp_Ax2.hxx>
#include <map>
#include <tuple>

#include "core/errors.h"
#include "step/muted_messenger.h"
#include "step/tube_solid.h"

namespace spiralcool {

namespace {

/// The sweep's seams run the tube's length. Marked CN (as smooth as the faces they lie in), the
/// hidden-line removal leaves them out of the smooth lines instead of drawing a line along the
/// tube (occt-notes.md). The edges where a torus meets a cylinder are marked G1.
void encode_smoothness(const TopoDS_Shape& shape) {
  BRepLib::EncodeRegularity(shape);
  BRep_Builder b;
  for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) {
    const TopoDS_Face& face = TopoDS::Face(f.Current());
    for (TopExp_Explorer e(face, TopAbs_EDGE); e.More(); e.Next()) {
      const TopoDS_Edge& edge = TopoDS::Edge(e.Current());
      if (BRep_Tool::IsClosed(edge, face)) b.Continuity(edge, face, face, GeomAbs_CN);
    }
  }
}

/// The edges of one result compound as 2D pieces. The mesh-based removal gives one straight
/// edge per mesh segment; curved edges (none today) are discretised all the same.
void add_edges(const TopoDS_Shape& compound, const HiddenLineOptions& o,
               std::vector<Polyline2>& out) {
  if (compound.IsNull()) return;
  for (TopExp_Explorer e(compound, TopAbs_EDGE); e.More(); e.Next()) {
    const BRepAdaptor_Curve curve(TopoDS::Edge(e.Current()));
    const GCPnts_TangentialDeflection points(curve, o.angle_rad, o.deflection_mm);
    Polyline2 line;
    for (int i = 1; i <= points.NbPoints(); ++i) {
      const gp_Pnt p = points.Value(i);
      line.emplace_back(p.X(), p.Y());
    }
    if (line.size() >= 2) out.push_back(std::move(line));
  }
}

}  // namespace

std::vector<Polyline2> chain_polylines(std::vector<Polyline2> pieces, double tolerance_mm) {
  if (!(tolerance_mm > 0) || !std::isfinite(tolerance_mm))
    throw Error("chain_polylines: tolerance " + std::to_string(tolerance_mm) + " mm; must be > 0");
  for (const Polyline2& l : pieces)
    for (const Eigen::Vector2d& p : l)
      if (!p.allFinite()) throw Error("chain_polylines: a point is not finite");
  // Ends are matched on a grid of the tolerance: an end looks in its own cell and the eight
  // round it, so two ends closer than the tolerance always meet whatever cell each falls in.
  using Cell = std::pair<long long, long long>;
  auto cell = [&](const Eigen::Vector2d& p) {
    return Cell(std::llround(std::floor(p.x() / tolerance_mm)),
                std::llround(std::floor(p.y() / tolerance_mm)));
  };
  std::vector<Polyline2> out;
  pieces.erase(
      std::remove_if(pieces.begin(), pieces.end(), [](const Polyline2& l) { return l.size() < 2; }),
      pieces.end());
  const size_t n = pieces.size();
  // End k of piece i is 2i + k (0: front, 1: back). std::map keeps the walk's order independent of
  // hashing.
  std::map<Cell, std::vector<size_t>> ends;
  auto end_point = [&](size_t e) -> const Eigen::Vector2d& {
    const Polyline2& l = pieces[e / 2];
    return e % 2 ? l.back() : l.front();
  };
  for (size_t e = 0; e < 2 * n; ++e) ends[cell(end_point(e))].push_back(e);
  auto partners = [&](size_t e) {
    std::vector<size_t> found;
    const Cell c = cell(end_point(e));
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        auto it = ends.find(Cell(c.first + dx, c.second + dy));
        if (it == ends.end()) continue;
        for (size_t f : it->second)
          if (f / 2 != e / 2 && (end_point(f) - end_point(e)).norm() <= tolerance_mm)
            found.push_back(f);
      }
    std::sort(found.begin(), found.end());
    return found;
  };
  // An end joins on only where exactly two ends meet: at a branch (three or more) or a lone end
  // the chain stops, so a dash pattern restarts only where the line does.
  std::vector<size_t> degree(2 * n);
  for (size_t e = 0; e < 2 * n; ++e) degree[e] = partners(e).size() + 1;
  std::vector<char> used(n, 0);
  auto walk = [&](size_t first_end) {
    // Start at first_end's piece, running away from first_end.
    size_t i = first_end / 2;
    Polyline2 line = pieces[i];
    if (first_end % 2 == 1) std::reverse(line.begin(), line.end());
    used[i] = 1;
    size_t at = 2 * i + (first_end % 2 == 0 ? 1 : 0);  // the end the line now stops at
    while (degree[at] == 2) {
      const std::vector<size_t> next = partners(at);
      const size_t f = next.front();
      // Both ends must see only each other (closeness within a tolerance is not transitive).
      if (used[f / 2] || degree[f] != 2) break;
      const size_t j = f / 2;
      used[j] = 1;
      Polyline2 piece = pieces[j];
      if (f % 2 == 1) std::reverse(piece.begin(), piece.end());
      line.insert(line.end(), piece.begin() + 1, piece.end());
      at = 2 * j + (f % 2 == 0 ? 1 : 0);
    }
    out.push_back(std::move(line));
  };
  // Open chains first, from their lone or branching ends, then the closed loops left.
  for (size_t e = 0; e < 2 * n; ++e)
    if (!used[e / 2] && degree[e] != 2) walk(e);
  for (size_t i = 0; i < n; ++i)
    if (!used[i]) walk(2 * i);
  return out;
}

std::vector<TubeViews> tube_views(const std::vector<ViewedTube>& tubes,
                                  const std::vector<ViewAxes>& views,
                                  const HiddenLineOptions& options) {
  const MutedMessenger muted;  // once, outside the threads: the messenger is process-wide
  const size_t nv = views.size();
  std::vector<TubeViews> out(tubes.size());
  // The solid of each tube's OD, once per tube: it looks the same from outside, and without the
  // bore's faces (all hidden, inside the wall) the removal has half the faces to compare.
  std::vector<TopoDS_Shape> solids(tubes.size());
  std::vector<std::string> made(tubes.size());
  tbb::parallel_for(size_t(0), tubes.size(), [&](size_t i) {
    try {
      solids[i] =
          make_tube_solids(tubes[i].path, tubes[i].od_mm, tubes[i].wall_mm, false, true).bore;
    } catch (const Standard_Failure& e) {
      made[i] = std::string("OpenCASCADE failed: ") + e.GetMessageString();
    } catch (const Error& e) {
      made[i] = e.what();
    }
  });
  std::vector<HiddenLineView> lines(tubes.size() * nv);
  std::vector<std::string> problems(tubes.size() * nv);
  tbb::parallel_for(size_t(0), lines.size(), [&](size_t job) {
    const size_t i = job / nv;
    const ViewAxes& v = views[job % nv];
    if (!made[i].empty()) {
      problems[job] = made[i];
      return;
    }
    try {
      // Each view works on a copy of its own: the removal is not known to leave the shapes it
      // reads untouched, and views run side by side.
      const TopoDS_Shape solid = BRepBuilderAPI_Copy(solids[i], Standard_True).Shape();
      encode_smoothness(solid);
      // The mesh-based removal (HLRBRep_PolyAlgo), not the exact one: the exact outline tracer
      // (Contap) did not end on a real tube, a phone cover's ring seen from the side, and its cost
      // grows with overlapping turns. The mesh's chords lie within mesh_deflection_mm of the
      // tube; at the drawings' scales that is below a line's width.
      BRepMesh_IncrementalMesh mesh(solid, options.mesh_deflection_mm, Standard_False,
                                    options.mesh_angle_rad, Standard_False);
      Handle(HLRBRep_PolyAlgo) algo = new HLRBRep_PolyAlgo;
      algo->Load(solid);
      const gp_Ax2 frame(gp_Pnt(0, 0, 0),
                         gp_Dir(v.toward_viewer.x(), v.toward_viewer.y(), v.toward_viewer.z()),
                         gp_Dir(v.right.x(), v.right.y(), v.right.z()));
      algo->Projector(HLRAlgo_Projector(frame));
      algo->Update();
      HLRBRep_PolyHLRToShape shapes;
      shapes.Update(algo);
      HiddenLineView& view = lines[job];
      std::vector<Polyline2> visible, smooth, hidden;
      add_edges(shapes.VCompound(), options, visible);
      add_edges(shapes.OutLineVCompound(), options, visible);
      add_edges(shapes.Rg1LineVCompound(), options, smooth);
      add_edges(shapes.HCompound(), options, hidden);
      add_edges(shapes.OutLineHCompound(), options, hidden);
      // Neighbouring pieces share their mesh node; 0.1 µm only absorbs its rounding.
      const double tol = 1e-4;
      view.visible = chain_polylines(std::move(visible), tol);
      view.smooth = chain_polylines(std::move(smooth), tol);
      view.hidden = chain_polylines(std::move(hidden), tol);
    } catch (const Standard_Failure& e) {
      problems[job] =
          std::string("OpenCASCADE's hidden-line removal failed: ") + e.GetMessageString();
    } catch (const Error& e) {
      problems[job] = e.what();
    }
  });
  for (size_t i = 0; i < tubes.size(); ++i) {
    for (size_t k = 0; k < nv; ++k)
      if (!problems[i * nv + k].empty() && out[i].problem.empty())
        out[i].problem = problems[i * nv + k];
    if (out[i].problem.empty())
      for (size_t k = 0; k < nv; ++k) out[i].views.push_back(std::move(lines[i * nv + k]));
  }
  return out;
}

}  // namespace spiralcool
