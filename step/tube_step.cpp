#include "step/tube_step.h"

#include <APIHeaderSection_MakeHeader.hxx>
#include <BOPAlgo_ArgumentAnalyzer.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRepOffsetAPI_MakePipe.hxx>
#include <BRep_Builder.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <GProp_GProps.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESBasic_Name.hxx>
#include <IGESCAFControl_Reader.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <STEPControl_Controller.hxx>
#include <STEPControl_Writer.hxx>
#include <ShapeAnalysis_FreeBounds.hxx>
#include <ShapeFix_Shape.hxx>
#include <Standard_Failure.hxx>
#include <StepData_StepModel.hxx>
#include <TColStd_HSequenceOfTransient.hxx>
#include <TCollection_ExtendedString.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TDF_Label.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_HSequenceOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Wire.hxx>
#include <TransferBRep.hxx>
#include <TransferBRep_ShapeMapper.hxx>
#include <Transfer_FinderProcess.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <gp_Ax2.hxx>
#include <gp_Circ.hxx>
#include <gp_Pln.hxx>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <tuple>

#include "core/errors.h"
#include "step/muted_messenger.h"

namespace spiralcool {

namespace {

constexpr double kPi = 3.14159265358979323846;
/// Straights and arcs shorter than this are left out of the centre line: two bends back to back
/// meet at a tangent point, and OpenCASCADE refuses an edge of zero length.
constexpr double kMinPieceMm = 1e-3;
/// The profile's seam is turned this far from the first straight's reference direction, so that
/// it lies on no view plane of a drawing (occt-notes.md: a seam on a silhouette confuses the
/// exact hidden-line removal).
constexpr double kSeamTurnDeg = 37.0;
/// A solid whose volume differs more than this from π(r_o² − r_i²)·L was swept wrong.
constexpr double kVolumeTolerance = 0.005;

/// Fixed header fields: a date or a file path in a header would make every rerun differ.
constexpr const char* kFixedTimeStamp = "2000-01-01T00:00:00";
constexpr const char* kFixedIgesDate = "20000101.000000";

/// Interface_Static is process-wide: one translator at a time.
std::mutex& translator_mutex() {
  static std::mutex m;
  return m;
}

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

double volume(const TopoDS_Shape& s) {
  GProp_GProps g;
  BRepGProp::VolumeProperties(s, g);
  return g.Mass();
}

/// Sweeps one solid along the wire and checks it: valid, and its volume within kVolumeTolerance
/// of the exact one. \throw Error saying what went wrong.
TopoDS_Shape sweep(const TopoDS_Wire& spine, const TopoDS_Face& face, double exact) {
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
  const double v = volume(solid);
  if (!(std::abs(v - exact) <= kVolumeTolerance * exact))
    throw Error("its swept solid has volume " + std::to_string(v) + " mm^3, not " +
                std::to_string(exact));
  return solid;
}

/// The names a shape carries: one XCAF document, every shape a free, named label.
class NamedShapes {
 public:
  NamedShapes() {
    XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc_);
    tool_ = XCAFDoc_DocumentTool::ShapeTool(doc_->Main());
  }
  ~NamedShapes() { XCAFApp_Application::GetApplication()->Close(doc_); }
  NamedShapes(const NamedShapes&) = delete;
  NamedShapes& operator=(const NamedShapes&) = delete;

  void add(const TopoDS_Shape& shape, const std::string& name) {
    const TDF_Label label = tool_->AddShape(shape, Standard_False);
    TDataStd_Name::Set(label, TCollection_ExtendedString(name.c_str(), Standard_True));
    shapes_.emplace_back(shape, name);
  }
  const Handle(TDocStd_Document) & doc() const { return doc_; }
  const std::vector<std::pair<TopoDS_Shape, std::string>>& shapes() const { return shapes_; }
  bool empty() const { return shapes_.empty(); }

