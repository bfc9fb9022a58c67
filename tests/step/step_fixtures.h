#pragma once
// STEP files for the tests, written with OpenCASCADE itself: a solid box, and a lone face (a
// STEP file with no solid).

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <STEPControl_Writer.hxx>
#include <gp_Pln.hxx>

#include <string>

namespace spiralcool::fixtures {

inline bool write_step(const TopoDS_Shape& shape, const std::string& path) {
  STEPControl_Writer writer;
  if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone) return false;
  return writer.Write(path.c_str()) == IFSelect_RetDone;
}

inline bool write_box_step(const std::string& path, double dx, double dy, double dz) {
  return write_step(BRepPrimAPI_MakeBox(gp_Pnt(-dx / 2, -dy / 2, 0), dx, dy, dz).Shape(), path);
}

inline bool write_face_step(const std::string& path) {
  return write_step(BRepBuilderAPI_MakeFace(gp_Pln(gp::XOY()), 0, 50, 0, 50).Face(), path);
}

}  // namespace spiralcool::fixtures
