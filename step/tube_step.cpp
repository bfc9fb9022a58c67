#include "step/tube_step.h"

#include <APIHeaderSection_MakeHeader.hxx>
#include <BOPAlgo_ArgumentAnalyzer.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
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
#include <Standard_Failure.hxx>
#include <StepData_StepModel.hxx>
#include <TCollection_ExtendedString.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TDF_Label.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_HSequenceOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Wire.hxx>
#include <TransferBRep.hxx>
#include <TransferBRep_ShapeMapper.hxx>
#include <Transfer_FinderProcess.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>

#include <algorithm>
#include <cmath>
#include <mutex>

#include <tbb/parallel_for.h>

#include "core/errors.h"
#include "step/muted_messenger.h"
#include "step/tube_solid.h"

namespace spiralcool {

namespace {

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
  int label_index = 1;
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
    // IGES labels are 8 characters: the shape's index, unique where names share a start.
    entity->SetLabel(new TCollection_HAsciiString(("C" + std::to_string(label_index++)).c_str()));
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

StepExportResult write_all(const std::vector<StepTube>& tubes, const StepFiles& files,
                           const StepExportOptions& options) {
  StepExportResult result;
  NamedShapes tube_doc, bore_doc, axis_doc;
  // The sweeps side by side, one tube each; the documents and files after, in channel order.
  std::vector<TubeSolids> swept(tubes.size());
  std::vector<std::string> problems(tubes.size());
  tbb::parallel_for(size_t(0), tubes.size(), [&](size_t i) {
    const StepTube& t = tubes[i];
    try {
      swept[i] = make_tube_solids(t.path, t.od_mm, t.wall_mm, true, true);
    } catch (const Standard_Failure& e) {
      problems[i] = "channel " + t.name + ": OpenCASCADE failed: " + e.GetMessageString();
    } catch (const Error& e) {
      problems[i] = "channel " + t.name + ": " + e.what();
    }
  });
  for (size_t i = 0; i < tubes.size(); ++i) {
    const StepTube& t = tubes[i];
    StepShape tube, bore;
    tube.name = bore.name = t.name;
    tube.problem = problems[i];
    if (tube.problem.empty()) {
      const TubeSolids& solids = swept[i];
      tube.centre_line_mm = bore.centre_line_mm = solids.centre_line_mm;
      tube.exact_volume_mm3 = solids.tube_exact_mm3;
      bore.exact_volume_mm3 = solids.bore_exact_mm3;
      tube.volume_mm3 = solids.tube_mm3;
      bore.volume_mm3 = solids.bore_mm3;
      tube_doc.add(solids.tube, t.name);
      bore_doc.add(solids.bore, t.name);
      tube.written = bore.written = true;
      axis_doc.add(solids.centre_line, t.name + " centre line");
    }
    if (!tube.problem.empty()) {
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

}  // namespace

StepExportResult write_step_files(const std::vector<StepTube>& tubes, const StepFiles& files,
                                  const StepExportOptions& options) {
  const std::lock_guard<std::mutex> lock(translator_mutex());
  const MutedMessenger muted;
  // OpenCASCADE throws Standard_Failure, which is no std::exception: told as an Error here (the
  // sweeps catch theirs per tube, so this is the writing itself).
  try {
    return write_all(tubes, files, options);
  } catch (const Standard_Failure& e) {
    throw Error(std::string("OpenCASCADE failed while writing the STEP and IGES files: ") +
                e.GetMessageString());
  }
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
