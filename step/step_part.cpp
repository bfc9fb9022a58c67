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
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/errors.h"
#include "step/muted_messenger.h"

namespace spiralcool {

namespace {

/// OpenCASCADE's STEP parser takes a NaN or an infinity where a real belongs, and its transfer
/// then hangs or crashes (design/bad-input.md): the file's numbers are checked first, as text.
/// Each bare word or number outside strings and comments in the DATA section is looked at; a
/// number that is not finite or beyond 1e12 mm, or a word NAN or INF, is refused with its line.
void check_step_numbers(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be opened");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t i = text.find("DATA;");
  if (i == std::string::npos) return;  // the reader says what is wrong with it
  int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + i, '\n'));
  auto word_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '+' ||
           c == '-';
  };
  const size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line, ++i;
    } else if (c == '\'') {  // a string; '' inside it is a quote
      for (++i; i < n; ++i) {
        if (text[i] == '\n') ++line;
        if (text[i] == '\'') {
          if (i + 1 < n && text[i + 1] == '\'') {
            ++i;
            continue;
          }
          break;
        }
      }
      ++i;
    } else if (c == '/' && i + 1 < n && text[i + 1] == '*') {
      const size_t end = text.find("*/", i + 2);
      const size_t stop = end == std::string::npos ? n : end + 2;
      line += static_cast<int>(std::count(text.begin() + i, text.begin() + stop, '\n'));
      i = stop;
    } else if (c == '#') {  // an entity name or reference
      for (++i; i < n && std::isdigit(static_cast<unsigned char>(text[i])); ++i) {
      }
    } else if (word_char(c)) {
      size_t j = i;
      while (j < n && word_char(text[j])) ++j;
      const std::string token = text.substr(i, j - i);
      std::string upper = token;
      for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      const bool enum_word = token.size() >= 2 && token.front() == '.' && token.back() == '.';
      const bool entity = j < n && text[j] == '(';
      auto refuse = [&](const std::string& what) {
        throw InputError(path + ": line " + std::to_string(line) + ": " + what +
                         " (allowed: finite numbers with |x| <= 1e12)");
      };
      if (!enum_word && !entity) {
        std::string bare = upper;
        if (!bare.empty() && (bare[0] == '+' || bare[0] == '-')) bare.erase(0, 1);
        if (bare == "NAN" || bare == "INF" || bare == "INFINITY")
          refuse("a non-finite number '" + token + "'");
        if (std::isdigit(static_cast<unsigned char>(bare.empty() ? 'x' : bare[0])) ||
            (bare.size() > 1 && bare[0] == '.' &&
             std::isdigit(static_cast<unsigned char>(bare[1])))) {
          const double v = std::strtod(token.c_str(), nullptr);
          if (!std::isfinite(v) || std::abs(v) > 1e12) refuse("the number " + token);
        }
      }
      i = j;
    } else {
      ++i;
    }
  }
}

}  // namespace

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
  check_step_numbers(path);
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