 private:
  std::vector<std::pair<TopoDS_Shape, std::string>> shapes_;
  Handle(TDocStd_Document) doc_;
  Handle(XCAFDoc_ShapeTool) tool_;
};

void write_step(const NamedShapes& shapes, const std::filesystem::path& path,
                const StepExportOptions& o, const char* description) {
  STEPControl_Controller::Init();
  Interface_Static::SetCVal("write.step.schema", "AP214IS");
  Interface_Static::SetCVal("write.step.unit", "MM");
  Interface_Static::SetIVal("write.surfacecurve.mode", 1);
  STEPCAFControl_Writer writer;
  writer.SetNameMode(Standard_True);
  writer.SetColorMode(Standard_False);
  writer.SetLayerMode(Standard_False);
  if (!writer.Transfer(shapes.doc(), STEPControl_AsIs))
    throw Error(path.filename().string() + ": OpenCASCADE cannot translate the shapes to STEP");
  APIHeaderSection_MakeHeader header(writer.ChangeWriter().Model());
  header.SetName(new TCollection_HAsciiString(path.filename().string().c_str()));
  header.SetTimeStamp(new TCollection_HAsciiString(kFixedTimeStamp));
  header.SetAuthorValue(1, new TCollection_HAsciiString(""));
  header.SetOrganizationValue(1, new TCollection_HAsciiString(""));
  header.SetOriginatingSystem(new TCollection_HAsciiString(o.system.c_str()));
  header.SetPreprocessorVersion(new TCollection_HAsciiString(o.system.c_str()));
  header.SetAuthorisation(new TCollection_HAsciiString(""));
  const std::string what = std::string(description) + (o.part.empty() ? "" : " for " + o.part);
  header.SetDescriptionValue(1, new TCollection_HAsciiString(what.c_str()));
  if (writer.Write(path.string().c_str()) != IFSelect_RetDone)
    throw Error(path.string() + ": cannot be written");
}

/// IGES without XCAF: IGESCAFControl_Writer attaches the names in the order of a map keyed by
/// shape addresses, so two runs wrote them in different orders. Here each curve is added in
/// order and named by an IGES 406 form 15 (name) property and its 8-character label.
void write_iges(const NamedShapes& shapes, const std::filesystem::path& path,
                const StepExportOptions& o) {
  IGESControl_Controller::Init();
  Interface_Static::SetCVal("write.iges.unit", "MM");
  Interface_Static::SetIVal("write.iges.brep.mode", 0);
  IGESControl_Writer writer("MM", 0);
  for (const auto& [shape, name] : shapes.shapes()) {
    if (!writer.AddShape(shape))
      throw Error(path.filename().string() + ": OpenCASCADE cannot translate " + name + " to IGES");
    Handle(IGESData_IGESEntity) entity;
    if (!writer.TransferProcess()->FindTypedTransient(
            TransferBRep::ShapeMapper(writer.TransferProcess(), shape),
            STANDARD_TYPE(IGESData_IGESEntity), entity))
      continue;  // written unnamed
    Handle(IGESBasic_Name) label = new IGESBasic_Name;
    label->Init(1, new TCollection_HAsciiString(name.c_str()));
    entity->AddProperty(label);
    writer.Model()->AddWithRefs(label);
    entity->SetLabel(new TCollection_HAsciiString(name.substr(0, 8).c_str()));
  }
  writer.ComputeModel();
  IGESData_GlobalSection g = writer.Model()->GlobalSection();
  g.SetFileName(new TCollection_HAsciiString(path.filename().string().c_str()));
  g.SetSystemId(new TCollection_HAsciiString(o.system.c_str()));
  g.SetInterfaceVersion(new TCollection_HAsciiString(o.system.c_str()));
  g.SetDate(new TCollection_HAsciiString(kFixedIgesDate));
  g.SetLastChangeDate(new TCollection_HAsciiString(kFixedIgesDate));
  g.SetAuthorName(new TCollection_HAsciiString(""));
  g.SetCompanyName(new TCollection_HAsciiString(""));
  writer.Model()->SetGlobalSection(g);
  if (!writer.Write(path.string().c_str())) throw Error(path.string() + ": cannot be written");
}

/// The name an XCAF label carries, as UTF-8 ("" without one).
std::string label_name(const TDF_Label& label) {
  Handle(TDataStd_Name) name;
  if (!label.FindAttribute(TDataStd_Name::GetID(), name)) return "";
  const TCollection_ExtendedString& text = name->Get();
  std::string utf8(static_cast<size_t>(text.LengthOfCString()) + 1, '\0');
  Standard_PCharacter buffer = utf8.data();
  text.ToUTF8CString(buffer);
  utf8.resize(std::char_traits<char>::length(utf8.c_str()));
  return utf8;
}

}  // namespace

