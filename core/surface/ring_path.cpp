#include "core/surface/ring_path.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <string>
#include <utility>

#include "core/errors.h"
#include "core/format.h"
#include "core/mesh/closest_point.h"
#include "core/surface/boundary_distance.h"
#include "core/surface/contours.h"

namespace spiralcool {

namespace {

// The path's own numbers, in pitches W.
/// The path ends where it would come this close to itself…
constexpr double kStopPitches = 0.75;
/// …at a point more than this far back along it (the turn separation's rule).
constexpr double kAlongPitches = 3.0;
/// The loop along the middle lies this far below the peak (or below the next level).
constexpr double kBelowPeakPitches = 0.05;
/// Inner levels lie this far below m + i·W.
constexpr double kBelowLevelPitches = 0.05;
/// A tip of a loop: where the points this far either side along it come within kTipChordPitches·W.
constexpr double kTipReachPitches = 1.5;
constexpr double kTipChordPitches = 0.75;
/// A thin lane is joined this far past its tip.
constexpr double kPastTipPitches = 0.25;
/// Round a hole no two neighbouring lanes may come closer than this (the separation W/2, and a
/// little)…
constexpr double kNarrowestGapPitches = 0.6;
/// …and no band between them may be wider than this (coverage: 2 × 0.6·W,
/// and a little).
constexpr double kWidestGapPitches = 1.4;
/// A middle loop shorter than this is laid as a lane change into the peak.
constexpr double kShortCapPitches = 2.0;
/// A spur into the peak leaves the innermost loop this many pitches before it closes.
constexpr double kSpurClearPitches = 1.25;
/// The lane change before a spur into the peak is this many pitches long.
constexpr double kSpurLaneChangePitches = 1.5;
/// Points closer than this many mean edge lengths to the previous one are dropped.
constexpr double kMergeEdges = 0.05;
/// Points of a lane change per mean edge length.
constexpr double kLaneChangeSamplesPerEdge = 1.0;

/// One loop the path runs round, or a single point (the peak).
struct Lane {
  std::vector<Vec3> p;
  std::vector<int> face;  // face holding the segment from p[k] to p[k + 1] (cyclically)
  std::vector<double> s;  // arc length at p[k]; s[n] is the loop's length
  double level = 0;       // its value of the map
  bool thin = false;      // followed along one side only, from a tip
  double start = 0;       // arc length where the path joins it
  double end = 0;         // length followed from there

  size_t n() const { return p.size(); }
  bool point() const { return p.size() == 1; }
  double length() const { return s.back(); }

