#include "core/samples/shapes.h"

#include "core/mesh/submesh.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace spiralcool {
namespace {

/// splitmix64: tiny, portable, and identical everywhere, unlike std::uniform_real_distribution.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  double uniform() {  // in [0, 1)
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }
  double symmetric() { return 2.0 * uniform() - 1.0; }  // in [-1, 1)

 private:
  std::uint64_t state_;
};

/// Concentric-ring triangulation of the unit parameter disk. Ring i (0 = centre, rings = boundary)
/// sits at parameter radius i / rings and has `count(i)` vertices. Returns points in polar
/// parameters (rho, phi) and triangles oriented counter-clockwise in (x, y) = rho (cos phi, sin
/// phi).
void ring_disk(int rings, const std::function<int(int)>& count, double jitter, Random& rnd,
               std::vector<Eigen::Vector2d>& polar, std::vector<Face>& faces) {
  std::vector<int> first(rings + 2, 0);
  polar.clear();
  faces.clear();
  polar.emplace_back(0.0, 0.0);
  first[1] = 1;
  std::vector<double> phase(rings + 1, 0.0);
  std::vector<Eigen::Vector2d> exact(1, Eigen::Vector2d::Zero());
  for (int i = 1; i <= rings; ++i) {
    const int n = count(i);
    phase[i] = rnd.uniform();
    for (int j = 0; j < n; ++j) {
      double rho = static_cast<double>(i) / rings;
      double phi = 2.0 * M_PI * (j + phase[i]) / n;
      exact.emplace_back(rho, phi);
      if (i < rings) {  // the boundary ring stays exact
        rho += jitter * rnd.symmetric() / rings;
        phi += jitter * rnd.symmetric() * 2.0 * M_PI / n;
      }
      polar.emplace_back(rho, phi);
    }
    first[i + 1] = first[i] + n;
  }
  // Zip consecutive rings together: walk both in angle order, always advancing the ring whose next
  // vertex comes first. Angles are the unjittered ones so the walk never folds.
  auto angle = [&](int ring, int j) {
    const int n = first[ring + 1] - first[ring];
    return 2.0 * M_PI * (j + phase[ring]) / n;
  };
  for (int i = 1; i <= rings; ++i) {
    const int n_out = first[i + 1] - first[i];
    if (i == 1) {
      for (int j = 0; j < n_out; ++j)
        faces.push_back({0, first[1] + j, first[1] + (j + 1) % n_out});
      continue;
    }
    const int n_in = first[i] - first[i - 1];
    // Start both walks at the inner ring's vertex 0 and the outer vertex just after it in angle;
    // angles are unwrapped from there on.
    const double a0 = angle(i - 1, 0);
    int b = 0;
    while (b < n_out && angle(i, b) < a0) ++b;
    const double b0 = b < n_out ? angle(i, b) : angle(i, 0) + 2.0 * M_PI;
    b %= n_out;
    int a_steps = 0, b_steps = 0;
    while (a_steps < n_in || b_steps < n_out) {
      const int a_cur = a_steps % n_in, b_cur = (b + b_steps) % n_out;
      const double next_a = a0 + 2.0 * M_PI * (a_steps + 1) / n_in;
      const double next_b = b0 + 2.0 * M_PI * (b_steps + 1) / n_out;
      const int A = first[i - 1] + a_cur, B = first[i] + b_cur;
      if (b_steps < n_out && (a_steps >= n_in || next_b <= next_a)) {
        faces.push_back({A, B, first[i] + (b_cur + 1) % n_out});
        ++b_steps;
      } else {
        faces.push_back({A, B, first[i - 1] + (a_cur + 1) % n_in});
        ++a_steps;
      }
    }
  }
  // A large displacement can fold a thin triangle over; put the corners of every folded triangle
  // back on their rings until none is left (the unjittered triangulation has no fold).
  auto xy = [&](int v) {
    return Eigen::Vector2d(polar[v][0] * std::cos(polar[v][1]),
                           polar[v][0] * std::sin(polar[v][1]));
  };
  for (bool folded = true; folded;) {
    folded = false;
    for (const Face& f : faces) {
      const Eigen::Vector2d a = xy(f[0]), b = xy(f[1]), c = xy(f[2]);
      const double cross = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
      const double scale = (b - a).squaredNorm() + (c - a).squaredNorm();
      if (cross > 0.05 * scale) continue;
      for (int v : f)
        if (polar[v] != exact[v]) {
          polar[v] = exact[v];
          folded = true;
        }
    }
  }
}

}  // namespace

