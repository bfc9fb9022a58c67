#include "bending/tube_path.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace spiralcool {

namespace {
constexpr double kDeg = 180.0 / M_PI;
std::string point_name(size_t i) {
  return "point " + std::to_string(i);
}
}  // namespace

LraTable lra_from_path(const TubePath& p) {
  const size_t m = p.points.size();
  if (m < 2) throw InputError("a tube needs a start and an end point");
  for (size_t i = 0; i < m; ++i)
    if (!p.points[i].allFinite()) throw InputError(point_name(i) + ": not a finite coordinate");
  std::vector<Vec3> u(m);  // u[i]: unit direction from point i−1 to point i
  std::vector<double> seg(m, 0.0);
  for (size_t i = 1; i < m; ++i) {
    seg[i] = (p.points[i] - p.points[i - 1]).norm();
    if (!(seg[i] > 1e-9)) throw InputError(point_name(i) + ": zero-length segment");
    u[i] = (p.points[i] - p.points[i - 1]) / seg[i];
  }
  const size_t n = m - 2;  // bends
  std::vector<double> a(n + 2, 0.0), t(n + 2, 0.0);
  std::vector<Vec3> N(n + 2, Vec3::Zero());
  for (size_t i = 1; i <= n; ++i) {
    const double c = std::clamp(u[i].dot(u[i + 1]), -1.0, 1.0);
    a[i] = std::acos(c);
    const Vec3 cross = u[i].cross(u[i + 1]);
    if (!(a[i] > 1e-12) || cross.norm() < 1e-12) {
      if (c < 0)
        throw InputError(point_name(i) + ": the tube reverses (180°); write it as two 90° bends");
      throw InputError(point_name(i) + ": no bend (straight through); drop the point");
    }
    N[i] = cross.normalized();
    if (!(p.clr.size() > i) || !(p.clr[i] > 0) || !std::isfinite(p.clr[i]))
      throw InputError(point_name(i) + ": the bend needs a positive radius");
    t[i] = p.clr[i] * std::tan(0.5 * a[i]);
  }
  LraTable table;
  table.min_straight_mm = std::numeric_limits<double>::infinity();
  table.min_clr_mm = n ? std::numeric_limits<double>::infinity() : 0.0;
  for (size_t i = 1; i <= n + 1; ++i) {
    LraRow row;
    row.bend = static_cast<int>(i);
    row.l = seg[i] - t[i - 1] - (i <= n ? t[i] : 0.0);
    if (row.l < -1e-6)  // a micrometre: rounding in the legs' own construction
      throw InputError(point_name(i) + ": the bends at both ends of this straight overlap by " +
                       std::to_string(-row.l) + " mm");
    row.l = std::max(row.l, 0.0);
    if (i <= n) {
      row.a = a[i] * kDeg;
      row.clr = p.clr[i];
      if (i > 1) {
        double r = std::atan2(N[i - 1].cross(N[i]).dot(u[i]), N[i - 1].dot(N[i])) * kDeg;
        if (r <= -180.0) r += 360.0;
        row.r = r;
      }
      table.cut_length_mm += p.clr[i] * a[i];
      table.min_clr_mm = std::min(table.min_clr_mm, p.clr[i]);
    }
    table.cut_length_mm += row.l;
    table.min_straight_mm = std::min(table.min_straight_mm, row.l);
    table.rows.push_back(row);
  }
  return table;
}

TubePath path_from_lra(const LraTable& table) {
  TubePath p;
  Vec3 at = Vec3::Zero(), heading = Vec3::UnitX(), normal = Vec3::UnitZ();
  p.points.push_back(at);
  p.clr.push_back(0.0);
  double t_prev = 0;
  for (const LraRow& row : table.rows) {
    const bool bend = row.a > 0;
    const double t = bend ? row.clr * std::tan(0.5 * row.a / kDeg) : 0.0;
    at += (t_prev + row.l + t) * heading;
    p.points.push_back(at);
    p.clr.push_back(bend ? row.clr : 0.0);
    if (!bend) break;
    normal = Eigen::AngleAxisd(row.r / kDeg, heading) * normal;
    heading = Eigen::AngleAxisd(row.a / kDeg, normal) * heading;
    // AngleAxis needs unit axes: keep the frame orthonormal, or rounding compounds over hundreds
    // of bends.
    heading.normalize();
    normal = (normal - normal.dot(heading) * heading).normalized();
    t_prev = t;
  }
  p.clr.back() = 0.0;
  return p;
}

double rigid_residual(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  if (a.size() != b.size() || a.empty()) return std::numeric_limits<double>::infinity();
  Vec3 ca = Vec3::Zero(), cb = Vec3::Zero();
  for (size_t i = 0; i < a.size(); ++i) {
    ca += a[i];
    cb += b[i];
  }
  ca /= static_cast<double>(a.size());
  cb /= static_cast<double>(b.size());
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < a.size(); ++i) H += (b[i] - cb) * (a[i] - ca).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  // A proper rotation only: a mirror image must not fit.
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Eigen::Matrix3d R = svd.matrixV() * D * svd.matrixU().transpose();
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, (R * (b[i] - cb) + ca - a[i]).norm());
  return worst;
}

double half_turn_tan(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u0 = (b - a).normalized(), u1 = (c - b).normalized();
  return std::tan(0.5 * std::acos(std::clamp(u0.dot(u1), -1.0, 1.0)));
}

}  // namespace spiralcool
