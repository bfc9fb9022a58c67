#include "export/surface_map.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/format.h"
#include "export/colour_map.h"
#include "export/export_error.h"
#include "export/svg_text.h"

namespace spiralcool {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kLevels = 64;  // colours of the map: enough for a smooth bar, few CSS classes

// ---- Numbers and text -------------------------------------------------------------------------

void put_int(std::string& out, long v) {
  char b[24];
  const auto r = std::to_chars(b, b + sizeof b, v);
  out.append(b, r.ptr);
}

/// One decimal, never "-0.0".
void put_fixed1(std::string& out, double v) {
  long t = std::lround(v * 10.0);
  if (t < 0) {
    out += '-';
    t = -t;
  }
  put_int(out, t / 10);
  out += '.';
  out += static_cast<char>('0' + t % 10);
}

std::string fixed1(double v) {
  std::string s;
  put_fixed1(s, v);
  return s;
}

/// A point as "x y" (or "x,y") in px with one decimal.
void put_xy(std::string& out, const Eigen::Vector2d& p, char sep = ' ') {
  put_fixed1(out, p.x());
  out += sep;
  put_fixed1(out, p.y());
}

// ---- Colours ----------------------------------------------------------------------------------

/// The colour of level `i` of kLevels (the middle of its band).
Rgb level_colour(int i) {
  return viridis((i + 0.5) / kLevels);
}

/// Faces of no region with a channel: the same hue, washed out towards white.
Rgb paler(Rgb c) {
  constexpr double w = 0.5;
  return {c.r + w * (255 - c.r), c.g + w * (255 - c.g), c.b + w * (255 - c.b)};
}

std::string hex(Rgb c) {
  char b[8];
  auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 255.0))); };
  std::snprintf(b, sizeof b, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return b;
}

constexpr const char* kChannelColour = "#ff2bd6";  // magenta: in no part of viridis
constexpr const char* kStandoffColour = "#ff7f00";
constexpr const char* kMarkColour = "#e00000";
constexpr const char* kOutlineColour = "#1a1a1a";
constexpr const char* kNoValueColour = "#b0b0b0";

// ---- Views ------------------------------------------------------------------------------------

struct Range {
  double lo = kInf, hi = -kInf;
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  double size() const { return hi >= lo ? hi - lo : 0.0; }
};

