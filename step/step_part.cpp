#include "step/step_part.h"

#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Poly_Triangulation.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <Standard_Version.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "core/errors.h"
#include "step/muted_messenger.h"

namespace spiralcool {

namespace {}  // namespace

std::string step_library_version() {
  return "OpenCASCADE " OCC_VERSION_COMPLETE;
}

bool is_step_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".step" || ext == ".stp";
}

MeshReadResult read_step_part(const std::string& path, const StepReadOptions& o) {
  if (!(o.deflection_mm > 0) || !std::isfinite(o.deflection_mm))
    throw InputError(path + ": deflection " + std::to_string(o.deflection_mm) + " mm; must be > 0");
  std::vector<Vec3> points;
  std::vector<std::vector<int>> faces;
  const MutedMessenger muted;
  try {
    STEPControl_Reader reader;
    if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
      throw InputError(path + ": not a readable STEP file");
    reader.TransferRoots();
    const TopoDS_Shape shape = reader.OneShape();
    int solids = 0;
    for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next()) ++solids;
    if (solids == 0)
      throw InputError(path + ": the STEP file holds no solid (a part must be a closed solid)");
    BRepMesh_IncrementalMesh mesher(shape, o.deflection_mm, false, o.angle_deg * M_PI / 180.0,
                                    false);
    // Only the faces of solids: loose faces and wires beside them are not the part.
    for (TopExp_Explorer s(shape, TopAbs_SOLID); s.More(); s.Next())
      for (TopExp_Explorer e(s.Current(), TopAbs_FACE); e.More(); e.Next()) {
        const TopoDS_Face face = TopoDS::Face(e.Current());
        TopLoc_Location loc;
        const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, loc);
        if (tri.IsNull()) continue;
        const gp_Trsf trsf = loc.Transformation();
        const int base = static_cast<int>(points.size());
        for (int i = 1; i <= tri->NbNodes(); ++i) {
          const gp_Pnt p = tri->Node(i).Transformed(trsf);
          points.emplace_back(p.X(), p.Y(), p.Z());
        }
        const bool reversed = face.Orientation() == TopAbs_REVERSED;
        for (int i = 1; i <= tri->NbTriangles(); ++i) {
          int a = 0, b = 0, c = 0;
          tri->Triangle(i).Get(a, b, c);
          if (reversed) std::swap(b, c);
          faces.push_back({base + a - 1, base + b - 1, base + c - 1});
        }
      }
  } catch (const Standard_Failure& e) {
    throw InputError(path + ": OpenCASCADE could not read it: " +
                     std::string(e.GetMessageString() ? e.GetMessageString() : "unknown failure"));
  }
  if (faces.empty()) throw InputError(path + ": the STEP solids tessellate to no triangle");
  MeshReadResult r = mesh_from_soup(std::move(points), std::move(faces), path);
  r.format = "step";
  return r;
}

}  // namespace spiralcool