  void measure() {
    s.assign(p.size() + 1, 0.0);
    for (size_t k = 0; k < p.size(); ++k) s[k + 1] = s[k] + (p[(k + 1) % p.size()] - p[k]).norm();
  }
  /// The point at arc length u (taken modulo the length), and the face holding it.
  Vec3 at(double u, int* f = nullptr) const {
    if (point()) {
      if (f) *f = face[0];
      return p[0];
    }
    const double len = length();
    u = std::fmod(u, len);
    if (u < 0) u += len;
    size_t k = std::upper_bound(s.begin(), s.end(), u) - s.begin();
    k = std::min(std::max<size_t>(k, 1), n()) - 1;
    const double seg = s[k + 1] - s[k];
    const double t = seg > 0 ? (u - s[k]) / seg : 0.0;
    if (f) *f = face[k];
    return (1.0 - t) * p[k] + t * p[(k + 1) % n()];
  }
  /// Arc length of the point closest to q.
  double closest(const Vec3& q) const {
    if (point()) return 0.0;
    double best = std::numeric_limits<double>::infinity(), best_u = 0;
    for (size_t k = 0; k < n(); ++k) {
      const Vec3& a = p[k];
      const Vec3 ab = p[(k + 1) % n()] - a;
      const double len2 = ab.squaredNorm();
      const double t = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      const double d = (a + t * ab - q).squaredNorm();
      if (d < best) {
        best = d;
        best_u = s[k] + t * (s[k + 1] - s[k]);
      }
    }
    return best_u;
  }
  double distance(const Vec3& q) const { return (at(closest(q)) - q).norm(); }
  /// The other way round: segment k of the reversed loop is segment n − 2 − k of this one.
  void reverse() {
    const size_t m = n();
    std::vector<Vec3> rp(p.rbegin(), p.rend());
    std::vector<int> rf(m);
    for (size_t k = 0; k < m; ++k) rf[k] = face[(2 * m - 2 - k) % m];
    p.swap(rp);
    face.swap(rf);
    measure();
  }
  /// Appends the points from arc length `from` to `to` (≥ from, at most one length on): the two
  /// ends and every loop point between them.
  template <class Push>
  void emit(double from, double to, Push&& push) const {
    int f = 0;
    Vec3 q = at(from, &f);
    if (!push(q, f)) return;
    const double len = length();
    const double base = std::floor(from / len) * len;
    for (size_t c = 0; c < 3 * n(); ++c) {
      const size_t k = c % n();
      const double u = base + s[k] + static_cast<double>(c / n()) * len;
      if (u <= from + 1e-9) continue;
      if (u >= to - 1e-9) break;
      if (!push(p[k], face[k])) return;
    }
    q = at(to, &f);
    push(q, f);
  }
};

Lane lane_of(const ContourLoop& loop, double level) {
  Lane l;
  l.level = level;
  for (const auto& c : loop.points) {
    l.p.push_back(c.position);
    l.face.push_back(c.face);
  }
  l.measure();
  return l;
}

/// The one significant piece of a level, and its loops.
struct RingLevel {
  double value = 0;
  double peak = 0;
  std::vector<ContourLoop> loops;
};

struct Levels {
  bool ring_simple = false;
  int boundary_loops = 0;
  std::vector<RingLevel> levels;
};

/// Piece of {bdm > level} on the higher side of a contour loop (−1 if none is found).
int piece_of(const Mesh& mesh, const ContourLoop& loop, const SuperlevelPieces& pieces) {
  for (const auto& c : loop.points) {
    const auto h = mesh.halfedge_handle(mesh.edge_handle(c.edge), 0);
    for (auto v : {mesh.from_vertex_handle(h), mesh.to_vertex_handle(h)})
      if (pieces.piece[v.idx()] >= 0) return pieces.piece[v.idx()];
  }
  return -1;
}

Levels ring_levels(const Mesh& mesh, const std::vector<double>& bdm, const SpiralOptions& o) {
  Levels r;
  r.boundary_loops = boundary_loop_count(mesh);
  if (r.boundary_loops < 1 || r.boundary_loops > 2) return r;
  const double W = o.pitch_mm, m = o.margin(), H = o.min_island_height();
  double top = 0;
  for (double v : bdm)
    if (std::isfinite(v)) top = std::max(top, v);
  for (int i = 0; m + i * W - (i > 0 ? kBelowLevelPitches * W : 0.0) < top; ++i) {
    RingLevel level;
    // Inner levels a hair below m + i·W: a ridge that lies exactly on a level (an arm whose width
    // is a multiple of the pitch) is then inside the lane, not left between two.
    level.value = m + i * W - (i > 0 ? kBelowLevelPitches * W : 0.0);
    const SuperlevelPieces pieces = superlevel_pieces(mesh, bdm, level.value);
    int piece = -1, significant = 0;
    for (int p = 0; p < pieces.count(); ++p)
      if (pieces.peak[p] >= level.value + H) {
        piece = p;
        ++significant;
      }
    if (significant == 0) break;
    if (significant > 1) return r;
    level.peak = pieces.peak[piece];
    for (auto& loop : contour(mesh, bdm, level.value).loops)
      if (piece_of(mesh, loop, pieces) == piece) {
        if (!loop.closed || loop.points.size() < 3) return r;
        level.loops.push_back(std::move(loop));
      }
    if (static_cast<int>(level.loops.size()) != r.boundary_loops) return r;
    r.levels.push_back(std::move(level));
  }
  r.ring_simple = !r.levels.empty();
  return r;
}

/// Distance along edges from the longest boundary loop (the outer one of a region with a hole).
std::vector<double> distance_from_outer_loop(const Mesh& mesh) {
  const int nv = static_cast<int>(mesh.n_vertices());
  const BoundaryLoops boundary = boundary_loops(mesh);
  std::vector<int> loop_of(nv, -1);
  for (size_t id = 0; id < boundary.vertices.size(); ++id)
    for (int v : boundary.vertices[id]) loop_of[v] = static_cast<int>(id);
  const int outer = boundary.longest();
  std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int v = 0; v < nv; ++v)
    if (loop_of[v] == outer) {
      dist[v] = 0;
      queue.push({0.0, v});
    }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    for (auto h : mesh.voh_range(mesh.vertex_handle(v))) {
      const int w = mesh.to_vertex_handle(h).idx();
      const double nd = d + mesh.calc_edge_length(h);
      if (nd < dist[w]) {
        dist[w] = nd;
        queue.push({nd, w});
      }
    }
  }
  return dist;
}

