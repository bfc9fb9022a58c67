#pragma once
/// \file mesh_io.h
/// Mesh input: reads OBJ, STL (ASCII and binary), PLY (ASCII and binary) and OFF through OpenMesh's
/// readers, guards them against the hostile inputs listed in design/bad-input.md, and validates and
/// repairs the result into a 2-manifold, consistently oriented spiralcool::Mesh. Every repair is
/// counted and reported; anything that cannot be repaired unambiguously is an InputError.
/// See docs/mesh-input.md for the rules.

#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace spiralcool {

struct MeshReadOptions {
  double weld_tolerance_rel = 1e-6;  ///< soup welding tolerance, × bounding-box diagonal (unitless)
  bool require_open_surface =
      false;  ///< working surfaces: a mesh without boundary loop is an error
};

/// Every repair made while reading, with counts. `warnings` holds one human-readable line per
/// repair kind (and per recovered file-level defect, such as a binary STL longer than its header
/// says).
struct MeshRepairs {
  int welded_vertices = 0;  ///< vertices (or STL vertex records) merged into an earlier one
  int dropped_degenerate_faces = 0;  ///< zero-area triangles or faces with a repeated vertex
  int dropped_duplicate_faces = 0;   ///< faces with the same vertex set as an earlier face
  int flipped_faces = 0;             ///< faces reversed for a consistent (outward) orientation
  int triangulated_polygons = 0;     ///< polygons with more than 3 corners, fan-triangulated
  int dropped_unused_vertices = 0;   ///< vertices no face uses (after welding), removed
  double weld_tolerance_mm = 0;  ///< tolerance of the tolerance weld; 0 when only exact welding ran
  std::vector<std::string> warnings;
};

struct MeshReadResult {
  Mesh mesh;
  MeshRepairs repairs;
  std::string
      format;  ///< "obj", "stl-ascii", "stl-binary", "ply", "off"; "soup" from mesh_from_soup
  /// source_vertex[i] is the index, in the input's vertex list, of mesh vertex i. It is the
  /// identity unless vertices were welded or unused ones dropped (survivors always keep their
  /// relative order). For STL it indexes the vertices left after OpenMesh's exact merge, in order
  /// of first appearance.
  std::vector<int> source_vertex;
};

/// Reads a triangle or polygon mesh file and returns a validated, repaired mesh (millimetres, as
/// stored in the file). The format is chosen by the extension (.obj, .stl, .ply, .off) and checked
/// by the content: a binary STL is recognised by its exact size 84 + 50·n even when its header
/// begins with "solid". Stored normals, colours and texture coordinates are ignored. \throw
/// InputError with a one-line message "<path>: <problem>" for a missing, unreadable, empty or
///        malformed file, non-finite or absurd (|x| > 1e12) coordinates, bad face indices, a
///        non-manifold edge or vertex, a non-orientable component, or (with
///        options.require_open_surface) a surface without boundary.
MeshReadResult read_mesh(const std::string& path, const MeshReadOptions& options = {});

/// Validates and repairs an in-memory polygon soup exactly as read_mesh does after parsing: fan
/// triangulation, exact welding (plus tolerance welding when no vertex is shared by two polygons),
/// removal of degenerate and duplicate faces and of unused vertices, manifold checks, orientation
/// by propagation and signed volume, then make_mesh. `what` names the source in error messages.
/// \throw InputError as read_mesh, with `what` in place of the path.
MeshReadResult mesh_from_soup(std::vector<Vec3> points, std::vector<std::vector<int>> polygons,
                              const std::string& what, const MeshReadOptions& options = {});

}  // namespace spiralcool