double exact_centre_line_length(const TubePath& path) {
  double length = 0;
  for (const Piece& p : centre_line_pieces(path)) length += p.length;
  return length;
}

StepExportResult write_step_files(const std::vector<StepTube>& tubes, const StepFiles& files,
                                  const StepExportOptions& options) {
  const std::lock_guard<std::mutex> lock(translator_mutex());
  const MutedMessenger muted;
  StepExportResult result;
  NamedShapes tube_doc, bore_doc, axis_doc;
  for (const StepTube& t : tubes) {
    StepShape tube, bore;
    tube.name = bore.name = t.name;
    const double ro = 0.5 * t.od_mm, ri = ro - t.wall_mm;
    try {
      const std::vector<Piece> pieces = centre_line_pieces(t.path);
      double length = 0;
      for (const Piece& p : pieces) length += p.length;
      tube.centre_line_mm = bore.centre_line_mm = length;
      tube.exact_volume_mm3 = kPi * (ro * ro - ri * ri) * length;
      bore.exact_volume_mm3 = kPi * ro * ro * length;
      // A bend at or inside the tube's outer radius folds the sweep onto itself, which
      // BRepCheck_Analyzer does not see (occt-notes.md): refused here.
      for (size_t i = 1; i <= t.path.bends(); ++i)
        if (t.path.clr[i] <= ro)
          throw Error("bend " + std::to_string(i) + " has a radius of " +
                      std::to_string(t.path.clr[i]) +
                      " mm, not more than the tube's outer "
                      "radius");
      const TopoDS_Wire spine = centre_line_wire(pieces);
      const Vec3 start = pieces.front().a;
      const Vec3 axis = (pieces.front().b - pieces.front().a).normalized();
      if (!(ri > 0)) throw Error("its wall leaves no bore");
      for (auto [shape, doc, r_in] :
           {std::tuple(&tube, &tube_doc, ri), std::tuple(&bore, &bore_doc, 0.0)}) {
        const TopoDS_Shape solid =
            sweep(spine, profile(start, axis, ro, r_in), shape->exact_volume_mm3);
        shape->volume_mm3 = volume(solid);
        doc->add(solid, t.name);
        shape->written = true;
      }
      axis_doc.add(spine, t.name + " centre line");
    } catch (const Standard_Failure& e) {
      tube.problem = "channel " + t.name + ": OpenCASCADE failed: " + e.GetMessageString();
    } catch (const Error& e) {
      tube.problem = "channel " + t.name + ": " + e.what();
    }
    if (!tube.problem.empty() || !bore.written) {
      if (tube.problem.empty()) tube.problem = "channel " + t.name + ": its bore cannot be swept";
      bore.problem = tube.problem;
      result.warnings.push_back(tube.problem + "; left out of tubes.step and bores.step");
    }
    if (t.axis.size() >= 2) {
      BRepBuilderAPI_MakePolygon polygon;
      for (const Vec3& p : t.axis) polygon.Add(pnt(p));
      if (polygon.IsDone()) axis_doc.add(polygon.Wire(), t.name + " axis");
    }
    result.tubes.push_back(tube);
    result.bores.push_back(bore);
  }
  // A file with no shape would look like a result: none is written then.
  if (!tube_doc.empty()) write_step(tube_doc, files.tubes, options, "SpiralCool cooling tubes");
  if (!bore_doc.empty()) write_step(bore_doc, files.bores, options, "SpiralCool cooling bores");
  if (!axis_doc.empty()) {
    write_step(axis_doc, files.axes_step, options, "SpiralCool channel axes and centre lines");
    write_iges(axis_doc, files.axes_iges, options);
  }
  result.tubes_written = !tube_doc.empty();
  result.axes_written = !axis_doc.empty();
  return result;
}