/// Mean of a per-vertex field over a contour loop's points.
double mean_over(const Mesh& mesh, const ContourLoop& loop, const std::vector<double>& field) {
  double sum = 0;
  for (const auto& c : loop.points) {
    const auto h = mesh.halfedge_handle(mesh.edge_handle(c.edge), 0);
    sum += (1.0 - c.t) * field[mesh.from_vertex_handle(h).idx()] +
           c.t * field[mesh.to_vertex_handle(h).idx()];
  }
  return loop.points.empty() ? 0.0 : sum / static_cast<double>(loop.points.size());
}

/// Arc lengths of a loop's tips: where the points reach·W either side along it come within
/// kTipChordPitches·W of each other (the loop turns back on itself, round the end of a ridge). At
/// most two, the sharpest first.
std::vector<double> tips_of(const Lane& l, double W) {
  std::vector<double> tips;
  const double reach = kTipReachPitches * W;
  if (l.point() || l.length() < 4 * reach) return tips;
  auto gap = [&](double u) { return (l.at(u - reach) - l.at(u + reach)).norm(); };
  auto sharpest = [&](const std::vector<double>& away) {
    double best = kTipChordPitches * W, best_u = -1;
    for (size_t k = 0; k < l.n(); ++k) {
      bool near = false;
      for (double a : away) {
        double d = std::abs(l.s[k] - a);
        d = std::min(d, l.length() - d);
        near = near || d < 2 * reach;
      }
      if (near) continue;
      const double g = gap(l.s[k]);
      if (g < best) {
        best = g;
        best_u = l.s[k];
      }
    }
    return best_u;
  };
  const double first = sharpest({});
  if (first < 0) return tips;
  tips.push_back(first);
  const double second = sharpest(tips);
  if (second >= 0) tips.push_back(second);
  return tips;
}

/// Turns lane `l` to run the same way round as `ref`: the points of the higher of the two (every
/// point of a level has its closest point on a lower one a pitch away, along the map's gradient),
/// mapped to their closest points on the other, should advance along it.
void align(Lane& l, const Lane& ref, double W) {
  if (l.point() || ref.point()) return;
  constexpr int kSamples = 48;
  const double kAlignJumpMm = W;
  const bool from_l = l.level >= ref.level;
  const Lane& sampled = from_l ? l : ref;
  const Lane& onto = from_l ? ref : l;
  double turn = 0, previous = onto.closest(sampled.at(0));
  for (int k = 1; k <= kSamples; ++k) {
    const double u = onto.closest(sampled.at(sampled.length() * k / kSamples));
    double d = std::fmod(u - previous, onto.length());
    if (d > 0.5 * onto.length()) d -= onto.length();
    if (d < -0.5 * onto.length()) d += onto.length();
    // A jump to another stretch (round a corner of the sampled lane, two stretches of the other
    // may lie equally near) says nothing about the sense.
    if (std::abs(d) < 2.0 * sampled.length() / kSamples + kAlignJumpMm) turn += d;
    previous = u;
  }
  if (turn < 0) l.reverse();
}