/// A world direction in words: "+x", "−z", or its components.
std::string direction_name(const Vec3& d) {
  static const char* axes[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    if (std::abs(std::abs(d[k]) - 1.0) < 1e-9)
      return std::string(d[k] > 0 ? "+" : "\u2212") + axes[k];
  return "(" + short_number(d.x(), 3) + ", " + short_number(d.y(), 3) + ", " +
         short_number(d.z(), 3) + ")";
}

/// An orthographic view: screen right, screen up and the direction towards the viewer, a
/// right-handed frame (right × up = towards), so no view is mirrored.
struct View {
  std::string id, label;
  Vec3 right, up, towards;
  Range across, along;  // of the drawn things on right and up (mm)
  double scale = 1;     // px per mm
  double x0 = 0, y0 = 0, pad = 0;
  int width_px = 0, height_px = 0;  // the view's box

  Eigen::Vector2d px(const Vec3& p) const {
    return {x0 + pad + (p.dot(right) - across.lo) * scale,
            y0 + pad + (along.hi - p.dot(up)) * scale};
  }
  double depth(const Vec3& p) const { return p.dot(towards); }
};

/// The nearest depth of the surface at every pixel centre of a view, to tell what lies behind it.
class DepthBuffer {
 public:
  DepthBuffer(const View& view, const Mesh& mesh, const std::vector<Eigen::Vector2d>& px)
      : view_(view), w_(view.width_px), h_(view.height_px) {
    depth_.assign(static_cast<size_t>(w_) * h_, -kInf);
    tris_.reserve(mesh.n_faces());
    for (auto f : mesh.faces()) {
      Tri t;
      int k = 0;
      for (auto v : mesh.fv_range(f)) {
        t.q[k] = px[v.idx()] - Eigen::Vector2d(view.x0, view.y0);
        t.z[k++] = view.depth(mesh.point(v));
      }
      tris_.push_back(t);
      for_each_pixel(t, [&](size_t at, double z) { depth_[at] = std::max(depth_[at], z); });
    }
  }

  /// Nothing of the surface lies more than `tol_mm` in front of p, within a pixel of it.
  bool visible(const Vec3& p, double tol_mm) const {
    const Eigen::Vector2d q = view_.px(p) - Eigen::Vector2d(view_.x0, view_.y0);
    return view_.depth(p) >= farthest_around(static_cast<int>(std::floor(q.x())),
                                             static_cast<int>(std::floor(q.y()))) -
                                 tol_mm;
  }

  /// Some pixel of face `f` is within `tol_mm` of the nearest surface there or next to it (a face
  /// too small to hold a pixel centre: its centroid).
  bool face_visible(int f, double tol_mm) const {
    const Tri& t = tris_[f];
    bool covers = false, seen = false;
    for_each_pixel(t, [&](size_t at, double z) {
      covers = true;
      const int i = static_cast<int>(at % w_), j = static_cast<int>(at / w_);
      seen = seen || z >= farthest_around(i, j) - tol_mm;
    });
    if (covers) return seen;
    const Eigen::Vector2d c = (t.q[0] + t.q[1] + t.q[2]) / 3;
    return (t.z[0] + t.z[1] + t.z[2]) / 3 >= farthest_around(static_cast<int>(std::floor(c.x())),
                                                             static_cast<int>(std::floor(c.y()))) -
                                                 tol_mm;
  }

 private:
  struct Tri {
    std::array<Eigen::Vector2d, 3> q;  // px, from the view's corner
    std::array<double, 3> z;           // depth (mm)
  };

  /// The farthest of the nearest depths on the pixel and its eight neighbours (−inf where there
  /// is no surface), so what lies within a pixel of an outline counts as seen.
  double farthest_around(int i, int j) const {
    double d = kInf;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int a = i + di, b = j + dj;
        d = std::min(d, a < 0 || b < 0 || a >= w_ || b >= h_
                            ? -kInf
                            : depth_[static_cast<size_t>(b) * w_ + a]);
      }
    return d;
  }

  /// f(index, depth) for every pixel centre inside the triangle.
  template <class F>
  void for_each_pixel(const Tri& t, F&& f) const {
    const auto& q = t.q;
    const double area =
        (q[1] - q[0]).x() * (q[2] - q[0]).y() - (q[1] - q[0]).y() * (q[2] - q[0]).x();
    if (std::abs(area) < 1e-12) return;
    auto lo = [](double a, double b, double c) { return std::floor(std::min({a, b, c})); };
    auto hi = [](double a, double b, double c) { return std::ceil(std::max({a, b, c})); };
    const int i0 = std::max(0, static_cast<int>(lo(q[0].x(), q[1].x(), q[2].x())));
    const int i1 = std::min(w_ - 1, static_cast<int>(hi(q[0].x(), q[1].x(), q[2].x())));
    const int j0 = std::max(0, static_cast<int>(lo(q[0].y(), q[1].y(), q[2].y())));
    const int j1 = std::min(h_ - 1, static_cast<int>(hi(q[0].y(), q[1].y(), q[2].y())));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const Eigen::Vector2d c(i + 0.5, j + 0.5);
        std::array<double, 3> b;
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector2d& a = q[(k + 1) % 3];
          const Eigen::Vector2d& e = q[(k + 2) % 3];
          b[k] = ((e - a).x() * (c - a).y() - (e - a).y() * (c - a).x()) / area;
        }
        if (b[0] < -1e-9 || b[1] < -1e-9 || b[2] < -1e-9) continue;
        f(static_cast<size_t>(j) * w_ + i, b[0] * t.z[0] + b[1] * t.z[1] + b[2] * t.z[2]);
      }
  }

  const View& view_;
  int w_, h_;
  std::vector<double> depth_;
  std::vector<Tri> tris_;
};

// ---- The picture's parts ----------------------------------------------------------------------

/// The values of the colour map: the finite boundary distances.
Range bdm_range(const std::vector<double>& bdm) {
  Range r;
  for (double v : bdm)
    if (std::isfinite(v)) r.add(v);
  if (r.hi < r.lo) r = {0, 0};
  return r;
}

/// Level 0 … kLevels − 1 of a value, kLevels for one without (a non-finite distance).
int level_of(double v, const Range& r) {
  if (!std::isfinite(v)) return kLevels;
  if (r.size() <= 0) return kLevels / 2;
  return std::clamp(static_cast<int>((v - r.lo) / r.size() * kLevels), 0, kLevels - 1);
}

