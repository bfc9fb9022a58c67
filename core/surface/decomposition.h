#pragma once
/// \file decomposition.h
/// BDM-based decomposition of a working surface into ω-simple regions (paper §4.2), with regions
/// that have holes cut into topological disks first (beyond the paper, whose §5.3 names holes as
/// its limit).

#include <optional>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/submesh.h"

namespace spiralcool {

struct DecompositionOptions {
  double omega_mm = 20.0;  ///< ω, the level spacing of the topology test (= the pitch W)
  /// The levels tested are offset + i·ω, i ≥ 0: the spiral's contours m + i·W. None: ω / 2, the
  /// spiral's default margin.
  std::optional<double> offset_mm;
  int refine = 3;             ///< k of each region's own boundary-distance map
  int max_depth = 16;         ///< at most this many generations of splitting (a hard bound)
  int max_regions = 512;      ///< stop splitting once this many regions exist (a hard bound)
  int smoothing_passes = 20;  ///< passes of the boundary-shortening face moves
  bool cut_holes = true;      ///< cut regions with several boundary loops into disks
  /// A region with holes is first split where its own levels split (§4.2, uncut: the borders run
  /// through the narrow gaps between holes and boundary); one with a single hole whose levels are
  /// rings round it (ring_simple(), ring_path.h) is left uncut, for a ring path round the hole;
  /// the others are cut into disks as before.
  bool ring_holes = false;
  /// The surface's own BDM, when the caller has it: reused for the whole surface when that needs
  /// no cut, instead of being computed a second time.
  const std::vector<double>* surface_bdm = nullptr;
  /// A piece of a level counts (as a loop in the ω-simple test, as a seed cluster) only when its
  /// peak rises this many ω above the level: lower islands are ripples of the discrete map along a
  /// ridge, too small to hold a turn of channel (see OmegaSimpleOptions::min_height_mm).
  double min_height_fraction = 0.25;
};

/// One region of the final decomposition.
struct Region {
  int id = 0;                  ///< from 1, in the order of each region's lowest face index
  std::vector<int> faces;      ///< faces of the surface, ascending
  std::vector<int> cut_edges;  ///< edges of the surface cut open to make the region a disk
  int depth = 0;               ///< splitting generations above it (0 = never split)
  double split_bdm_mm =
      0;                ///< level of its parent's own BDM at which it was split off (0 at depth 0)
  int split_loops = 0;  ///< how many loops that level had
  int holes_cut = 0;    ///< boundary loops joined to the outer one by cuts
  bool omega_simple = false;  ///< its own BDM has one loop at every level i·ω (or it is `rings`)
  /// Left uncut round its one hole: every level of its own BDM is two loops round the hole
  /// (ring_simple()), so it gets a ring path instead of a spiral.
  bool rings = false;
  std::string note;  ///< why it is not ω-simple, when it is not
  double area_mm2 = 0;
  Submesh mesh;             ///< the region as a mesh of its own, cut open
  std::vector<double> bdm;  ///< its boundary-distance map, from its own boundary
  double max_bdm_mm = 0;
};

struct DecompositionSplit {
  int depth = 0;      ///< generation of the region that was split
  int faces = 0;      ///< its size
  double bdm_mm = 0;  ///< the level with several loops
  int loops = 0;      ///< loop count at that level
  int clusters = 0;   ///< seed clusters = regions made
};

struct DecompositionResult {
  std::vector<Region> regions;             ///< leaves
  std::vector<int> face_region;            ///< per face of the surface: region id
  std::vector<DecompositionSplit> splits;  ///< every split, in the order made
  bool bound_hit = false;                  ///< max_depth or max_regions stopped a split
  int holes_cut = 0;                       ///< boundary loops joined by cuts, over all regions
};

/// §4.2: scan the levels i·ω of the region's own BDM; at the first level with several loops, seed
/// vertices (BDM above it) are clustered by flooding along edges, faces are given to the nearest
/// cluster by multi-source Dijkstra on the dual graph (edge weight: distance of face centres),
/// region boundaries are smoothed by moving single faces where that shortens the boundary, and
/// every region is verified with its own BDM and split again until it is ω-simple.
///
/// Termination holds by construction — every split leaves at least two non-empty regions, each
/// strictly smaller than its parent — and by the explicit bounds max_depth and max_regions.
/// \throw InputError for a non-positive ω or a closed surface.
DecompositionResult decompose(const Mesh& mesh, const DecompositionOptions& options);

}  // namespace spiralcool
