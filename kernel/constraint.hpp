// Pose constraints c(i, j): coordinates, residuals, task errors and exact Jacobians in x.
//
// The compiled twin of r2op.plan.constraints.BoundConstraint (whose module docstring states
// the conventions: volume axes are the target frame's, orientation coordinates are a
// swing–twist decomposition about one axis, the residual is the distance outside, the task
// error aims `margin` × the half-width inside each violated bound). Tests compare the two.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "kinematics.hpp"

namespace r2op {

enum class Volume { none = 0, box = 1, sphere = 2, cylinder = 3, mesh = 4 };
enum class Mode { free = 0, swing = 1, twist = 2, full = 3 };

constexpr double kSmallAngle = 1e-4;
constexpr double kPi = 3.14159265358979323846;

// A closed triangle mesh in the target frame: closest points and inside tests.
struct Mesh {
  std::vector<Vec3> a, b, c, ab, ac, normal;
  std::vector<double> d00, d01, d11, denominator;
  double scale = 0.0;  // the smallest half-extent [m]

  void build(const std::vector<Vec3>& vertices, const std::vector<Eigen::Vector3i>& triangles) {
    Vec3 low = Vec3::Constant(std::numeric_limits<double>::infinity()), high = -low;
    for (const Vec3& v : vertices) {
      low = low.cwiseMin(v);
      high = high.cwiseMax(v);
    }
    scale = ((high - low) / 2).minCoeff();
    for (const Eigen::Vector3i& t : triangles) {
      a.push_back(vertices[t[0]]);
      b.push_back(vertices[t[1]]);
      c.push_back(vertices[t[2]]);
      ab.push_back(b.back() - a.back());
      ac.push_back(c.back() - a.back());
      const Vec3 n = ab.back().cross(ac.back());
      if (n.norm() < 1e-12) throw std::invalid_argument("mesh has degenerate triangles");
      normal.push_back(n.normalized());
      d00.push_back(ab.back().dot(ab.back()));
      d01.push_back(ab.back().dot(ac.back()));
      d11.push_back(ac.back().dot(ac.back()));
      denominator.push_back(d00.back() * d11.back() - d01.back() * d01.back());
    }
  }

  // Generalised winding number (Van Oosterom–Strackee solid angles) above 1/2.
  bool contains(const Vec3& p) const {
    double winding = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      const Vec3 pa = a[k] - p, pb = b[k] - p, pc = c[k] - p;
      const double la = pa.norm(), lb = pb.norm(), lc = pc.norm();
      const double numerator = pa.dot(pb.cross(pc));
      const double den = la * lb * lc + pa.dot(pb) * lc + pb.dot(pc) * la + pc.dot(pa) * lb;
      winding += std::atan2(numerator, den);
    }
    return std::abs(winding / (2 * kPi)) > 0.5;
  }

  // The nearest surface point, and D, the Jacobian of (point − nearest).
  Vec3 closest(const Vec3& p, Mat3& derivative) const {
    double best_face = std::numeric_limits<double>::infinity();
    int face = -1;
    double best_edge = std::numeric_limits<double>::infinity();
    Vec3 edge_point = Vec3::Zero(), edge_direction = Vec3::Zero();
    bool edge_interior = false;
    for (std::size_t k = 0; k < a.size(); ++k) {
      const Vec3 ap = p - a[k];
      const double height = ap.dot(normal[k]);
      const double d20 = ap.dot(ab[k]), d21 = ap.dot(ac[k]);
      const double v = (d11[k] * d20 - d01[k] * d21) / denominator[k];
      const double w = (d00[k] * d21 - d01[k] * d20) / denominator[k];
      if (v >= 0 && w >= 0 && v + w <= 1 && height * height < best_face) {
        best_face = height * height;
        face = static_cast<int>(k);
      }
      const Vec3 starts[3] = {a[k], b[k], c[k]};
      const Vec3 edges[3] = {ab[k], c[k] - b[k], a[k] - c[k]};
      for (int e = 0; e < 3; ++e) {
        const double length_sq = edges[e].dot(edges[e]);
        const double s = std::clamp((p - starts[e]).dot(edges[e]) / length_sq, 0.0, 1.0);
        const Vec3 point = starts[e] + s * edges[e];
        const double distance_sq = (p - point).squaredNorm();
        if (distance_sq < best_edge) {
          best_edge = distance_sq;
          edge_point = point;
          edge_interior = s > 0.0 && s < 1.0;
          edge_direction = edges[e] / std::sqrt(length_sq);
        }
      }
    }
    if (face >= 0 && best_face <= best_edge) {
      const Vec3& n = normal[face];
      derivative = n * n.transpose();
      return p - (p - a[face]).dot(n) * n;
    }
    derivative = edge_interior ? Mat3(Mat3::Identity() - edge_direction * edge_direction.transpose())
                               : Mat3(Mat3::Identity());
    return edge_point;
  }
};