/// A round step (1, 2 or 5 × 10^k) giving about `n` intervals over `size`.
double nice_step(double size, int n) {
  if (size <= 0) return 1;
  const double raw = size / n, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

std::string style_block() {
  std::string s = "<style>\n";
  s += "text{font-family:DejaVu Sans,Arial,sans-serif;fill:#222}\n";
  s += ".faces{stroke-width:6;stroke-linejoin:round}\n";
  for (int i = 0; i < kLevels; ++i) {
    const std::string c = hex(level_colour(i)), p = hex(paler(level_colour(i)));
    s += ".c" + std::to_string(i) + "{fill:" + c + ";stroke:" + c + "}";
    s += ".p" + std::to_string(i) + "{fill:" + p + ";stroke:" + p + "}\n";
  }
  s += std::string(".n{fill:") + kNoValueColour + ";stroke:" + kNoValueColour + "}\n";
  s += std::string(".outline{fill:none;stroke:") + kOutlineColour +
       ";stroke-width:0.9;stroke-linecap:round}\n";
  s += std::string(".axis{fill:none;stroke:") + kChannelColour +
       ";stroke-width:1.5;stroke-linejoin:round;stroke-linecap:round}\n";
  s += std::string(".behind{fill:none;stroke:") + kChannelColour +
       ";stroke-width:0.8;stroke-dasharray:3 3;stroke-opacity:0.6}\n";
  s += std::string(".standoff{fill:none;stroke:") + kStandoffColour +
       ";stroke-width:3.5;stroke-linejoin:round;stroke-linecap:round}\n";
  s += std::string(".mark{fill:none;stroke:") + kMarkColour + ";stroke-width:1.4}\n";
  s += ".hidden{stroke-opacity:0.35}\n";
  s += ".halo{paint-order:stroke;stroke:#fff;stroke-width:3;stroke-linejoin:round}\n";
  s += ".id{font-size:13px;font-weight:bold}\n";
  s += std::string(".marklabel{font-size:11px;fill:") + kMarkColour + "}\n";
  s += ".tick{font-size:12px}\n.small{font-size:12px}\n";
  s += ".title{font-size:22px;font-weight:bold}\n.view{font-size:15px;font-weight:bold}\n";
  s += "</style>\n";
  return s;
}

/// What the views need of the inputs.
struct Inputs {
  const Mesh& mesh;
  const std::vector<double>& bdm;
  const std::vector<int>* region;
  const std::vector<MapChannel>& channels;
  Range values;
  const MapOptions& options;
};

/// The kinds of a channel's stretches, in drawing order.
enum class Stretch { kBehind, kAxis, kStandoff };

const char* class_of(Stretch s) {
  return s == Stretch::kBehind ? "behind" : s == Stretch::kAxis ? "axis" : "standoff";
}

/// What the views showed, for the legend.
struct Shown {
  bool behind = false, standoff = false, pale = false;
  int marks = 0;  ///< failed places drawn, over both views
};

/// A view's drawing: the body (faces, outlines, channels) and what goes over both views (labels).
struct ViewSvg {
  std::string body, overlay;
};

/// A face's colour class: 0 … kLevels − 1 by distance ("c12"), + kLevels for a face of no
/// region with a channel ("p12"), 2·kLevels for one without a distance ("n").
std::string face_class(int code) {
  if (code == 2 * kLevels) return "n";
  return (code >= kLevels ? "p" : "c") + std::to_string(code % kLevels);
}

/// A triangle as path data in tenths of a pixel: "M1234 567l-50 30 20-60z".
void put_face(std::string& out, const std::array<std::array<long, 2>, 3>& t) {
  out += 'M';
  put_int(out, t[0][0]);
  out += ' ';
  put_int(out, t[0][1]);
  out += 'l';
  bool first = true;
  for (int k = 1; k < 3; ++k)
    for (int c = 0; c < 2; ++c) {
      const long d = t[k][c] - t[k - 1][c];
      if (!first && d >= 0) out += ' ';
      first = false;
      put_int(out, d);
    }
  out += 'z';
}

/// The labels of one view, placed beside their points, inside the view's box, and — but for
/// the channel ids, which are always written — only where they overlap no label already placed
/// and the same text is not written close by (hundreds of failed places with one name would be
/// unreadable otherwise).
class Labels {
 public:
  explicit Labels(const View& view) : view_(view) {}

  /// Writes the label into `out` and returns true, or returns false where it would overlap.
  bool put(std::string& out, const Eigen::Vector2d& p, const char* cls, double size_px,
           const std::string& text, bool always) {
    const double w = 0.62 * size_px * static_cast<double>(text.size()), h = size_px;
    const bool left = p.x() + 6 + w > view_.x0 + view_.width_px - 2;
    const bool below = p.y() - 6 - h < view_.y0;
    const double x = left ? p.x() - 6 - w : p.x() + 6, y = below ? p.y() + 6 + h : p.y() - 6;
    const std::array<double, 4> box = {x - 2, y - h - 1, x + w + 2, y + 3};
    if (!always) {
      for (const auto& b : placed_)
        if (box[0] < b[2] && b[0] < box[2] && box[1] < b[3] && b[1] < box[3]) return false;
      for (const auto& [q, t] : written_)
        if (t == text && (q - p).norm() < kSameTextPx) return false;
    }
    placed_.push_back(box);
    written_.push_back({p, text});
    out += std::string("<text class=\"") + cls + " halo\"" + (left ? " text-anchor=\"end\"" : "") +
           " x=\"";
    put_fixed1(out, left ? p.x() - 6 : p.x() + 6);
    out += "\" y=\"";
    put_fixed1(out, y);
    out += "\">" + xml_escape(text) + "</text>\n";
    return true;
  }

 private:
  static constexpr double kSameTextPx = 120;  // one name written once within this distance

  const View& view_;
  std::vector<std::array<double, 4>> placed_;
  std::vector<std::pair<Eigen::Vector2d, std::string>> written_;
};

/// The view's screen axes, under its box: → right, ↑ up, each with its world direction.
std::string axes_key(const View& view) {
  const double ox = view.x0 + 4, oy = view.y0 + view.height_px + 46;
  char b[512];
  std::snprintf(b, sizeof b,
                "<path d=\"M%.1f %.1fh26m0 0l-6 -3v6zM%.1f %.1fv-26m0 0l-3 6h6z\" fill=\"#444\" "
                "stroke=\"#444\" stroke-width=\"1.2\"/>\n"
                "<text class=\"small\" x=\"%.1f\" y=\"%.1f\">%s</text>\n"
                "<text class=\"small\" x=\"%.1f\" y=\"%.1f\">%s</text>\n",
                ox, oy, ox, oy, ox + 32, oy + 4, direction_name(view.right).c_str(), ox + 6,
                oy - 18, direction_name(view.up).c_str());
  return b;
}

/// One view: faces back to front, the visible region outlines, the channels, their labels.
ViewSvg draw_view(const View& view, const Inputs& in, Shown& shown) {
  const Mesh& mesh = in.mesh;
  std::vector<Eigen::Vector2d> px(mesh.n_vertices());
  for (auto v : mesh.vertices()) px[v.idx()] = view.px(mesh.point(v));
  const DepthBuffer depth(view, mesh, px);
  // How far in front of a line the surface must lie to hide it: a few mm, more for a deep view.
  Range depths;
  for (auto v : mesh.vertices()) depths.add(view.depth(mesh.point(v)));
  const double tol_mm = 2.0 + 0.01 * depths.size() + 1.5 / view.scale;

  ViewSvg svg;
  std::string& out = svg.body;
  out = "<g id=\"" + view.id + "-view\">\n<rect x=\"";
  put_fixed1(out, view.x0);
  out += "\" y=\"";
  put_fixed1(out, view.y0);
  out += "\" width=\"" + std::to_string(view.width_px) + "\" height=\"" +
         std::to_string(view.height_px) + "\" fill=\"#f4f4f4\" stroke=\"#ccc\"/>\n";

  // Faces, farthest first (painter's algorithm; ties by face index), those hidden left out;
  // a run of faces of one colour shares a group.
  std::vector<std::pair<double, int>> order;
  order.reserve(mesh.n_faces());
  for (auto f : mesh.faces()) {
    if (in.options.cull_hidden && !depth.face_visible(f.idx(), 0.1)) continue;
    double d = 0;
    for (auto v : mesh.fv_range(f)) d += view.depth(mesh.point(v));
    order.push_back({d, f.idx()});
  }
  std::sort(order.begin(), order.end());
  std::vector<int> code(order.size());
  for (size_t k = 0; k < order.size(); ++k) {
    const auto f = mesh.face_handle(order[k].second);
    double b = 0;
    for (auto v : mesh.fv_range(f)) b += in.bdm[v.idx()];
    const int level = level_of(b / 3, in.values);
    const bool pale = in.region && (*in.region)[f.idx()] == 0;
    shown.pale = shown.pale || pale;
    code[k] = level == kLevels ? 2 * kLevels : level + (pale ? kLevels : 0);
  }
  out += "<g class=\"faces\" transform=\"scale(0.1)\">\n";
  out.reserve(out.size() + 40 * order.size());
  for (size_t k = 0; k < order.size();) {
    size_t end = k;
    while (end < order.size() && code[end] == code[k]) ++end;
    const std::string cls = face_class(code[k]);
    const bool group = end - k > 1;
    if (group) out += "<g class=\"" + cls + "\">\n";
    for (; k < end; ++k) {
      std::array<std::array<long, 2>, 3> t;
      int i = 0;
      for (auto v : mesh.fv_range(mesh.face_handle(order[k].second)))
        t[i++] = {std::lround(px[v.idx()].x() * 10), std::lround(px[v.idx()].y() * 10)};
      out += group ? "<path d=\"" : "<path class=\"" + cls + "\" d=\"";
      put_face(out, t);
      out += "\"/>\n";
    }
    if (group) out += "</g>\n";
  }
  out += "</g>\n";

  // Region outlines and the surface's boundary, where nothing hides them.
  std::string d;
  for (auto e : mesh.edges()) {
    const auto h = mesh.halfedge_handle(e, 0);
    const auto f0 = mesh.face_handle(h), f1 = mesh.face_handle(mesh.opposite_halfedge_handle(h));
    bool line = !f0.is_valid() || !f1.is_valid();
    if (!line && in.region) line = (*in.region)[f0.idx()] != (*in.region)[f1.idx()];
    if (!line) continue;
    const auto a = mesh.from_vertex_handle(h), b = mesh.to_vertex_handle(h);
    if (!depth.visible(0.5 * (mesh.point(a) + mesh.point(b)), tol_mm)) continue;
    d += 'M';
    put_xy(d, px[a.idx()]);
    d += 'L';
    put_xy(d, px[b.idx()]);
  }
  if (!d.empty()) out += "<path class=\"outline\" d=\"" + d + "\"/>\n";

  // Channels: stretches behind the surface thin and dashed, standing off thick and warm.
  const double limit = in.options.standoff_limit_mm;
  Labels labels(view);
  std::string dots, ids;
  out += "<g class=\"channels\">\n";
  for (const auto& c : in.channels) {
    out += "<g class=\"channel\" data-id=\"" + xml_escape(c.id) + "\">\n";
    const size_t n = c.points.size();
    double max_standoff = 0;
    for (double x : c.standoff_mm)
      if (std::isfinite(x)) max_standoff = std::max(max_standoff, x);
    std::vector<bool> seen(n);
    for (size_t i = 0; i < n; ++i) seen[i] = depth.visible(c.points[i], tol_mm + max_standoff);
    auto stands_off = [&](size_t i) { return !c.standoff_mm.empty() && c.standoff_mm[i] > limit; };
    std::vector<Stretch> kind(n > 0 ? n - 1 : 0);
    for (size_t i = 0; i + 1 < n; ++i)
      kind[i] = !seen[i] && !seen[i + 1]             ? Stretch::kBehind
                : stands_off(i) || stands_off(i + 1) ? Stretch::kStandoff
                                                     : Stretch::kAxis;
    for (Stretch k : {Stretch::kBehind, Stretch::kAxis, Stretch::kStandoff})
      for (size_t i = 0; i < kind.size();) {
        if (kind[i] != k) {
          ++i;
          continue;
        }
        size_t j = i;
        while (j < kind.size() && kind[j] == k) ++j;
        out += std::string("<polyline class=\"") + class_of(k) + "\" points=\"";
        for (size_t m = i; m <= j; ++m) {
          if (m > i) out += ' ';
          put_xy(out, view.px(c.points[m]), ',');
        }
        out += "\"/>\n";
        shown.behind = shown.behind || k == Stretch::kBehind;
        shown.standoff = shown.standoff || k == Stretch::kStandoff;
        i = j;
      }
    out += "</g>\n";
    if (n > 0) {
      const Eigen::Vector2d p = view.px(c.points.front());
      dots += "<circle cx=\"";
      put_fixed1(dots, p.x());
      dots += "\" cy=\"";
      put_fixed1(dots, p.y());
      dots += std::string("\" r=\"2.5\" fill=\"") + kChannelColour + "\"/>\n";
      labels.put(ids, p, "id", 13, c.id, true);
    }
  }
  // Failed checks: a circle at every place (faint where the surface hides it), a label where
  // there is room for one.
  std::string rings, names;
  for (const auto& c : in.channels)
    for (const auto& m : c.marks) {
      const Eigen::Vector2d p = view.px(m.at);
      rings += depth.visible(m.at, tol_mm) ? "<circle class=\"mark\" cx=\""
                                           : "<circle class=\"mark hidden\" cx=\"";
      put_fixed1(rings, p.x());
      rings += "\" cy=\"";
      put_fixed1(rings, p.y());
      rings += "\" r=\"4\"/>\n";
      labels.put(names, p, "marklabel", 11, m.label, false);
      ++shown.marks;
    }
  svg.overlay = rings + dots + ids + names;
  out += "</g>\n</g>\n";

  // The view's name above its box, its screen axes below.
  std::string& key = svg.overlay;
  key += "<text class=\"view\" x=\"";
  put_fixed1(key, view.x0);
  key += "\" y=\"";
  put_fixed1(key, view.y0 - 8);
  key += "\">" + xml_escape(view.label) + "</text>\n" + axes_key(view);
  return svg;
}

/// A round length for the scale bar: about a quarter of `extent_mm`, at most `max_px` long.
double scale_bar_mm(double extent_mm, double scale, double max_px) {
  double len = 1;
  for (double c : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 5000.0})
    if (c <= 0.25 * extent_mm && c * scale <= max_px) len = c;
  return len;
}

