#include "step/tube_views.h"

#include <tbb/parallel_for.h>
#include <BRepAdaptor_Curve.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepLib.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_TangentialDeflection.hxx>
#include <HLRAlgo_Projector.hxx>
#include <HLRBRep_Algo.hxx>
#include <HLRBRep_HLRToShape.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <gp_Ax2.hxx>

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
      Handle(HLRBRep_Algo) algo = new HLRBRep_Algo;
      algo->Add(solid);
      const gp_Ax2 frame(gp_Pnt(0, 0, 0),
                         gp_Dir(v.toward_viewer.x(), v.toward_viewer.y(), v.toward_viewer.z()),
                         gp_Dir(v.right.x(), v.right.y(), v.right.z()));
      algo->Projector(HLRAlgo_Projector(frame));
      algo->Update();
      algo->Hide();
      HLRBRep_HLRToShape shapes(algo);
      HiddenLineView& view = lines[job];
      add_edges(shapes.VCompound(), options, view.visible);
      add_edges(shapes.OutLineVCompound(), options, view.visible);
      add_edges(shapes.Rg1LineVCompound(), options, view.smooth);
      add_edges(shapes.HCompound(), options, view.hidden);
      add_edges(shapes.OutLineHCompound(), options, view.hidden);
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