/// Where to join the innermost lane `l` so that the lane change into it, over the stretch of
/// `change` before that point, runs beside a stretch of the lane outwards `out` that lies parallel
/// to it: of points every half pitch, the one whose stretch keeps its distance to `out` most even
/// and its closest points on `out` in order (not round a corner, where two stretches of `out` lie
/// equally near). Ties go to the first.
double parallel_start(const Lane& l, const Lane& out, double change, double W) {
  change = std::min(change, l.length() / 3.0);
  const int candidates = std::max(1, static_cast<int>(std::floor(l.length() / (0.5 * W))));
  constexpr int kSamples = 12;
  double best = std::numeric_limits<double>::infinity(), best_u = 0;
  for (int c = 0; c < candidates; ++c) {
    const double u = l.length() * c / candidates;
    double lo = std::numeric_limits<double>::infinity(), hi = 0, back = 0;
    double previous = out.closest(l.at(u - change));
    for (int k = 0; k <= kSamples; ++k) {
      const Vec3 q = l.at(u - change + change * k / kSamples);
      const double v = out.closest(q);
      const double d = (out.at(v) - q).norm();
      lo = std::min(lo, d);
      hi = std::max(hi, d);
      double step = std::fmod(v - previous, out.length());
      if (step > 0.5 * out.length()) step -= out.length();
      if (step < -0.5 * out.length()) step += out.length();
      // Backwards, or a jump to another stretch of `out`.
      if (k > 0)
        back += std::max(0.0, -step) + std::max(0.0, step - 2.0 * change / kSamples - 0.25 * W);
      previous = v;
    }
    const double score = (hi - lo) + back;
    if (score < best - 1e-9) {
      best = score;
      best_u = u;
    }
  }
  return best_u;
}

/// Mean distance from the stretch [from, to] of l to lane ref.
double mean_distance(const Lane& l, double from, double to, const Lane& ref) {
  constexpr int kSamples = 8;
  double sum = 0;
  for (int k = 0; k <= kSamples; ++k) sum += ref.distance(l.at(from + (to - from) * k / kSamples));
  return sum / (kSamples + 1);
}

/// Length followed along a thin lane from its start: to its other tip, or else to where it comes
/// back within kTipChordPitches·W of itself.
double thin_end(const Lane& l, const std::vector<double>& tips, double W) {
  for (double t : tips) {
    double d = std::fmod(t - l.start, l.length());
    if (d < 0) d += l.length();
    if (d > kAlongPitches * W) return d;
  }
  const double stop = kTipChordPitches * W, along = kAlongPitches * W;
  for (size_t k = 0; k < l.n(); ++k) {
    double x = std::fmod(l.s[k] - l.start, l.length());
    if (x < 0) x += l.length();
    const Vec3 q = l.p[k];
    for (size_t j = 0; j < l.n(); ++j) {
      double y = std::fmod(l.s[j] - l.start, l.length());
      if (y < 0) y += l.length();
      if (y < x - along && (l.p[j] - q).norm() < stop) return x;
    }
  }
  return l.length();
}

/// The lanes a ring path runs round, outermost first.
struct Chain {
  bool ok = false;  // the region's levels are rings, and round a hole they fit
  bool hole = false;
  std::vector<Lane> lanes;
  int middle = -1;      // index of the lane along the middle, if one is laid
  int outer_last = -1;  // index of the outer front's innermost loop
  double top_value = 0;
};

/// Whether every point of `lane` (every quarter pitch) lies between lo and hi from the nearest of
/// `others`.
bool gaps_within(const Lane& lane, const std::vector<const Lane*>& others, double lo, double hi,
                 double W) {
  const int n = std::max(8, static_cast<int>(std::ceil(lane.length() / (0.25 * W))));
  for (int k = 0; k < n; ++k) {
    const Vec3 q = lane.at(lane.length() * k / n);
    double d = std::numeric_limits<double>::infinity();
    for (const Lane* o : others) d = std::min(d, o->distance(q));
    if (d < lo || d > hi) return false;
  }
  return true;
}

