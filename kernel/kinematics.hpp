// Kinematics of a robot tree in the planner's ambient coordinates x.
//
// Tree: the joints of a pinocchio model (universe, an optional free-flyer root, revolute and
// prismatic joints about any axis) and its frames, copied from Python once per robot.
// Space: one subtask's ambient coordinates (r2op.plan.space.AmbientSpace): x = [p, w, θ] with
// the base position p [m] (configuration coordinates), the base rotation vector w about the
// start orientation R0 (R = R0 exp([w]×)) and the moving joints θ; x = θ when the base is fixed.
// Every other configuration coordinate stays as in the start. Jacobians are with respect to x,
// rows [linear; angular] in world axes, of a point moving with a body.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace r2op {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
using Mat6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

enum class JointKind { universe = 0, free_flyer = 1, revolute = 2, prismatic = 3 };

inline Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// exp([w]×) (Rodrigues).
inline Mat3 exp3(const Vec3& w) {
  const double theta = w.norm();
  if (theta < 1e-12) return Mat3::Identity() + skew(w);
  return Eigen::AngleAxisd(theta, w / theta).toRotationMatrix();
}

// The rotation vector of a rotation matrix (log3), |w| ≤ π.
inline Vec3 log3(const Mat3& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

// Right Jacobian of exp: ω_body = Jr(w) ẇ for R = R0 exp([w]×).
inline Mat3 right_jacobian(const Vec3& w) {
  const double theta = w.norm();
  const Mat3 k = skew(w);
  if (theta < 1e-6) return Mat3::Identity() - 0.5 * k + k * k / 6.0;
  const double t2 = theta * theta;
  return Mat3::Identity() - (1.0 - std::cos(theta)) / t2 * k +
         (theta - std::sin(theta)) / (t2 * theta) * k * k;
}

struct Joint {
  int parent = 0;
  JointKind kind = JointKind::universe;
  Vec3 axis = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();  // placement in the parent joint's frame
  Vec3 translation = Vec3::Zero();
  int iq = -1;  // first configuration index
  int iv = -1;  // first velocity index
};

struct Frame {
  int joint = 0;
  Mat3 rotation = Mat3::Identity();  // placement in the joint's frame
  Vec3 translation = Vec3::Zero();
};

class Tree {
 public:
  std::vector<Joint> joints;
  std::vector<Frame> frames;
  int nq = 0;
  int nv = 0;

  void check() const {
    for (std::size_t j = 1; j < joints.size(); ++j)
      if (joints[j].parent < 0 || joints[j].parent >= static_cast<int>(j))
        throw std::invalid_argument("joints must follow their parents");
    for (const Frame& f : frames)
      if (f.joint < 0 || f.joint >= static_cast<int>(joints.size()))
        throw std::invalid_argument("a frame names a joint that does not exist");
  }
};

// The pose of a point-carrying body: world rotation and position.
struct Placement {
  Mat3 rotation = Mat3::Identity();
  Vec3 translation = Vec3::Zero();
};

class Space {
 public:
  // start: the start configuration (nq); joint_q: configuration index of each moving joint
  // (in x order); floating: the free-flyer base moves (x starts with 6 base coordinates).
  Space(const Tree& tree, const VecX& start, const std::vector<int>& joint_q, bool floating)
      : tree_(tree), start_(start), joint_q_(joint_q), floating_(floating) {
    if (start.size() != tree.nq) throw std::invalid_argument("start has the wrong size");
    offset_ = floating ? 6 : 0;
    dimension_ = offset_ + static_cast<int>(joint_q.size());
    column_.assign(tree.joints.size(), -1);
    for (std::size_t j = 0; j < tree.joints.size(); ++j) {
      const Joint& joint = tree.joints[j];
      if (joint.kind == JointKind::free_flyer) {
        free_flyer_ = static_cast<int>(j);
        if (floating) column_[j] = 0;
      } else if (joint.kind == JointKind::revolute || joint.kind == JointKind::prismatic) {
        for (std::size_t k = 0; k < joint_q.size(); ++k)
          if (joint_q[k] == joint.iq) column_[j] = offset_ + static_cast<int>(k);
      }
    }
    joint_v_.assign(joint_q.size(), -1);
    for (const Joint& joint : tree.joints) {
      if (joint.kind != JointKind::revolute && joint.kind != JointKind::prismatic) continue;
      for (std::size_t k = 0; k < joint_q.size(); ++k)
        if (joint_q[k] == joint.iq) joint_v_[k] = joint.iv;
    }
    if (floating && free_flyer_ < 0) throw std::invalid_argument("the robot has no free-flyer");
    if (free_flyer_ >= 0) {
      const int iq = tree.joints[free_flyer_].iq;
      rotation0_ = quaternion_matrix(start.segment<4>(iq + 3));
    }
    placements_.resize(tree.joints.size());
    q_ = start_;
  }

  int dimension() const { return dimension_; }
  int offset() const { return offset_; }
  const Tree& tree() const { return tree_; }
  const VecX& start() const { return start_; }
  const std::vector<int>& joint_q() const { return joint_q_; }

  static Mat3 quaternion_matrix(const Eigen::Vector4d& xyzw) {
    Eigen::Quaterniond quat(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
    return quat.normalized().toRotationMatrix();
  }

  VecX to_q(const VecX& x) const {
    VecX q = start_;
    write_q(x, q);
    return q;
  }

  void write_q(const VecX& x, VecX& q) const {
    if (floating_) {
      const int iq = tree_.joints[free_flyer_].iq;
      q.segment<3>(iq) = x.head<3>();
      const Eigen::Quaterniond quat(rotation0_ * exp3(x.segment<3>(3)));
      q.segment<4>(iq + 3) << quat.x(), quat.y(), quat.z(), quat.w();
    }
    for (std::size_t k = 0; k < joint_q_.size(); ++k) q[joint_q_[k]] = x[offset_ + k];
  }

  VecX to_x(const VecX& q) const {
    VecX x(dimension_);
    if (floating_) {
      const int iq = tree_.joints[free_flyer_].iq;
      x.head<3>() = q.segment<3>(iq);
      x.segment<3>(3) = log3(rotation0_.transpose() * quaternion_matrix(q.segment<4>(iq + 3)));
    }
    for (std::size_t k = 0; k < joint_q_.size(); ++k) x[offset_ + k] = q[joint_q_[k]];
    return x;
  }

  // The pinocchio velocity (nv) of moving along xdot at x: the base's [R_bᵀ ṗ, Jr(w) ẇ]
  // (base axes) and the joint rates.
  VecX velocity(const VecX& x, const VecX& xdot) const {
    VecX v = VecX::Zero(tree_.nv);
    if (floating_) {
      const int iv = tree_.joints[free_flyer_].iv;
      const Mat3 rotation = rotation0_ * exp3(x.segment<3>(3));
      v.segment<3>(iv) = rotation.transpose() * xdot.head<3>();
      v.segment<3>(iv + 3) = right_jacobian(x.segment<3>(3)) * xdot.segment<3>(3);
    }
    for (std::size_t k = 0; k < joint_v_.size(); ++k) v[joint_v_[k]] = xdot[offset_ + k];
    return v;
  }

  // Forward kinematics at x: the world placement of every joint.
  void place(const VecX& x) {
    write_q(x, q_);
    if (floating_) base_jacobian_ = right_jacobian(x.segment<3>(3));
    place_q();
  }

  // Forward kinematics at the configuration q (nq).
  void place_configuration(const VecX& q) {
    q_ = q;
    place_q();
  }

  const Placement& joint_placement(int j) const { return placements_[j]; }

  Placement frame_placement(int frame) const {
    const Frame& f = tree_.frames[frame];
    const Placement& joint = placements_[f.joint];
    return {joint.rotation * f.rotation, joint.translation + joint.rotation * f.translation};
  }

  // Adds sign × the Jacobian (6 × dimension, [linear; angular], world axes) of the point
  // `point` [m, world] moving with the body of joint `joint` to `out`.
  void add_point_jacobian(int joint, const Vec3& point, double sign, Mat6X& out) const {
    for (int j = joint; j > 0; j = tree_.joints[j].parent) {
      const int c = column_[j];
      if (c < 0) continue;
      const Joint& spec = tree_.joints[j];
      const Placement& at = placements_[j];
      if (spec.kind == JointKind::revolute) {
        const Vec3 w = at.rotation * spec.axis;
        out.block<3, 1>(0, c) += sign * w.cross(point - at.translation);
        out.block<3, 1>(3, c) += sign * w;
      } else if (spec.kind == JointKind::prismatic) {
        out.block<3, 1>(0, c) += sign * (at.rotation * spec.axis);
      } else if (spec.kind == JointKind::free_flyer) {
        const Placement& parent = placements_[spec.parent];
        const Mat3 outer = parent.rotation * spec.rotation;  // axes of the base position
        const Mat3 angular = at.rotation * base_jacobian_;   // ω (world) per ẇ
        out.block<3, 3>(0, c) += sign * outer;
        out.block<3, 3>(0, c + 3) -= sign * skew(point - at.translation) * angular;
        out.block<3, 3>(3, c + 3) += sign * angular;
      }
    }
  }

 private:
  void place_q() {
    placements_[0] = Placement{};
    for (std::size_t j = 1; j < tree_.joints.size(); ++j) {
      const Joint& spec = tree_.joints[j];
      const Placement& parent = placements_[spec.parent];
      Mat3 rotation = parent.rotation * spec.rotation;
      Vec3 translation = parent.translation + parent.rotation * spec.translation;
      switch (spec.kind) {
        case JointKind::free_flyer: {
          translation += rotation * q_.segment<3>(spec.iq);
          rotation = rotation * quaternion_matrix(q_.segment<4>(spec.iq + 3));
          break;
        }
        case JointKind::revolute:
          rotation = rotation * Eigen::AngleAxisd(q_[spec.iq], spec.axis).toRotationMatrix();
          break;
        case JointKind::prismatic:
          translation += rotation * (spec.axis * q_[spec.iq]);
          break;
        case JointKind::universe:
          break;
      }
      placements_[j] = {rotation, translation};
    }
  }

  const Tree& tree_;
  VecX start_;
  std::vector<int> joint_q_;
  std::vector<int> joint_v_;  // velocity index of each moving joint
  bool floating_;
  int offset_ = 0;
  int dimension_ = 0;
  int free_flyer_ = -1;
  Mat3 rotation0_ = Mat3::Identity();
  Mat3 base_jacobian_ = Mat3::Identity();
  std::vector<int> column_;
  std::vector<Placement> placements_;
  VecX q_;
};

}  // namespace r2op
