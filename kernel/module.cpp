// Python bindings of the planner kernel: r2op.plan._kernel (see r2op/plan/kernel.py).
#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include "projection.hpp"

namespace nb = nanobind;
using namespace nb::literals;
using namespace r2op;

using ArrayIn = nb::ndarray<const double, nb::ndim<1>, nb::device::cpu>;
using Array1 = nb::ndarray<double, nb::ndim<1>, nb::device::cpu>;
using Array2 = nb::ndarray<double, nb::ndim<2>, nb::device::cpu>;
using Transform = Eigen::Matrix4d;

namespace {

Tree make_tree(const std::vector<int>& parents, const std::vector<int>& kinds,
               const std::vector<Vec3>& axes, const std::vector<Transform>& placements,
               const std::vector<int>& iq, const std::vector<int>& iv,
               const std::vector<int>& frame_joints,
               const std::vector<Transform>& frame_placements, int nq, int nv) {
  const std::size_t n = parents.size();
  if (kinds.size() != n || axes.size() != n || placements.size() != n || iq.size() != n ||
      iv.size() != n)
    throw std::invalid_argument("every joint needs a parent, kind, axis, placement and index");
  if (frame_joints.size() != frame_placements.size())
    throw std::invalid_argument("every frame needs a joint and a placement");
  Tree tree;
  tree.nq = nq;
  tree.nv = nv;
  for (std::size_t j = 0; j < n; ++j) {
    Joint joint;
    joint.parent = parents[j];
    if (kinds[j] < 0 || kinds[j] > 3) throw std::invalid_argument("unknown joint kind");
    joint.kind = static_cast<JointKind>(kinds[j]);
    joint.axis = axes[j];
    joint.rotation = placements[j].topLeftCorner<3, 3>();
    joint.translation = placements[j].topRightCorner<3, 1>();
    joint.iq = iq[j];
    joint.iv = iv[j];
    const int width = joint.kind == JointKind::free_flyer ? 7 : (joint.kind == JointKind::universe ? 0 : 1);
    const int rates = joint.kind == JointKind::free_flyer ? 6 : width;
    if (width && (joint.iq < 0 || joint.iq + width > nq || joint.iv < 0 || joint.iv + rates > nv))
      throw std::invalid_argument("a joint's configuration or velocity index is out of range");
    tree.joints.push_back(joint);
  }
  for (std::size_t f = 0; f < frame_joints.size(); ++f) {
    Frame frame;
    frame.joint = frame_joints[f];
    frame.rotation = frame_placements[f].topLeftCorner<3, 3>();
    frame.translation = frame_placements[f].topRightCorner<3, 1>();
    tree.frames.push_back(frame);
  }
  tree.check();
  return tree;
}

Constraint make_constraint(int frame, const Transform& frame_offset, int base,
                           const Transform& base_offset, const Transform& target, int volume,
                           const Vec3& half, double radius, double half_length,
                           const std::vector<Vec3>& vertices,
                           const std::vector<Eigen::Vector3i>& triangles,
                           std::optional<Vec3> orientation) {
  Constraint c;
  c.frame = frame;
  c.frame_rotation = frame_offset.topLeftCorner<3, 3>();
  c.frame_translation = frame_offset.topRightCorner<3, 1>();
  c.base = base;
  c.base_rotation = base_offset.topLeftCorner<3, 3>();
  c.base_translation = base_offset.topRightCorner<3, 1>();
  c.target_rotation = target.topLeftCorner<3, 3>();
  c.target_translation = target.topRightCorner<3, 1>();
  if (volume < 0 || volume > 4) throw std::invalid_argument("unknown volume kind");
  c.volume = static_cast<Volume>(volume);
  c.half = half;
  c.radius = radius;
  c.half_length = half_length;
  if (c.volume == Volume::mesh) c.mesh.build(vertices, triangles);
  c.has_orientation = orientation.has_value();
  if (orientation) c.tolerance = *orientation;
  c.prepare();
  return c;
}

VecX as_vector(const ArrayIn& a) {
  VecX out(a.shape(0));
  for (std::size_t k = 0; k < a.shape(0); ++k) out[k] = a(k);
  return out;
}

void check_frame(const Space& space, int frame) {
  if (frame < -1 || frame >= static_cast<int>(space.tree().frames.size()))
    throw std::invalid_argument("frame index out of range");
}

}  // namespace