Chain build_chain(const Mesh& mesh, const std::vector<double>& bdm, const SpiralOptions& o,
                  const RingPathOptions& ro) {
  const double W = o.pitch_mm;
  Chain c;
  const Levels lv = ring_levels(mesh, bdm, o);
  if (!lv.ring_simple) return c;
  c.hole = lv.boundary_loops == 2;
  const bool hole = c.hole;

  // The levels' loops (round a hole: the outer front's inwards, the middle, the hole front's
  // outwards), and the middle where the map rises far above the last one.
  std::vector<Lane>& lanes = c.lanes;
  std::vector<Lane> hole_side;
  std::vector<double> from_outer;
  if (hole) from_outer = distance_from_outer_loop(mesh);
  for (const RingLevel& level : lv.levels) {
    if (!hole) {
      lanes.push_back(lane_of(level.loops[0], level.value));
      continue;
    }
    const bool first_outer =
        mean_over(mesh, level.loops[0], from_outer) <= mean_over(mesh, level.loops[1], from_outer);
    lanes.push_back(lane_of(level.loops[first_outer ? 0 : 1], level.value));
    hole_side.push_back(lane_of(level.loops[first_outer ? 1 : 0], level.value));
  }
  c.outer_last = static_cast<int>(lanes.size()) - 1;
  const RingLevel& top = lv.levels.back();
  c.top_value = top.value;
  const double rise = top.peak - top.value;
  if (rise > ro.cap_pitches * W) {
    const double value = top.value + std::min(W, rise) - kBelowPeakPitches * W;
    ContourLevel cap = contour(mesh, bdm, value);
    const ContourLoop* longest = nullptr;
    for (const auto& loop : cap.loops)
      if (loop.closed && loop.points.size() >= 3 && (!longest || loop.length() > longest->length()))
        longest = &loop;
    Lane lane;
    const bool short_middle = !longest || longest->length() < kShortCapPitches * W;
    if (!short_middle) {
      lane = lane_of(*longest, value);
    } else if (!hole) {
      // A short middle: the path heads into the peak.
      int peak = -1;
      for (auto v : mesh.vertices())
        if (peak < 0 || bdm[v.idx()] > bdm[peak]) peak = v.idx();
      const auto vh = mesh.vertex_handle(peak);
      auto h = mesh.halfedge_handle(vh);
      if (!mesh.face_handle(h).is_valid()) h = mesh.opposite_halfedge_handle(h);
      lane.level = bdm[peak];
      lane.p.push_back(mesh.point(vh));
      lane.face.push_back(mesh.face_handle(h).idx());
      lane.measure();
    }
    // Round a hole a short middle is left out: the two fronts' innermost loops cover it.
    if (!short_middle || (!hole && ro.spur)) {
      c.middle = static_cast<int>(lanes.size());
      lanes.push_back(std::move(lane));
    }
  }
  for (auto it = hole_side.rbegin(); it != hole_side.rend(); ++it) lanes.push_back(std::move(*it));

  // Round a hole the two fronts meet along a ridge: their innermost loops (and the middle between
  // them) must keep clear of each other and leave no band wider than the coverage allows.
  if (hole) {
    const double lo = kNarrowestGapPitches * W, hi = kWidestGapPitches * W;
    const Lane& outer = lanes[c.outer_last];
    const Lane& inner = lanes[c.outer_last + (c.middle >= 0 ? 2 : 1)];
    if (c.middle >= 0) {
      const Lane& mid = lanes[c.middle];
      if (!gaps_within(outer, {&mid, &inner}, lo, hi, W) ||
          !gaps_within(inner, {&mid, &outer}, lo, hi, W) ||
          !gaps_within(mid, {&outer, &inner}, lo, std::numeric_limits<double>::infinity(), W))
        return c;
    } else if (!gaps_within(outer, {&inner}, lo, hi, W) ||
               !gaps_within(inner, {&outer}, lo, hi, W)) {
      return c;
    }
  }
  c.ok = true;
  return c;
}

}  // namespace