// A constraint at one state.
struct Evaluation {
  VecX coordinates, residual, error;
  MatX jacobian;  // rows × dimension (empty when not asked for)
  double position_violation = 0.0;
  double orientation_violation = 0.0;
};

// Swing vector s (⟂ e_axis) of r_err and ∂s/∂ω (see constraints._swing).
inline Vec3 swing(const Mat3& r_err, int axis, Mat3& jac) {
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  const Vec3 u = r_err.col(axis);
  Vec3 c = Vec3::Zero();
  c[i] = -u[j];
  c[j] = u[i];
  const double sigma = std::hypot(c[i], c[j]);
  const double cos_t = u[axis];
  if (sigma < 1e-12 && cos_t < 0) {
    jac.setZero();
    Vec3 out = Vec3::Zero();
    out[i] = kPi;
    return out;
  }
  const double theta = std::atan2(sigma, cos_t);
  double f, g;
  if (theta < kSmallAngle) {
    f = 1.0 + theta * theta / 6;
    g = 1.0 / 3 + 2 * theta * theta / 15;
  } else {
    f = theta / sigma;
    g = (sigma - theta * cos_t) / (sigma * sigma * sigma);
  }
  jac = g * c * c.transpose();
  jac.diagonal().array() += f * cos_t;
  jac.col(axis) -= f * u;
  return f * c;
}

// Twist angle τ ∈ [−π, π] of r_err about e_axis and ∂τ/∂ω (see constraints._twist).
inline double twist(const Mat3& r_err, int axis, Vec3& gradient) {
  Eigen::Quaterniond quat(r_err);
  Eigen::Vector4d xyzw(quat.x(), quat.y(), quat.z(), quat.w());
  if (xyzw[3] < 0) xyzw = -xyzw;
  const double w = xyzw[3], va = xyzw[axis];
  const double norm_sq = w * w + va * va;
  if (norm_sq < 1e-18) {
    gradient.setZero();
    return 0.0;
  }
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  gradient = va * xyzw.head<3>();
  gradient[axis] += w * w;
  gradient[i] += w * xyzw[j];
  gradient[j] -= w * xyzw[i];
  gradient /= norm_sq;
  return 2.0 * std::atan2(va, w);
}

class Constraint {
 public:
  // The constrained frame: a tree frame (or -1 = the world) and an offset from it.
  int frame = -1;
  Mat3 frame_rotation = Mat3::Identity();
  Vec3 frame_translation = Vec3::Zero();
  // The base frame, likewise (for the world: the fixed pose of a world frame).
  int base = -1;
  Mat3 base_rotation = Mat3::Identity();
  Vec3 base_translation = Vec3::Zero();
  // The target T_i_t.
  Mat3 target_rotation = Mat3::Identity();
  Vec3 target_translation = Vec3::Zero();
  Volume volume = Volume::none;
  Vec3 half = Vec3::Zero();  // box half edges [m]
  double radius = 0.0;
  double half_length = 0.0;
  Mesh mesh;
  bool has_orientation = false;
  Vec3 tolerance = Vec3::Zero();  // [rad]; ≥ π or inf = free

  // Derived by prepare().
  Mode mode = Mode::free;
  int axis = 2;
  std::vector<int> swing_axes;
  std::vector<double> tolerances;  // one per orientation row
  int n_position = 0;
  int rows = 0;

