#pragma once
/// \file mold_overview.h
/// drawings/<half>.svg: one mould half seen along the draw direction, for the toolmaker who
/// places the tubes in the block. It shows:
/// - the block's outline and a scale bar;
/// - the part's outline (its silhouette edges along the draw direction);
/// - the working surfaces' edges;
/// - every tube, drawn to its outer diameter, with its channel id at its inlet;
/// - the ejector pins and keep-out zones, with their clearance;
/// - the tubes' list and the title block.
/// No date: reruns give the same bytes. docs/drawings.md says how to read it.

#include <array>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mold/keep_outs.h"

namespace spiralcool {

struct OverviewTube {
  std::string id;
  std::vector<Vec3> centre_line;  ///< sampled along the bends, inlet first (mm)
  double cut_length_mm = 0;
  size_t bends = 0;
};

struct MoldOverview {
  std::string half;  ///< "cavity" or "core": the title
  std::string part, job, tool;
  double od_mm = 12, wall_mm = 1;
  std::string material;
  /// The view: looking along −toward_viewer (the cavity from +draw, the core from −draw), x along
  /// `right`.
  Vec3 toward_viewer = Vec3::UnitZ(), right = Vec3::UnitX();
  const Mesh* part_mesh = nullptr;    ///< borrowed
  std::vector<const Mesh*> surfaces;  ///< the half's working surfaces, borrowed
  std::array<double, 6> block{};      ///< xmin, ymin, zmin, xmax, ymax, zmax
  std::vector<OverviewTube> tubes;
  std::vector<KeepOut> zones;  ///< the half's pins and keep-outs
};

struct MoldOverviewOptions {
  bool a4 = false;
};

/// The overview's SVG text.
/// \throw ExportError without a part mesh.
std::string mold_overview_svg(const MoldOverview& overview,
                              const MoldOverviewOptions& options = {});

}  // namespace spiralcool