NB_MODULE(_kernel, m) {
  m.doc() = "The compiled kernel of r2op's planner: kinematics, constraints, projection.";

  nb::class_<Tree>(m, "Tree")
      .def(nb::new_(&make_tree), "parents"_a, "kinds"_a, "axes"_a, "placements"_a, "iq"_a,
           "iv"_a, "frame_joints"_a, "frame_placements"_a, "nq"_a, "nv"_a)
      .def_prop_ro("joints", [](const Tree& t) { return t.joints.size(); })
      .def_prop_ro("frames", [](const Tree& t) { return t.frames.size(); })
      .def_ro("nq", &Tree::nq)
      .def_ro("nv", &Tree::nv);

  nb::class_<Space>(m, "Space")
      .def(nb::init<const Tree&, const VecX&, const std::vector<int>&, bool>(), "tree"_a,
           "start"_a, "joint_q"_a, "floating"_a, nb::keep_alive<1, 2>())
      .def_prop_ro("dimension", &Space::dimension)
      .def_prop_ro("offset", &Space::offset)
      .def("to_q", &Space::to_q, "x"_a)
      .def("to_x", &Space::to_x, "q"_a)
      .def("to_q_many",
           [](const Space& s, const MatX& xs) {
             MatX out(xs.rows(), s.start().size());
             for (Eigen::Index k = 0; k < xs.rows(); ++k) out.row(k) = s.to_q(xs.row(k).transpose());
             return out;
           },
           "xs"_a)
      .def("velocities",
           [](const Space& s, const MatX& xs, const MatX& xdots) {
             if (xs.rows() != xdots.rows() || xs.cols() != xdots.cols())
               throw std::invalid_argument("one velocity per point");
             MatX out(xs.rows(), s.tree().nv);
             for (Eigen::Index k = 0; k < xs.rows(); ++k)
               out.row(k) = s.velocity(xs.row(k).transpose(), xdots.row(k).transpose());
             return out;
           },
           "xs"_a, "xdots"_a, "Pinocchio velocities (N × nv) of moving along xdots at xs.")
      .def("frame_pose",
           [](Space& s, const VecX& x, int frame) {
             check_frame(s, frame);
             s.place(x);
             const Placement p = s.frame_placement(frame);
             Transform t = Transform::Identity();
             t.topLeftCorner<3, 3>() = p.rotation;
             t.topRightCorner<3, 1>() = p.translation;
             return t;
           },
           "x"_a, "frame"_a)
      .def("frame_jacobian",
           [](Space& s, const VecX& x, int frame) {
             check_frame(s, frame);
             s.place(x);
             Mat6X out = Mat6X::Zero(6, s.dimension());
             s.add_point_jacobian(s.tree().frames[frame].joint, s.frame_placement(frame).translation, 1.0, out);
             return MatX(out);
           },
           "x"_a, "frame"_a, "6 × dimension Jacobian [linear; angular] of a frame (world axes).");

  nb::class_<Constraint>(m, "Constraint")
      .def(nb::new_(&make_constraint), "frame"_a, "frame_offset"_a, "base"_a, "base_offset"_a,
           "target"_a, "volume"_a, "half"_a, "radius"_a, "half_length"_a, "vertices"_a,
           "triangles"_a, "orientation"_a.none())
      .def_ro("rows", &Constraint::rows)
      .def_ro("n_position", &Constraint::n_position);

  nb::class_<ProjectionOptions>(m, "ProjectionOptions")
      .def(nb::init<>())
      .def_rw("position_tolerance", &ProjectionOptions::position_tolerance)
      .def_rw("orientation_tolerance", &ProjectionOptions::orientation_tolerance)
      .def_rw("max_iterations", &ProjectionOptions::max_iterations)
      .def_rw("damping", &ProjectionOptions::damping)
      .def_rw("nullspace_damping", &ProjectionOptions::nullspace_damping)
      .def_rw("margin", &ProjectionOptions::margin)
      .def_rw("max_step", &ProjectionOptions::max_step)
      .def_rw("max_position_error", &ProjectionOptions::max_position_error)
      .def_rw("max_orientation_error", &ProjectionOptions::max_orientation_error)
      .def_rw("saturate", &ProjectionOptions::saturate)
      .def_rw("stall_iterations", &ProjectionOptions::stall_iterations)
      .def_rw("stall_ratio", &ProjectionOptions::stall_ratio)
      .def_rw("max_kicks", &ProjectionOptions::max_kicks)
      .def_rw("kick_size", &ProjectionOptions::kick_size)
      .def_rw("max_restarts", &ProjectionOptions::max_restarts)
      .def_rw("restart_sigma", &ProjectionOptions::restart_sigma);

  nb::class_<ProjectionResult>(m, "ProjectionResult")
      .def_ro("x", &ProjectionResult::x)
      .def_ro("success", &ProjectionResult::success)
      .def_ro("iterations", &ProjectionResult::iterations)
      .def_ro("restarts", &ProjectionResult::restarts)
      .def_ro("failed_level", &ProjectionResult::failed_level)
      .def_ro("stage_depth", &ProjectionResult::stage_depth)
      .def_ro("worst_violation", &ProjectionResult::worst_violation)
      .def_ro("failed_position", &ProjectionResult::failed_position)
      .def_ro("failed_orientation", &ProjectionResult::failed_orientation);

  nb::class_<Stack>(m, "Stack")
      .def(nb::init<Space&, std::vector<Constraint>, std::vector<std::vector<int>>,
                    std::vector<int>, VecX, VecX>(),
           "space"_a, "constraints"_a, "levels"_a, "stages"_a, "lower"_a, "upper"_a,
           nb::keep_alive<1, 2>())
      .def_rw("options", &Stack::options)
      .def_prop_ro("rows", &Stack::rows)
      .def("project", &Stack::project, "x"_a, "seed"_a)
      .def("function", &Stack::function, "x"_a, "equality"_a)
      .def("jacobian", &Stack::jacobian, "x"_a, "equality"_a)
      .def("function_into",
           [](Stack& s, const ArrayIn& x, Array1 out, bool equality) {
             const VecX value = s.function(as_vector(x), equality);
             if (out.shape(0) == static_cast<std::size_t>(value.size())) {
               for (Eigen::Index k = 0; k < value.size(); ++k) out(k) = value[k];
             } else {  // more rows than the co-dimension allows: keep the norm
               for (std::size_t k = 0; k < out.shape(0); ++k) out(k) = 0.0;
               if (out.shape(0)) out(0) = value.norm();
             }
           },
           "x"_a, "out"_a, "equality"_a)
      .def("jacobian_into",
           [](Stack& s, const ArrayIn& x, Array2 out, bool equality) {
             const MatX value = s.jacobian(as_vector(x), equality);
             if (out.shape(0) != static_cast<std::size_t>(value.rows()) ||
                 out.shape(1) != static_cast<std::size_t>(value.cols()))
               throw std::invalid_argument("the Jacobian output has the wrong shape");
             for (Eigen::Index i = 0; i < value.rows(); ++i)
               for (Eigen::Index j = 0; j < value.cols(); ++j) out(i, j) = value(i, j);
           },
           "x"_a, "out"_a, "equality"_a)
      .def("violations",
           [](Stack& s, const VecX& x) {
             VecX position, orientation;
             s.violations(x, position, orientation);
             return std::make_pair(position, orientation);
           },
           "x"_a)
      .def("worst_many",
           [](Stack& s, const MatX& xs) {
             VecX position = VecX::Zero(xs.rows()), orientation = VecX::Zero(xs.rows());
             VecX p, o;
             for (Eigen::Index k = 0; k < xs.rows(); ++k) {
               s.violations(xs.row(k).transpose(), p, o);
               if (p.size()) {
                 position[k] = p.maxCoeff();
                 orientation[k] = o.maxCoeff();
               }
             }
             return std::make_pair(position, orientation);
           },
           "xs"_a)
      .def("satisfied", &Stack::satisfied, "x"_a, "position_tolerance"_a, "orientation_tolerance"_a)
      .def("evaluate",
           [](Stack& s, const VecX& x, int index, bool jacobian, double margin) {
             if (index < 0 || index >= static_cast<int>(s.constraints().size()))
               throw std::invalid_argument("constraint index out of range");
             s.space().place(x);
             Evaluation e;
             s.constraints()[index].evaluate(s.space(), jacobian, margin, e);
             return std::make_tuple(e.coordinates, e.residual, e.error, e.jacobian,
                                    e.position_violation, e.orientation_violation);
           },
           "x"_a, "index"_a, "jacobian"_a = true, "margin"_a = 1.0,
           "(coordinates, residual, error, Jacobian, position and orientation violation) of one "
           "constraint at x.");

  m.def("hierarchical_dls",
        [](const std::vector<MatX>& jacobians, const std::vector<VecX>& errors, double damping,
           int n, double nullspace_damping) {
          if (jacobians.size() != errors.size() || jacobians.empty())
            throw std::invalid_argument("one error per Jacobian, at least one level");
          std::vector<MatX> projectors;
          VecX v = hierarchical_dls(jacobians, errors, damping, n, nullspace_damping, &projectors);
          return std::make_pair(v, projectors);
        },
        "jacobians"_a, "errors"_a, "damping"_a, "n"_a, "nullspace_damping"_a);
}