Mesh make_disk(double radius_mm, const ShapeOptions& o) {
  Random rnd(o.seed);
  const int rings = std::max(2, static_cast<int>(std::lround(radius_mm / o.edge_mm)));
  std::vector<Eigen::Vector2d> polar;
  std::vector<Face> faces;
  ring_disk(
      rings,
      [&](int i) {
        return std::max(
            6, static_cast<int>(std::lround(2.0 * M_PI * i / rings * radius_mm / o.edge_mm)));
      },
      o.jitter, rnd, polar, faces);
  std::vector<Vec3> points;
  points.reserve(polar.size());
  for (const auto& q : polar)
    points.emplace_back(radius_mm * q[0] * std::cos(q[1]), radius_mm * q[0] * std::sin(q[1]), 0.0);
  return make_mesh(points, faces, "disk");
}

Mesh make_peanut(double radius_mm, double neck_ratio, const ShapeOptions& o) {
  Mesh m = make_disk(radius_mm, o);
  for (auto v : m.vertices()) {
    Vec3 p = m.point(v);
    const double u = p.x() / radius_mm;
    p.y() *= neck_ratio + (1.0 - neck_ratio) * u * u;
    m.set_point(v, p);
  }
  return m;
}

Mesh make_trefoil(double radius_mm, double neck_ratio, const ShapeOptions& o) {
  // s(φ) = a + b·cos 3φ. The rings round the centre are too coarse to follow cos 3φ (ring 1 has six
  // vertices, two per lobe): scaled by s at their own vertices' angles, a ring's chord across a
  // neck bulged past the next ring and its triangles turned over. So the lobes' amplitude b·w(ρ)
  // grows from nothing at ρ0 to full at ρ1 (twenty edges out, at most R/2) with ρ·w(ρ) rising
  // linearly: the rings within ρ0 are a disk scaled by a, the radial stretch a − b·d(ρw)/dρ stays
  // above n/2, and beyond ρ1 (the boundary included) the map is the plain ρ·s(φ).
  Mesh m = make_disk(radius_mm, o);
  const double n = neck_ratio, a = 0.5 * (1.0 + n), b = 0.5 * (1.0 - n);
  const double rho1 = std::min(0.5 * radius_mm, 20.0 * o.edge_mm), rho0 = 0.8 * n * rho1;
  const double k = rho1 / (rho1 - rho0);
  auto lobed = [&](const Vec3& p) {
    const double rho = p.head<2>().norm(), phi = std::atan2(p.y(), p.x());
    const double w = rho >= rho1 ? 1.0 : rho <= rho0 ? 0.0 : k * (rho - rho0) / rho;
    const double scale = a + b * w * std::cos(3.0 * phi);
    return Vec3(p.x() * scale, p.y() * scale, 0.0);
  };
  std::vector<Vec3> disk;
  for (auto v : m.vertices()) disk.push_back(m.point(v));
  for (auto v : m.vertices()) m.set_point(v, lobed(disk[v.idx()]));
  // A thin jittered triangle across a neck can still turn over (the neck squeezes the rings to
  // n/2 of their spacing): move the inner corners of every such triangle to the mean of their
  // neighbours on the disk, in vertex order, until none is left.
  for (int pass = 0; pass < 100; ++pass) {
    std::vector<int> thin;
    for (auto f : m.faces()) {
      const auto c = face_points(m, f);
      const Vec3 e1 = c[1] - c[0], e2 = c[2] - c[0];
      if (e1.x() * e2.y() - e1.y() * e2.x() > 0.01 * (e1.squaredNorm() + e2.squaredNorm()))
        continue;
      for (auto v : m.fv_range(f))
        if (!m.is_boundary(v)) thin.push_back(v.idx());
    }
    if (thin.empty()) break;
    std::sort(thin.begin(), thin.end());
    thin.erase(std::unique(thin.begin(), thin.end()), thin.end());
    for (int i : thin) {
      Vec3 sum = Vec3::Zero();
      int count = 0;
      for (auto u : m.vv_range(m.vertex_handle(i))) {
        sum += disk[u.idx()];
        ++count;
      }
      disk[i] = sum / count;
      m.set_point(m.vertex_handle(i), lobed(disk[i]));
    }
  }
  return m;
}

