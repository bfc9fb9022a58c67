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

double coolant_rise_at(double power_w, double flow_lpm, double water_c) {
  const Water w = water_at(water_c);
  return power_w / (w.density * flow_lpm / 60000.0 * w.specific_heat);
}

CoolantRise coolant_rise(double power_w, double flow_lpm, double inlet_c) {
  CoolantRise r;
  r.mean_c = inlet_c + 0.5 * coolant_rise_at(power_w, flow_lpm, inlet_c);
  if (r.mean_c > 60.0)
    throw InputError("[process] coolant_temp: the water would warm to a mean of " +
                     short_number(r.mean_c, 3) +
                     " °C, beyond 60 °C where its properties are known; lower coolant_temp or "
                     "raise the flow");
  r.rise_c = coolant_rise_at(power_w, flow_lpm, r.mean_c);
  return r;
}

DeltaTMap delta_t_map(const Mesh& part, const std::vector<std::vector<Vec3>>& lines,
                      const DeltaTMapOptions& o, double limit_c) {
  DeltaTMap m;
  const size_t nv = part.n_vertices();
  m.delta_t_c.assign(nv, std::numeric_limits<double>::quiet_NaN());
  m.judged.assign(nv, 0);
  if (nv == 0) return m;
  // Per half, its centre-line points (sampled every sample_mm) in a tree, and each point's own
  // nearest approach to the part: l_A there.
  int halves = 1;
  for (int h : o.line_half) halves = std::max(halves, h + 1);
  for (int h : o.surface_half) halves = std::max(halves, h + 1);
  std::vector<PointCloud> clouds(static_cast<size_t>(halves));
  for (size_t li = 0; li < lines.size(); ++li) {
    const std::vector<Vec3>& line = lines[li];
    std::vector<Vec3>& pts = clouds[li < o.line_half.size() ? o.line_half[li] : 0].pts;
    for (size_t i = 0; i + 1 < line.size(); ++i) {
      const int k =
          std::max(1, static_cast<int>(std::ceil((line[i + 1] - line[i]).norm() / o.sample_mm)));
      for (int j = 0; j < k; ++j)
        pts.push_back(line[i] + (line[i + 1] - line[i]) * (static_cast<double>(j) / k));
      if (i + 2 == line.size()) pts.push_back(line.back());
    }
  }
  std::unique_ptr<ClosestPointQuery> own;
  if (!o.part_query) own = std::make_unique<ClosestPointQuery>(part);
  const ClosestPointQuery& on_part = o.part_query ? *o.part_query : *own;
  std::vector<std::vector<double>> wall_a(clouds.size());
  std::vector<std::unique_ptr<PointTree>> trees(clouds.size());
  for (size_t h = 0; h < clouds.size(); ++h) {
    for (const Vec3& c : clouds[h].pts)
      wall_a[h].push_back(on_part.closest(c).distance - 0.5 * o.bore_mm);
    if (clouds[h].pts.empty()) continue;
    trees[h] =
        std::make_unique<PointTree>(3, clouds[h], nanoflann::KDTreeSingleIndexAdaptorParams(10));
    trees[h]->buildIndex();
  }
  PointCloud near_cloud;
  near_cloud.pts = o.surface_points;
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
    // Its half, and whether it is judged, from its nearest working-surface point.
    size_t half = 0;
    bool judged = false;
    if (near_tree) {
      unsigned s = 0;
      const double d2 = nearest_squared(*near_tree, x, &s);
      if (s < o.surface_half.size()) half = static_cast<size_t>(o.surface_half[s]);
      judged = d2 <= within2 && s < o.surface_judged.size() && o.surface_judged[s];
    }
    if (!trees[half]) {
      if (judged) ++m.judged_without_channel;
      continue;
    }
    unsigned idx = 0;
    const double l = std::sqrt(nearest_squared(*trees[half], x, &idx)) - 0.5 * o.bore_mm;
    const double dt = std::max(0.0, o.kelvin_per_mm * (l - wall_a[half][idx]));
    m.delta_t_c[v.idx()] = dt;
    if (!judged) continue;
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