  void prepare() {
    n_position = volume == Volume::none ? 0 : 3;
    mode = Mode::free;
    axis = 2;
    swing_axes.clear();
    tolerances.clear();
    if (has_orientation) {
      std::vector<int> bounded, free_axes;
      for (int k = 0; k < 3; ++k) {
        if (std::isfinite(tolerance[k]) && tolerance[k] < kPi)
          bounded.push_back(k);
        else
          free_axes.push_back(k);
      }
      if (bounded.size() == 2) {
        mode = Mode::swing;
        axis = free_axes[0];
        swing_axes = bounded;
      } else if (bounded.size() == 1) {
        mode = Mode::twist;
        axis = bounded[0];
      } else if (bounded.size() == 3) {
        mode = Mode::full;
        // the twist about the loosest axis (ties: the later axis)
        axis = 2;
        for (int k = 1; k >= 0; --k)
          if (tolerance[k] > tolerance[axis]) axis = k;
        for (int k = 0; k < 3; ++k)
          if (k != axis) swing_axes.push_back(k);
      }
      if (mode != Mode::free) {
        for (int k : swing_axes) tolerances.push_back(tolerance[k]);
        if (mode != Mode::swing) tolerances.push_back(tolerance[axis]);
      }
    }
    rows = n_position + static_cast<int>(tolerances.size());
  }

  // The world placement of the constrained frame (with its offset).
  Placement frame_pose(const Space& space) const { return placed(space, frame, frame_rotation, frame_translation); }
  Placement base_pose(const Space& space) const { return placed(space, base, base_rotation, base_translation); }

  // Coordinates, residual, task error, violations and (with `jacobian`) ∂x_c/∂x at the
  // space's placed state.
  void evaluate(const Space& space, bool jacobian, double margin, Evaluation& out) const {
    const Placement f = frame_pose(space);
    const Placement b = base_pose(space);
    const Mat3 world_to_target = target_rotation.transpose() * b.rotation.transpose();
    out.coordinates.resize(rows);
    out.residual.setZero(rows);
    out.error.setZero(rows);
    out.position_violation = 0.0;
    out.orientation_violation = 0.0;
    if (n_position) {
      const Vec3 xp = world_to_target * (f.translation - b.translation) -
                      target_rotation.transpose() * target_translation;
      out.coordinates.head<3>() = xp;
      out.position_violation = position_terms(xp, margin, out.residual, out.error);
    }
    Eigen::Matrix<double, Eigen::Dynamic, 3> rotation_jacobian(rows - n_position, 3);
    if (rows > n_position) {
      const Mat3 r_err = world_to_target * f.rotation;
      int row = n_position;
      if (mode != Mode::twist) {
        Mat3 swing_jacobian;
        const Vec3 s = swing(r_err, axis, swing_jacobian);
        for (int k : swing_axes) {
          out.coordinates[row] = s[k];
          rotation_jacobian.row(row - n_position) = swing_jacobian.row(k);
          ++row;
        }
      }
      if (mode != Mode::swing) {
        Vec3 gradient;
        out.coordinates[row] = twist(r_err, axis, gradient);
        rotation_jacobian.row(row - n_position) = gradient.transpose();
      }
      const double keep = 1.0 - margin;
      for (int k = 0; k < static_cast<int>(tolerances.size()); ++k) {
        const int r = n_position + k;
        const double value = out.coordinates[r];
        const double excess = std::abs(value) - tolerances[k];
        if (excess > 0) {
          const double sign = std::copysign(1.0, value);
          out.residual[r] = sign * excess;
          out.error[r] = sign * keep * tolerances[k] - value;
          out.orientation_violation = std::max(out.orientation_violation, excess);
        }
      }
    }
    if (!jacobian) return;
    Mat6X relative = Mat6X::Zero(6, space.dimension());
    if (frame >= 0) space.add_point_jacobian(space.tree().frames[frame].joint, f.translation, 1.0, relative);
    if (base >= 0) space.add_point_jacobian(space.tree().frames[base].joint, f.translation, -1.0, relative);
    out.jacobian.resize(rows, space.dimension());
    if (n_position) out.jacobian.topRows<3>() = world_to_target * relative.topRows<3>();
    if (rows > n_position)
      out.jacobian.bottomRows(rows - n_position) =
          rotation_jacobian * (world_to_target * relative.bottomRows<3>());
  }

