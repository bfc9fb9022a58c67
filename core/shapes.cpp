#include "core/shapes.h"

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
  Random rnd(o.seed);
  const int n = std::max(2, static_cast<int>(std::lround(side_mm / o.edge_mm)));
  const double h = side_mm / n;
  std::vector<Vec3> points;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      double x = i * h, y = j * h;
      if (i > 0 && i < n && j > 0 && j < n) {
        x += o.jitter * h * rnd.symmetric();
        y += o.jitter * h * rnd.symmetric();
      }
      points.emplace_back(x, y, 0.0);
    }
  std::vector<Face> faces;
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (rnd.uniform() < 0.5) {
        faces.push_back({a, b, c});
        faces.push_back({a, c, d});
      } else {
        faces.push_back({a, b, d});
        faces.push_back({b, c, d});
      }
    }
  return make_mesh(points, faces, "square");
}

}  // namespace spiralcool