/// The colour bar (max at the top) with ticks in mm, the legend and the scale bar below it.
std::string draw_panel(double x, double y, double bar_h, const Range& values, const Shown& shown,
                       const MapOptions& o, double scale, double extent_mm) {
  const double standoff_limit_mm = o.standoff_limit_mm;
  std::string out = "<g id=\"colour-bar\">\n";
  constexpr double w = 18;
  out += "<text class=\"view\" x=\"";
  put_fixed1(out, x);
  out += "\" y=\"";
  put_fixed1(out, y - 14);
  out += "\">" + xml_escape(o.value_name + " (" + o.value_unit + ")") + "</text>\n";
  for (int i = 0; i < kLevels; ++i) {
    out += "<rect class=\"c" + std::to_string(i) + "\" stroke-width=\"0\" x=\"";
    put_fixed1(out, x);
    out += "\" y=\"";
    put_fixed1(out, y + bar_h * (kLevels - 1 - i) / kLevels);
    out += "\" width=\"18\" height=\"";
    put_fixed1(out, bar_h / kLevels + 0.6);  // overlapping: no seams between the bands
    out += "\"/>\n";
  }
  char b[256];
  std::snprintf(b, sizeof b,
                "<rect x=\"%.1f\" y=\"%.1f\" width=\"18\" height=\"%.1f\" fill=\"none\" "
                "stroke=\"#444\"/>\n",
                x, y, bar_h);
  out += b;
  // Ticks: the two ends exactly, round values between them unless they crowd an end.
  const double step = nice_step(values.size(), 5);
  const int decimals = std::max(1, 1 - static_cast<int>(std::floor(std::log10(step))));
  std::vector<double> ticks = {values.lo};
  if (values.size() > 0) {
    for (double t = std::ceil(values.lo / step) * step; t < values.hi; t += step)
      if (t - values.lo > 0.3 * step && values.hi - t > 0.3 * step) ticks.push_back(t);
    ticks.push_back(values.hi);
  }
  for (double t : ticks) {
    const double ty =
        values.size() > 0 ? y + bar_h * (values.hi - t) / values.size() : y + bar_h / 2;
    std::snprintf(b, sizeof b, "<path d=\"M%.1f %.1fh5\" stroke=\"#444\"/>\n", x + w, ty);
    out += b;
    std::snprintf(b, sizeof b, "<text class=\"tick\" x=\"%.1f\" y=\"%.1f\">", x + w + 8, ty + 4);
    out += b + fixed(t, decimals) + "</text>\n";
  }
  out += "</g>\n";

  out += "<g id=\"legend\">\n";
  double ly = y + bar_h + 34;
  auto entry = [&](const std::string& swatch, const std::string& text) {
    std::snprintf(b, sizeof b, "<g transform=\"translate(%.1f %.1f)\">", x, ly);
    out += b + swatch + "<text class=\"small\" x=\"40\" y=\"4\">" + text + "</text></g>\n";
    ly += 22;
  };
  entry("<path class=\"axis\" d=\"M0 0h30\"/>", "channel axis");
  if (shown.behind) entry("<path class=\"behind\" d=\"M0 0h30\"/>", "behind the surface");
  if (shown.standoff)
    entry("<path class=\"standoff\" d=\"M0 0h30\"/>",
          "standoff &gt; " + short_number(standoff_limit_mm) + " mm");
  entry("<path class=\"outline\" d=\"M0 0h30\"/>", "region border, edge");
  if (shown.pale)
    entry("<rect class=\"p40\" x=\"0\" y=\"-6\" width=\"30\" height=\"12\"/>", "paler: no channel");
  if (shown.marks)
    entry("<circle class=\"mark\" cx=\"15\" cy=\"0\" r=\"4\"/>",
          "failed check (" + std::to_string(shown.marks / 2) +
              (shown.marks > 2 ? " places)" : " place)"));
  out += "</g>\n";

  const double len = scale_bar_mm(extent_mm, scale, 150);
  std::snprintf(b, sizeof b,
                "<g id=\"scale-bar\"><path d=\"M%.1f %.1fv6h%.1fv-6\" fill=\"none\" "
                "stroke=\"#222\" stroke-width=\"1.5\"/><text class=\"small\" x=\"%.1f\" "
                "y=\"%.1f\">%s mm</text></g>\n",
                x, ly + 8, len * scale, x + len * scale + 8, ly + 18, short_number(len).c_str());
  out += b;
  return out;
}

