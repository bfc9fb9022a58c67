#pragma once
/// \file tube_solid.h
/// Private to step/: one tube as OpenCASCADE solids — the exact centre line (straights and circle
/// arcs of its XYZR path, one G1 wire), the hollow tube and its bore (OD) swept along it and
/// checked. Used by the STEP writers and the hidden-line views.

// OpenMesh (through tube_path.h) before OpenCASCADE, whose Handle macro would break it.
#include "bending/tube_path.h"

#include <TopoDS_Shape.hxx>
#include <TopoDS_Wire.hxx>

namespace spiralcool {

struct TubeSolids {
  TopoDS_Wire centre_line;
  TopoDS_Shape tube, bore;  ///< each null unless asked for
  double centre_line_mm = 0;
  double tube_exact_mm3 = 0;          ///< π(r_o² − r_i²) × centre line
  double bore_exact_mm3 = 0;          ///< π r_o² × centre line
  double tube_mm3 = 0, bore_mm3 = 0;  ///< as swept
};

/// The solids of one tube asked for (the hollow tube, its bore), each valid and within 0.5 % of
/// its exact volume.
/// \throw Error saying what went wrong (not naming the channel: the caller does);
/// Standard_Failure when OpenCASCADE throws.
TubeSolids make_tube_solids(const TubePath& path, double od_mm, double wall_mm, bool tube,
                            bool bore);

/// The volume of a shape (mm³).
double volume(const TopoDS_Shape& shape);

}  // namespace spiralcool
