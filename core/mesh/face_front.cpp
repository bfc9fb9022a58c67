#include "core/mesh/face_front.h"

#include <functional>
#include <limits>
#include <queue>

namespace spiralcool {

FaceFront face_front(const Mesh& m, const std::vector<int>& seed_label) {
  const size_t nf = m.n_faces();
  std::vector<Vec3> centre(nf);
  for (auto f : m.faces()) {
    const auto p = face_points(m, f);
    centre[f.idx()] = (p[0] + p[1] + p[2]) / 3.0;
  }
  FaceFront out{std::vector<double>(nf, std::numeric_limits<double>::infinity()),
                std::vector<int>(nf, -1)};
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  for (size_t f = 0; f < nf; ++f)
    if (seed_label[f] >= 0) {
      out.distance[f] = 0;
      out.label[f] = seed_label[f];
      heap.push({0.0, static_cast<int>(f)});
    }
  while (!heap.empty()) {
    auto [d, f] = heap.top();
    heap.pop();
    if (d > out.distance[f]) continue;
    for (auto g : m.ff_range(m.face_handle(f))) {
      const double nd = d + (centre[g.idx()] - centre[f]).norm();
      if (nd < out.distance[g.idx()]) {
        out.distance[g.idx()] = nd;
        out.label[g.idx()] = out.label[f];
        heap.push({nd, g.idx()});
      }
    }
  }
  return out;
}

}  // namespace spiralcool