std::vector<StepShapeRead> read_step_shapes(const std::filesystem::path& path) {
  const std::lock_guard<std::mutex> lock(translator_mutex());
  const MutedMessenger muted;
  Handle(TDocStd_Document) doc;
  XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc);
  const std::string ext = path.extension().string();
  bool read = false;
  try {
    if (ext == ".igs" || ext == ".iges") {
      IGESCAFControl_Reader r;
      r.SetNameMode(Standard_True);
      read = r.ReadFile(path.string().c_str()) == IFSelect_RetDone && r.Transfer(doc);
    } else {
      STEPCAFControl_Reader r;
      r.SetNameMode(Standard_True);
      read = r.ReadFile(path.string().c_str()) == IFSelect_RetDone && r.Transfer(doc);
    }
  } catch (const Standard_Failure&) {
    read = false;
  }
  if (!read) {
    XCAFApp_Application::GetApplication()->Close(doc);
    throw InputError(path.string() + ": cannot be read");
  }
  Handle(XCAFDoc_ShapeTool) tool = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
  TDF_LabelSequence labels;
  tool->GetFreeShapes(labels);
  std::vector<StepShapeRead> out;
  for (TDF_LabelSequence::Iterator it(labels); it.More(); it.Next()) {
    StepShapeRead s;
    s.name = label_name(it.Value());
    const TopoDS_Shape shape = tool->GetShape(it.Value());
    for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next()) ++s.solids;
    Handle(TopTools_HSequenceOfShape) edges = new TopTools_HSequenceOfShape;
    for (TopExp_Explorer e(shape, TopAbs_EDGE); e.More(); e.Next()) {
      ++s.edges;
      edges->Append(e.Current());
    }
    s.valid = BRepCheck_Analyzer(shape).IsValid();
    if (s.solids > 0) {
      s.volume_mm3 = volume(shape);
    } else {
      GProp_GProps g;
      BRepGProp::LinearProperties(shape, g);
      s.length_mm = g.Mass();
      Handle(TopTools_HSequenceOfShape) wires;
      ShapeAnalysis_FreeBounds::ConnectEdgesToWires(edges, 1e-6, Standard_False, wires);
      s.wires = wires.IsNull() ? 0 : wires->Length();
    }
    out.push_back(s);
  }
  XCAFApp_Application::GetApplication()->Close(doc);
  return out;
}

std::vector<std::string> boolean_check_step(const std::filesystem::path& path) {
  const std::lock_guard<std::mutex> lock(translator_mutex());
  const MutedMessenger muted;
  STEPCAFControl_Reader r;
  r.SetNameMode(Standard_True);
  Handle(TDocStd_Document) doc;
  XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc);
  if (r.ReadFile(path.string().c_str()) != IFSelect_RetDone || !r.Transfer(doc)) {
    XCAFApp_Application::GetApplication()->Close(doc);
    throw InputError(path.string() + ": cannot be read");
  }
  Handle(XCAFDoc_ShapeTool) tool = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
  TDF_LabelSequence labels;
  tool->GetFreeShapes(labels);
  std::vector<std::string> failed;
  for (TDF_LabelSequence::Iterator it(labels); it.More(); it.Next()) {
    BOPAlgo_ArgumentAnalyzer check;
    check.SetShape1(tool->GetShape(it.Value()));
    check.SelfInterMode() = Standard_True;
    check.SmallEdgeMode() = Standard_True;
    check.ArgumentTypeMode() = Standard_True;
    check.Perform();
    if (check.HasFaulty()) failed.push_back(label_name(it.Value()));
  }
  XCAFApp_Application::GetApplication()->Close(doc);
  return failed;
}

}  // namespace spiralcool