Mesh make_annulus(double outer_mm, double inner_mm, const ShapeOptions& o) {
  // A disk whose rings fall on inner_mm, without the faces inside it: the faces between two rings
  // have their centres strictly between them, so the cut follows a ring.
  const int rings = std::max(2, static_cast<int>(std::lround(outer_mm / o.edge_mm)));
  const double h = outer_mm / rings;
  const double cut = h * std::max(1L, std::lround(inner_mm / h));
  Mesh disk = make_disk(outer_mm, o);
  std::vector<int> keep;
  for (auto f : disk.faces()) {
    const auto p = face_points(disk, f);
    if (((p[0] + p[1] + p[2]) / 3.0).head<2>().norm() > cut) keep.push_back(f.idx());
  }
  return extract_submesh(disk, keep).mesh;
}

namespace {
/// A grid of nx × ny cells of size h from (x0, y0), each split by a random diagonal, interior
/// vertices jittered; only the cells with keep[j·nx + i] become faces; unused vertices are dropped
/// (the others keep their order).
Mesh grid_cells(double x0, double y0, double h, int nx, int ny, const ShapeOptions& o,
                const std::vector<char>& keep) {
  Random rnd(o.seed);
  std::vector<Vec3> points;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      double x = x0 + i * h, y = y0 + j * h;
      if (i > 0 && i < nx && j > 0 && j < ny) {
        x += o.jitter * h * rnd.symmetric();
        y += o.jitter * h * rnd.symmetric();
      }
      points.emplace_back(x, y, 0.0);
    }
  std::vector<Face> faces;
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const bool flip = rnd.uniform() < 0.5;
      if (!keep[j * nx + i]) continue;
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (flip) {
        faces.push_back({a, b, c});
        faces.push_back({a, c, d});
      } else {
        faces.push_back({a, b, d});
        faces.push_back({b, c, d});
      }
    }
  std::vector<int> index(points.size(), -1);
  for (const auto& f : faces)
    for (int v : f) index[v] = 0;
  std::vector<Vec3> kept;
  for (size_t v = 0; v < points.size(); ++v)
    if (index[v] == 0) {
      index[v] = static_cast<int>(kept.size());
      kept.push_back(points[v]);
    }
  for (auto& f : faces)
    for (int& v : f) v = index[v];
  return make_mesh(kept, faces, "grid");
}
}  // namespace

Mesh make_grid_region(double x0, double y0, double x1, double y1,
                      const std::function<bool(double, double)>& inside, const ShapeOptions& o) {
  const int nx = std::max(2, static_cast<int>(std::lround((x1 - x0) / o.edge_mm)));
  const double h = (x1 - x0) / nx;
  const int ny = std::max(2, static_cast<int>(std::lround((y1 - y0) / h)));
  std::vector<char> keep(nx * ny, 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) keep[j * nx + i] = inside(x0 + (i + 0.5) * h, y0 + (j + 0.5) * h);
  // Two kept cells meeting only at a corner would pinch the surface there: keep the other two.
  for (bool changed = true; changed;) {
    changed = false;
    for (int j = 1; j < ny; ++j)
      for (int i = 1; i < nx; ++i) {
        char& a = keep[(j - 1) * nx + i - 1];
        char& b = keep[(j - 1) * nx + i];
        char& c = keep[j * nx + i - 1];
        char& d = keep[j * nx + i];
        if (a == d && b == c && a != b) {
          a = b = c = d = 1;
          changed = true;
        }
      }
  }
  return grid_cells(x0, y0, h, nx, ny, o, keep);
}

