#pragma once
/// \file tables.h
/// The CSV files of the contract (bdm.csv, axes.csv, regions.csv): header row, commas, '.'
/// decimals, 12 significant digits, rows in a fixed order.

#include <string>
#include <vector>

#include "bending/machine_table.h"
#include "bending/tube_path.h"
#include "core/mesh/mesh.h"
#include "core/surface/surface_pipeline.h"

namespace spiralcool {

/// `vertex,x,y,z,distance`, one row per mesh vertex in order; `vertex` is the index in the input
/// file (source_vertex, identity when empty).
std::string bdm_csv(const Mesh& mesh, const std::vector<double>& distance,
                    const std::vector<int>& source_vertex);

/// `channel,point,x,y,z`: every axis, inlet first.
std::string axes_csv(const std::vector<ChannelAxis>& channels);

/// `surface,face,region` for every face of one surface.
std::string regions_csv(const std::string& surface, const std::vector<int>& face_region);

/// `point,x,y,z,clr`: start, intersection points with their CLR, end (end points: empty clr).
std::string tube_xyz_csv(const TubePath& path);
/// `bend,l,r,a,clr`: the LRA rows; the last row holds only l.
std::string tube_lra_csv(const LraTable& lra);
/// `bend,y,b,c,clr`: the machine rows; the last row holds only y.
std::string tube_machine_csv(const MachineTable& machine);

/// A number as written in every SpiralCool file: %.12g, "inf" for infinity.
std::string format_number(double value);

}  // namespace spiralcool
