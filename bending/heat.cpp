#include "bending/heat.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "bending/flow.h"
#include "core/errors.h"
#include "core/format.h"
#include "core/mesh/closest_point.h"
#include "core/point_tree.h"

namespace spiralcool {

double part_volume_mm3(const Mesh& part, bool closed, double thickness_mm) {
  if (!closed) return surface_area(part) * thickness_mm;
  double v = 0;
  for (auto f : part.faces()) {
    std::array<Vec3, 3> p;
    int k = 0;
    for (auto vh : part.fv_range(f)) p[k++] = part.point(vh);
    v += p[0].dot(p[1].cross(p[2])) / 6.0;
  }
  return std::abs(v);
}

PartHeat part_heat(double volume_mm3, const PlasticMaterial& m, bool latent, double cycle_s) {
  if (!m.eject_temp)
    throw InputError(
        "[material] eject_temp: the heat per cycle needs the plastic's ejection "
        "temperature");
  if (!(m.melt_temp > *m.eject_temp))
    throw InputError("[material] melt_temp (" + short_number(m.melt_temp) +
                     " °C) must be above eject_temp (" + short_number(*m.eject_temp) + " °C)");
  PartHeat h;
  h.volume_mm3 = volume_mm3;
  h.mass_kg = volume_mm3 * 1e-9 * m.density;
  h.sensible_j = h.mass_kg * m.specific_heat * (m.melt_temp - *m.eject_temp);
  h.latent_j = latent ? h.mass_kg * m.latent_heat : 0.0;
  h.per_cycle_j = h.sensible_j + h.latent_j;
  h.power_w = h.per_cycle_j / cycle_s;
  return h;
}

CoolantRise coolant_rise(double power_w, double flow_lpm, double inlet_c) {
  const double flow_m3_s = flow_lpm / 60000.0;
  CoolantRise r;
  r.mean_c = inlet_c;
  for (int pass = 0; pass < 2; ++pass) {
    const Water w = water_at(r.mean_c);
    r.rise_c = power_w / (w.density * flow_m3_s * w.specific_heat);
    // Water's properties are known 10–60 °C: a mean past that is taken at its end.
    r.mean_c = std::clamp(inlet_c + 0.5 * r.rise_c, 10.0, 60.0);
  }
  return r;
}

DeltaTMap delta_t_map(const Mesh& part, const std::vector<std::vector<Vec3>>& lines,
                      const DeltaTMapOptions& o, double limit_c) {
  DeltaTMap m;
  const size_t nv = part.n_vertices();
  m.delta_t_c.assign(nv, std::numeric_limits<double>::quiet_NaN());
  m.judged.assign(nv, 0);
  PointCloud cloud;
  for (const auto& line : lines)
    for (size_t i = 0; i + 1 < line.size(); ++i) {
      const int k =
          std::max(1, static_cast<int>(std::ceil((line[i + 1] - line[i]).norm() / o.sample_mm)));
      for (int j = 0; j < k; ++j)
        cloud.pts.push_back(line[i] + (line[i + 1] - line[i]) * (static_cast<double>(j) / k));
      if (i + 2 == line.size()) cloud.pts.push_back(line.back());
    }
  if (cloud.pts.empty() || nv == 0) return m;
  // Each channel point's own nearest approach to the part: l_A there.
  const ClosestPointQuery on_part(part);
  std::vector<double> wall_a(cloud.pts.size());
  for (size_t i = 0; i < cloud.pts.size(); ++i)
    wall_a[i] = on_part.closest(cloud.pts[i]).distance - 0.5 * o.bore_mm;
  PointTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  PointCloud near_cloud;
  near_cloud.pts = o.judged_near;
  std::unique_ptr<PointTree> near_tree;
  if (!near_cloud.pts.empty()) {
    near_tree =
        std::make_unique<PointTree>(3, near_cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    near_tree->buildIndex();
  }
  const double within2 = o.judged_within_mm * o.judged_within_mm;
  double sum = 0;
  size_t above = 0;
  for (auto v : part.vertices()) {
    const Vec3& x = part.point(v);
    unsigned idx = 0;
    const double d2 = nearest_squared(tree, x, &idx);
    const double l = std::sqrt(d2) - 0.5 * o.bore_mm;
    const double dt = std::max(0.0, o.kelvin_per_mm * (l - wall_a[idx]));
    m.delta_t_c[v.idx()] = dt;
    if (!near_tree || nearest_squared(*near_tree, x) > within2) continue;
    m.judged[v.idx()] = 1;
    ++m.judged_count;
    sum += dt;
    above += dt > limit_c;
    if (dt > m.max_c) m.max_c = dt, m.at = x;
  }
  if (m.judged_count) {
    m.mean_c = sum / static_cast<double>(m.judged_count);
    m.share_above = static_cast<double>(above) / static_cast<double>(m.judged_count);
  }
  return m;
}

}  // namespace spiralcool