  // ∂residual/∂coordinates (rows × rows, block diagonal).
  MatX residual_derivative(const VecX& coordinates) const {
    MatX out = MatX::Zero(rows, rows);
    if (n_position) out.topLeftCorner<3, 3>() = position_derivative(coordinates.head<3>());
    for (int k = 0; k < static_cast<int>(tolerances.size()); ++k) {
      const int r = n_position + k;
      out(r, r) = std::abs(coordinates[r]) <= tolerances[k] ? 0.0 : 1.0;
    }
    return out;
  }

 private:
  Placement placed(const Space& space, int id, const Mat3& rotation, const Vec3& translation) const {
    if (id < 0) return {rotation, translation};
    const Placement link = space.frame_placement(id);
    return {link.rotation * rotation, link.translation + link.rotation * translation};
  }

  // Rows 0–2 of residual (x − nearest(x)) and error; the distance outside [m].
  double position_terms(const Vec3& x, double margin, VecX& residual, VecX& error) const {
    const double keep = 1.0 - margin;
    switch (volume) {
      case Volume::box: {
        double distance_sq = 0.0;
        for (int k = 0; k < 3; ++k) {
          const double excess = std::abs(x[k]) - half[k];
          if (excess > 0) {
            const double sign = std::copysign(1.0, x[k]);
            residual[k] = sign * excess;
            error[k] = sign * keep * half[k] - x[k];
            distance_sq += excess * excess;
          }
        }
        return std::sqrt(distance_sq);
      }
      case Volume::sphere: {
        const double norm = x.norm();
        if (norm <= radius) return 0.0;
        const Vec3 unit = x / norm;
        residual.head<3>() = x - radius * unit;
        error.head<3>() = keep * radius * unit - x;
        return norm - radius;
      }
      case Volume::cylinder: {
        double radial = 0.0, axial = 0.0;
        const double rho = std::hypot(x[0], x[1]);
        if (rho > radius) {
          const Eigen::Vector2d unit = x.head<2>() / rho;
          residual.head<2>() = x.head<2>() - radius * unit;
          error.head<2>() = keep * radius * unit - x.head<2>();
          radial = rho - radius;
        }
        if (std::abs(x[2]) > half_length) {
          const double sign = std::copysign(1.0, x[2]);
          residual[2] = x[2] - sign * half_length;
          error[2] = sign * keep * half_length - x[2];
          axial = std::abs(x[2]) - half_length;
        }
        return std::hypot(radial, axial);
      }
      case Volume::mesh: {
        if (mesh.contains(x)) return 0.0;
        Mat3 unused;
        const Vec3 nearest = mesh.closest(x, unused);
        const Vec3 offset = x - nearest;
        const double distance = offset.norm();
        residual.head<3>() = offset;
        const Vec3 inward = distance > 0 ? Vec3(-offset / distance) : Vec3::Zero();
        error.head<3>() = nearest + margin * mesh.scale * inward - x;
        return distance;
      }
      case Volume::none:
        break;
    }
    return 0.0;
  }

  Mat3 position_derivative(const Vec3& x) const {
    switch (volume) {
      case Volume::box: {
        Mat3 d = Mat3::Zero();
        for (int k = 0; k < 3; ++k) d(k, k) = std::abs(x[k]) > half[k] ? 1.0 : 0.0;
        return d;
      }
      case Volume::sphere: {
        const double norm = x.norm();
        if (norm <= radius) return Mat3::Zero();
        const Vec3 unit = x / norm;
        const double ratio = radius / norm;
        return (1 - ratio) * Mat3::Identity() + ratio * unit * unit.transpose();
      }
      case Volume::cylinder: {
        Mat3 d = Mat3::Zero();
        const double rho = std::hypot(x[0], x[1]);
        if (rho > radius) {
          const Eigen::Vector2d unit = x.head<2>() / rho;
          const double ratio = radius / rho;
          d.topLeftCorner<2, 2>() =
              (1 - ratio) * Eigen::Matrix2d::Identity() + ratio * unit * unit.transpose();
        }
        d(2, 2) = std::abs(x[2]) > half_length ? 1.0 : 0.0;
        return d;
      }
      case Volume::mesh: {
        if (mesh.contains(x)) return Mat3::Zero();
        Mat3 d;
        mesh.closest(x, d);
        return d;
      }
      case Volume::none:
        break;
    }
    return Mat3::Zero();
  }
};

}  // namespace r2op