Mesh make_l_shape(double side_mm, const ShapeOptions& o) {
  const double half = 0.5 * side_mm;
  return make_grid_region(
      0, 0, side_mm, side_mm, [half](double x, double y) { return x < half || y < half; }, o);
}

Mesh make_plate_with_holes(double side_mm, const std::vector<Hole>& holes, const ShapeOptions& o) {
  return make_grid_region(
      0, 0, side_mm, side_mm,
      [&holes](double x, double y) {
        for (const Hole& h : holes)
          if (std::hypot(x - h.x_mm, y - h.y_mm) < h.radius_mm) return false;
        return true;
      },
      o);
}

Mesh make_dumbbell(double lobe_mm, double half_distance_mm, double neck_mm, const ShapeOptions& o) {
  const double x1 = half_distance_mm + lobe_mm;
  return make_grid_region(
      -x1, -lobe_mm, x1, lobe_mm,
      [=](double x, double y) {
        return std::hypot(x - half_distance_mm, y) < lobe_mm ||
               std::hypot(x + half_distance_mm, y) < lobe_mm ||
               (std::abs(x) < half_distance_mm && std::abs(y) < 0.5 * neck_mm);
      },
      o);
}

namespace {
Mesh ellipsoid_cap(double a, double b, double c, const ShapeOptions& o, const char* name) {
  Random rnd(o.seed);
  // Rings are spaced evenly in the polar angle θ ∈ [0, π/2]; the mean meridian length sets their
  // number and the local circumference their vertex counts.
  auto perimeter = [](double p, double q) {  // Ramanujan's ellipse perimeter
    return M_PI * (3 * (p + q) - std::sqrt((3 * p + q) * (p + 3 * q)));
  };
  const double meridian = 0.25 * perimeter(0.5 * (a + b), c);
  const int rings = std::max(2, static_cast<int>(std::lround(meridian / o.edge_mm)));
  const double equator = perimeter(a, b);
  std::vector<Eigen::Vector2d> polar;
  std::vector<Face> faces;
  ring_disk(
      rings,
      [&](int i) {
        const double theta = 0.5 * M_PI * i / rings;
        return std::max(6, static_cast<int>(std::lround(equator * std::sin(theta) / o.edge_mm)));
      },
      o.jitter, rnd, polar, faces);
  std::vector<Vec3> points;
  points.reserve(polar.size());
  for (const auto& q : polar) {
    const double theta = 0.5 * M_PI * q[0];
    points.emplace_back(a * std::sin(theta) * std::cos(q[1]), b * std::sin(theta) * std::sin(q[1]),
                        c * std::cos(theta));
  }
  return make_mesh(points, faces, name);
}
}  // namespace

Mesh make_hemisphere(double radius_mm, const ShapeOptions& o) {
  return ellipsoid_cap(radius_mm, radius_mm, radius_mm, o, "hemisphere");
}

Mesh make_dome(double a_mm, double b_mm, double c_mm, const ShapeOptions& o) {
  return ellipsoid_cap(a_mm, b_mm, c_mm, o, "dome");
}

Mesh make_default_dome() {
  ShapeOptions o;
  o.edge_mm = 2.5;
  o.jitter = 0.2;
  o.seed = 2007;
  const double lm = 12.7;
  return make_dome(229.8 / 2 + lm, 316.6 / 2 + lm, 157.0 + lm, o);
}

Mesh make_square(double side_mm, const ShapeOptions& o) {
  return make_grid_region(
      0, 0, side_mm, side_mm, [](double, double) { return true; }, o);
}

}  // namespace spiralcool