bool ring_simple(const Mesh& mesh, const std::vector<double>& bdm, const SpiralOptions& o) {
  if (!(o.pitch_mm > 0)) throw InputError("pitch " + short_number(o.pitch_mm) + " mm: must be > 0");
  return build_chain(mesh, bdm, o, RingPathOptions()).ok;
}

SpiralResult ring_path(const Mesh& mesh, const std::vector<double>& bdm, const SpiralOptions& o,
                       const RingPathOptions& ro) {
  if (!(o.pitch_mm > 0)) throw InputError("pitch " + short_number(o.pitch_mm) + " mm: must be > 0");
  if (bdm.size() != mesh.n_vertices())
    throw InputError("ring path: the BDM has " + std::to_string(bdm.size()) + " values for " +
                     std::to_string(mesh.n_vertices()) + " vertices");
  const double W = o.pitch_mm;
  SpiralResult r;
  r.end = SpiralEnd::kNoContour;
  r.end_value_mm = o.margin();
  Chain chain = build_chain(mesh, bdm, o, ro);
  if (!chain.ok) return r;
  const bool hole = chain.hole;
  std::vector<Lane>& lanes = chain.lanes;
  const int middle = chain.middle;
  // A lane may be thin: the middle, or on a region without hole the innermost lane.
  const int thin_candidate =
      middle >= 0 ? middle : (hole ? -1 : static_cast<int>(lanes.size()) - 1);

  // All lanes the same way round, each turned to its nearest full ring outwards.
  if (thin_candidate >= 0) lanes[thin_candidate].thin = !tips_of(lanes[thin_candidate], W).empty();
  for (size_t j = 1; j < lanes.size(); ++j) {
    int ref = static_cast<int>(j) - 1;
    while (ref > 0 && (lanes[ref].thin || lanes[ref].point())) --ref;
    align(lanes[j], lanes[ref], W);
  }

  // Where the path joins each lane. The innermost lane (the middle, or round a hole without one
  // the outer front's innermost loop) is fixed first, and the lanes outwards of it are joined at
  // their points closest to where the next one inwards is: every point of a level lies a pitch
  // from the level below, so the lane changes stack up a pitch apart (the other way round, from
  // an inlet on the outermost loop, they would not where a loop reaches into an arm the next one
  // does not). A thin lane is joined at the tip whose side lies nearer the ring outwards of it;
  // another at its point nearest start_near, or of largest x (then y, z).
  int fixed = middle >= 0 ? middle : (hole ? chain.outer_last : static_cast<int>(lanes.size()) - 1);
  std::vector<double> tips;
  Lane& first = lanes[fixed];
  if (first.thin) {
    tips = tips_of(first, W);
    const Lane& ref = lanes[std::max(0, fixed - 1)];
    const double reach = kTipReachPitches * W;
    double best = std::numeric_limits<double>::infinity();
    for (double tip : tips) {
      const double d = mean_distance(first, tip + 0.5 * reach, tip + 2 * reach, ref);
      if (d < best) {
        best = d;
        first.start = tip;
      }
    }
    // A little past the tip, on that side: the tip's arc length is where its sides come nearest,
    // not always its apex, and a lane change into the apex from the wrong side would hook round.
    first.start += kPastTipPitches * W;
  } else if (!first.point()) {
    if (o.start_near) {
      first.start = first.closest(*o.start_near);
    } else if (fixed == 0) {
      size_t best = 0;
      for (size_t k = 1; k < first.n(); ++k) {
        const Vec3 &a = first.p[k], &b = first.p[best];
        if (a.x() > b.x() ||
            (a.x() == b.x() && (a.y() > b.y() || (a.y() == b.y() && a.z() > b.z()))))
          best = k;
      }
      first.start = first.s[best];
    } else {
      first.start = parallel_start(first, lanes[fixed - 1], ro.lane_change_pitches * W, W);
    }
  }
  // Beside a thin lane the neighbours are joined a pitch along its side from the tip, not across
  // the tip: there the ring outwards turns round the end of the ridge, and several of its points
  // lie equally near the tip.
  const double beside = first.thin ? W : 0.0;
  for (int j = fixed - 1; j >= 0; --j) {
    Lane& l = lanes[j];
    l.start = l.closest(lanes[j + 1].at(lanes[j + 1].start + (j + 1 == fixed ? beside : 0.0)));
  }
  for (size_t j = 0; j < lanes.size(); ++j) {
    Lane& l = lanes[j];
    if (static_cast<int>(j) > fixed) {
      const Lane& p = lanes[j - 1];
      l.start = l.closest(p.at(p.start + p.end - (p.thin ? std::min(beside, 0.5 * p.end) : 0.0)));
    }
    l.end = l.point() ? 0.0 : (l.thin ? thin_end(l, tips, W) : l.length());
  }

  // The path: each lane from where it is joined to a lane change's length before it is left, the
  // lane change, and the last lane until the path would come back near itself.
  ClosestPointQuery on_surface(mesh);
  std::vector<Vec3> path;
  std::vector<int> faces;
  std::vector<double> along;  // arc length of each path point
  const double stop = kStopPitches * W, back = kAlongPitches * W;
  // Contour points where a level passes next to a vertex lie within a hair of each other: keep
  // one of them, so that no two segments of the axis come closer than they should.
  const double merge = kMergeEdges * average_edge_length(mesh);
  auto push = [&](const Vec3& q, int f) {
    const double a = path.empty() ? 0.0 : along.back() + (q - path.back()).norm();
    if (!path.empty() && (q - path.back()).norm() < merge) return true;
    path.push_back(q);
    faces.push_back(f);
    along.push_back(a);
    return true;
  };
  auto push_last = [&](const Vec3& q, int f) {
    const double a = path.empty() ? 0.0 : along.back() + (q - path.back()).norm();
    for (size_t k = 0; k < path.size() && along[k] < a - back; ++k)
      if ((path[k] - q).norm() < stop) return false;
    return push(q, f);
  };
  const double step = std::max(average_edge_length(mesh) / kLaneChangeSamplesPerEdge, 1e-6);
  double landed = 0;  // length of the stretch the last lane change landed on
  for (size_t j = 0; j < lanes.size(); ++j) {
    const Lane& l = lanes[j];
    r.turn_start.push_back(static_cast<int>(path.size()));
    if (j + 1 == lanes.size()) {
      if (l.point())
        push_last(l.p[0], l.face[0]);
      else
        l.emit(l.start, l.start + l.end, push_last);
      break;
    }
    const Lane& next = lanes[j + 1];
    const double landed_here = landed;
    landed = 0;
    // Before a spur into the peak the lane change is shorter, so that the spur can leave before
    // the stretch it landed on.
    const bool spur_next = j + 2 < lanes.size() && lanes[j + 2].point();
    const double length = (spur_next ? kSpurLaneChangePitches : ro.lane_change_pitches) * W;
    // The lane change as pairs of points (a on this lane, b on the next), blended from a to b.
    // Between two rings the pairs are closest points, taken from the higher lane to the lower:
    // every point of a level lies a pitch from the level below along the map's gradient, while
    // many points of the lower one may share a closest point (round a corner of the higher).
    std::vector<double> on_this, on_next;  // arc lengths from the lane's end / the next's start
    int samples = 0;
    double short_of = 0;
    if (next.point()) {
      // Into the peak: a spur, leaving the lane before the stretch the lane change into it landed
      // on and a little over a pitch before it closes (clear of where it began), turning in over
      // about the way across.
      short_of = std::min(std::max(kSpurClearPitches * W, landed_here), l.end / 3.0);
      const double change = std::min(
          std::max(0.5 * W, (l.at(l.start + l.end - short_of) - next.p[0]).norm()), l.end / 3.0);
      samples = std::max(8, static_cast<int>(std::ceil(change / step)));
      for (int i = 0; i <= samples; ++i)
        on_this.push_back(-short_of - change * (samples - i) / samples);
    } else if (next.thin) {
      const double change = std::min(length, l.end / 3.0);
      samples = std::max(8, static_cast<int>(std::ceil(change / step)));
      for (int i = 0; i <= samples; ++i) on_this.push_back(-change * (samples - i) / samples);
    } else {
      const bool inwards = next.level > l.level + 1e-9;
      const Lane& param = inwards ? next : l;  // the higher lane, whose stretch is sampled
      const Lane& other = inwards ? l : next;
      const double span = inwards ? other.end : other.length();
      double change =
          std::min(length, param.point() ? 0.0 : (inwards ? next.length() : l.end) / 3.0);
      if (!inwards && landed_here > 0) change = std::min(landed_here, l.end / 3.0);
      samples = std::max(8, static_cast<int>(std::ceil(change / step)));
      std::vector<double> own, mapped;
      const double own_end = inwards ? next.start : l.start + l.end;
      const double other_end = inwards ? l.start + l.end : next.start;
      for (int i = 0; i <= samples; ++i) {
        own.push_back(-change * (samples - i) / samples);
        double rel =
            std::fmod(other.closest(param.at(own_end + own.back())) - other_end, other.length());
        if (rel > 0.5 * other.length()) rel -= other.length();
        if (rel < -0.5 * other.length()) rel += other.length();
        mapped.push_back(std::clamp(rel, -span / 3.0, 0.0));
        if (i > 0) mapped[i] = std::max(mapped[i], mapped[i - 1]);
      }
      const double miss = mapped.back();
      for (int i = 0; i <= samples; ++i) mapped[i] -= miss * i / samples;
      on_this = inwards ? mapped : own;
      on_next = inwards ? own : mapped;
      landed = -on_next.front();
    }
    const double leave = l.start + l.end + on_this.front();
    if (!l.point()) l.emit(l.start, leave, push);
    // Into a thin lane along the line its first side comes in on, from beyond the tip: the loop
    // behind the tip is its other side, running the other way.
    Vec3 ahead = Vec3::Zero();
    if (next.thin) ahead = (next.at(next.start + W) - next.at(next.start)).normalized();
    for (int i = 1; i < samples; ++i) {
      const double t = static_cast<double>(i) / samples;
      const Vec3 a = l.at(l.start + l.end + on_this[i]);
      const Vec3 b = next.point() ? next.p[0]
                     : next.thin  ? Vec3(next.at(next.start) - (1.0 - t) * W * ahead)
                                  : next.at(next.start + on_next[i]);
      // Half a straight ramp, half a smooth step: at most 1.25·W/length across, and a kink of
      // 0.5·W/length (2·W: 14°) at either end.
      const double w = 0.5 * t + 0.5 * t * t * (3.0 - 2.0 * t);
      const auto hit = on_surface.closest(a + w * (b - a));
      push(hit.point, hit.face);
    }
  }
  if (path.size() < 2) return SpiralResult{};

  r.points.reserve(path.size());
  for (size_t k = 0; k < path.size(); ++k) {
    SurfacePoint sp;
    sp.face = faces[k];
    sp.position = path[k];
    sp.barycentric = barycentric_in_face(mesh, mesh.face_handle(faces[k]), path[k]);
    r.points.push_back(sp);
    r.bdm.push_back(interpolate(mesh, bdm, mesh.face_handle(faces[k]), sp.barycentric));
  }
  r.length_mm = along.back();
  r.end = middle >= 0 ? SpiralEnd::kPeak : SpiralEnd::kInnermostContour;
  r.end_value_mm = r.bdm.back();
  // Left without channel inside the innermost lane: on a region with a hole the path ends at the
  // hole's side, and the middle is crossed by the ridge's lane instead.
  r.area_inside_mm2 = hole ? 0.0 : area_above(mesh, bdm, std::max(chain.top_value, r.end_value_mm));
  return r;
}

}  // namespace spiralcool
