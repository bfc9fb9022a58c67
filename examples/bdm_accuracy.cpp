// Prints the boundary-distance map's mean relative error on irregular hemispheres of radius 100 mm,
// against the exact R(π/2 − θ), for several edge lengths and refinements k: the table in
// docs/boundary-distance.md.   Run: build/examples/bdm_accuracy

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/samples/shapes.h"
#include "core/surface/boundary_distance.h"

int main() {
  using namespace spiralcool;
  const int ks[] = {0, 1, 3, 6, 10};
  std::printf("edge_mm,triangles");
  for (int k : ks) std::printf(",k%d", k);
  std::printf("\n");
  for (double edge : {8.0, 4.0, 2.0, 1.0}) {
    const Mesh hemi = make_hemisphere(100.0, {edge, 0.3, 29});
    std::printf("%g,%zu", edge, hemi.n_faces());
    const double inner = 2.0 * average_edge_length(hemi);
    for (int k : ks) {
      BoundaryDistanceOptions o;
      o.refine = k;
      const auto bdm = boundary_distance(hemi, o);
      double sum = 0;
      int n = 0;
      for (auto v : hemi.vertices()) {
        const Vec3& p = hemi.point(v);
        const double exact =
            100.0 * (0.5 * M_PI - std::acos(std::clamp(p.z() / p.norm(), -1.0, 1.0)));
        if (exact < inner) continue;
        sum += std::abs(bdm.distance[v.idx()] - exact) / exact;
        ++n;
      }
      std::printf(",%.3f%%", 100.0 * sum / n);
    }
    std::printf("\n");
  }
}