void check_inputs(const MapSurface& s, const std::vector<MapChannel>& channels,
                  const MapOptions& o) {
  const std::string what = "map of " + s.name + ": ";
  if (!s.mesh || s.mesh->n_faces() == 0)
    throw ExportError(what + "no mesh, or a mesh without faces");
  if (!s.bdm || s.bdm->size() != s.mesh->n_vertices())
    throw ExportError(what + "boundary distances for " + std::to_string(s.bdm ? s.bdm->size() : 0) +
                      " of " + std::to_string(s.mesh->n_vertices()) + " vertices");
  if (s.face_region && s.face_region->size() != s.mesh->n_faces())
    throw ExportError(what + "regions for " + std::to_string(s.face_region->size()) + " of " +
                      std::to_string(s.mesh->n_faces()) + " faces");
  for (const auto& c : channels)
    if (!c.standoff_mm.empty() && c.standoff_mm.size() != c.points.size())
      throw ExportError(what + "channel " + c.id + ": standoff for " +
                        std::to_string(c.standoff_mm.size()) + " of " +
                        std::to_string(c.points.size()) + " points");
  if (!o.draw.allFinite() || o.draw.norm() < 1e-12)
    throw ExportError(what + "the draw direction is zero or not finite");
  if (!(o.width_px >= 400) || !(o.max_view_height_px >= 100))
    throw ExportError(what + "a picture narrower than 400 px or views lower than 100 px");
}

}  // namespace

