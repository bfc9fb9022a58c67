#include "core/surface/bare_pockets.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/mesh/submesh.h"
#include "core/point_tree.h"
#include "core/union_find.h"

namespace spiralcool {

std::vector<Mesh> bare_pockets(const Mesh& mesh, const std::vector<std::vector<Vec3>>& axes,
                               const BarePocketOptions& o) {
  PointCloud cloud;
  for (const auto& axis : axes) cloud.pts.insert(cloud.pts.end(), axis.begin(), axis.end());
  if (cloud.pts.empty()) return {};
  PointTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();

  const size_t nf = mesh.n_faces();
  std::vector<double> depth(nf), area(nf);
  tbb::parallel_for(size_t(0), nf, [&](size_t f) {
    const auto p = face_points(mesh, mesh.face_handle(static_cast<int>(f)));
    area[f] = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    depth[f] = std::sqrt(nearest_squared(tree, (p[0] + p[1] + p[2]) / 3.0));
  });

  UnionFind pieces(nf);
  for (auto e : mesh.edges()) {
    const auto h = mesh.halfedge_handle(e, 0);
    const auto f = mesh.face_handle(h), g = mesh.opposite_face_handle(h);
    if (f.is_valid() && g.is_valid() && depth[f.idx()] >= o.clearance_mm &&
        depth[g.idx()] >= o.clearance_mm)
      pieces.unite(f.idx(), g.idx());
  }
  // Pieces keyed by their root, the lowest face in them: the order does not depend on threads.
  struct Piece {
    std::vector<int> faces;
    double area = 0, depth = 0;
  };
  std::map<int, Piece> by_root;
  for (size_t f = 0; f < nf; ++f) {
    if (depth[f] < o.clearance_mm) continue;
    Piece& p = by_root[pieces.find(static_cast<int>(f))];
    p.faces.push_back(static_cast<int>(f));
    p.area += area[f];
    p.depth = std::max(p.depth, depth[f]);
  }
  std::vector<const Piece*> kept;
  for (const auto& [root, p] : by_root)
    if (p.depth >= o.min_depth_mm && p.area >= o.min_area_mm2) kept.push_back(&p);
  std::stable_sort(kept.begin(), kept.end(),
                   [](const Piece* a, const Piece* b) { return a->area > b->area; });
  std::vector<Mesh> out;
  for (const Piece* p : kept) out.push_back(extract_submesh(mesh, p->faces).mesh);
  return out;
}

}  // namespace spiralcool