std::string surface_map_svg(const MapSurface& s, const std::vector<MapChannel>& channels,
                            const MapOptions& o) {
  check_inputs(s, channels, o);
  const Mesh& mesh = *s.mesh;
  const Vec3 draw = o.draw.normalized();
  // Screen right of the top view: +x where it can be (the part's own frame), else +y.
  Vec3 u = Vec3::UnitX() - Vec3::UnitX().dot(draw) * draw;
  if (u.norm() < 0.1) u = Vec3::UnitY() - Vec3::UnitY().dot(draw) * draw;
  u.normalize();
  const Vec3 v = draw.cross(u);

  // Everything drawn: the surface, the channels and the marks.
  std::vector<Vec3> drawn;
  for (auto vh : mesh.vertices()) drawn.push_back(mesh.point(vh));
  for (const auto& c : channels) {
    drawn.insert(drawn.end(), c.points.begin(), c.points.end());
    for (const auto& m : c.marks) drawn.push_back(m.at);
  }
  auto range_along = [&](const Vec3& axis) {
    Range r;
    for (const auto& p : drawn) r.add(p.dot(axis));
    return r;
  };

  View top{"top", "top, seen from " + direction_name(draw), u, v, draw, {}, {}};
  top.across = range_along(u);
  top.along = range_along(v);
  // The side view looks along the shorter horizontal extent, so it shows the longer profile:
  // from +u (screen right +v) or from −v (screen right +u); right × up = towards either way.
  View side = top.across.size() <= top.along.size() ? View{"side", "", v, draw, u, {}, {}}
                                                    : View{"side", "", u, draw, -v, {}, {}};
  side.label = "side, seen from " + direction_name(side.towards);
  side.across = range_along(side.right);
  side.along = range_along(side.up);

  // Layout (px): the title; the two views in one scale, each with its screen axes below; the
  // colour bar, legend and scale bar on the right.
  constexpr double margin = 24, header = 92, gap = 40, panel = 230, pad = 14, footer = 56;
  const double avail = std::max(100.0, o.width_px - 2 * margin - 2 * gap - panel - 4 * pad);
  const double widths = std::max(1e-6, top.across.size() + side.across.size());
  const double heights = std::max(1e-6, std::max(top.along.size(), side.along.size()));
  // px per mm; at most 1000, so that a surface of (next to) no extent still gets finite numbers.
  const double scale = std::min({avail / widths, o.max_view_height_px / heights, 1000.0});
  for (View* w : {&top, &side}) {
    w->scale = scale;
    w->pad = pad;
    w->width_px = static_cast<int>(std::ceil(w->across.size() * scale + 2 * pad));
    w->height_px = static_cast<int>(std::ceil(w->along.size() * scale + 2 * pad));
    w->y0 = header;
  }
  top.x0 = margin;
  side.x0 = margin + top.width_px + gap;
  const double views_h = std::max(top.height_px, side.height_px);
  const double bar_h = std::clamp(views_h * 0.6, 160.0, 360.0);
  const double panel_x = side.x0 + side.width_px + gap;
  const double panel_h = 6 + bar_h + 34 + 6 * 22 + 30;
  const int height = static_cast<int>(std::ceil(header + std::max(views_h + footer, panel_h)));
  const int width = static_cast<int>(std::ceil(o.width_px));

  const Range values = bdm_range(*s.bdm);
  const Inputs in{mesh, *s.bdm, s.face_region, channels, values, o};
  Shown shown;
  const ViewSvg top_svg = draw_view(top, in, shown);
  const ViewSvg side_svg = draw_view(side, in, shown);

  std::string out;
  out.reserve(top_svg.body.size() + side_svg.body.size() + 16384);
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) +
         "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 " + std::to_string(width) +
         " " + std::to_string(height) + "\">\n";
  out += style_block();
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
  out += "<text class=\"title\" x=\"" + fixed1(margin) + "\" y=\"34\">" + xml_escape(s.name) +
         "</text>\n";
  out += "<text class=\"small\" x=\"" + fixed1(margin) + "\" y=\"56\">" +
         std::to_string(mesh.n_faces()) + " faces, " + std::to_string(channels.size()) +
         (channels.size() == 1 ? " channel" : " channels") + ", " + xml_escape(o.value_name) + " " +
         fixed1(values.lo) + " to " + fixed1(values.hi) + " " + xml_escape(o.value_unit) +
         "; draw direction " + direction_name(draw) + "</text>\n";
  out += top_svg.body;
  out += side_svg.body;
  out += "<g id=\"labels\">\n" + top_svg.overlay + side_svg.overlay + "</g>\n";
  out += draw_panel(panel_x, header + 6, bar_h, values, shown, o, scale,
                    std::max(top.across.size(), side.across.size()));
  out += "</svg>\n";
  return out;
}

}  // namespace spiralcool
