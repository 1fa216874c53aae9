// Projection onto a sorted constraint stack: hierarchical damped-least-squares IK in x.
//
// The algorithm of r2op.plan.projection (Section IV-B of the r2op paper): task-priority
// damped least squares, the global constraints solved together first and the relative ones
// added one level at a time; bounds by saturation; random null-space kicks when the merit
// stalls, random restarts when a stage cannot be solved. Levels are compared
// lexicographically, so a failed projection returns the state that keeps the most important
// levels. Randomness comes only from the seed of each call.
#pragma once

#include <Eigen/Cholesky>
#include <cstdint>
#include <string>
#include <vector>

#include "constraint.hpp"

namespace r2op {

// A small deterministic generator (splitmix64) with Gaussian and uniform draws.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return (next() >> 11) * (1.0 / 9007199254740992.0); }
  double normal() {
    if (spare_ready_) {
      spare_ready_ = false;
      return spare_;
    }
    double u, v, s;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double factor = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * factor;
    spare_ready_ = true;
    return u * factor;
  }

 private:
  std::uint64_t state_;
  double spare_ = 0.0;
  bool spare_ready_ = false;
};

struct ProjectionOptions {
  double position_tolerance = 1e-5;     // [m]
  double orientation_tolerance = 1e-5;  // [rad]
  int max_iterations = 60;
  double damping = 1e-3;
  double nullspace_damping = 1e-6;
  double margin = 1.0;
  double max_step = 0.5;  // [rad or m] per coordinate and iteration
  double max_position_error = 0.3;
  double max_orientation_error = 1.0;
  bool saturate = true;
  int stall_iterations = 5;
  double stall_ratio = 0.95;
  int max_kicks = 2;
  double kick_size = 0.2;
  int max_restarts = 8;
  double restart_sigma = 0.5;
};

struct ProjectionResult {
  VecX x;
  bool success = false;
  int iterations = 0;
  int restarts = 0;
  int failed_level = -1;  // first violated level, -1 on success
  int stage_depth = 0;    // levels in the stage that failed
  double worst_violation = 0.0;
  double failed_position = 0.0;     // the failed level's worst position violation [m]
  double failed_orientation = 0.0;  // and orientation violation [rad]
};

// Prioritised damped least squares: v (n) for tasks [(J_k, e_k)], each level solved in the
// null space of the levels above it (see r2op.plan.projection.hierarchical_dls).
inline VecX hierarchical_dls(const std::vector<MatX>& jacobians, const std::vector<VecX>& errors,
                             double damping, int n, double nullspace_damping,
                             std::vector<MatX>* projectors = nullptr) {
  VecX v = VecX::Zero(n);
  MatX projector;
  bool identity = true;
  const double damping_sq = damping * damping;
  const double null_sq = nullspace_damping * nullspace_damping;
  const std::size_t last = jacobians.size() - 1;
  for (std::size_t k = 0; k < jacobians.size(); ++k) {
    const MatX& jac = jacobians[k];
    if (projectors) projectors->push_back(identity ? MatX::Identity(n, n) : projector);
    const MatX projected = identity ? jac : MatX(jac * projector);
    MatX gram = projected * projected.transpose();
    MatX system = gram;
    system.diagonal().array() += damping_sq;
    const VecX rhs = k ? VecX(errors[k] - jac * v) : errors[k];
    v += projected.transpose() * Eigen::LLT<MatX>(system).solve(rhs);
    if (k == last) break;
    gram.diagonal().array() += null_sq;
    const MatX reduction = projected.transpose() * Eigen::LLT<MatX>(gram).solve(projected);
    if (identity) {
      projector = MatX::Identity(n, n) - reduction;
      identity = false;
    } else {
      projector -= reduction;
    }
  }
  return v;
}

// A sorted stack over one ambient space: constraints grouped into levels of priority, solved
// in stages (each stage a prefix of the levels).
class Stack {
 public:
  Stack(Space& space, std::vector<Constraint> constraints, std::vector<std::vector<int>> levels,
        std::vector<int> stages, VecX lower, VecX upper)
      : space_(space),
        constraints_(std::move(constraints)),
        levels_(std::move(levels)),
        stages_(std::move(stages)),
        lower_(std::move(lower)),
        upper_(std::move(upper)) {
    for (Constraint& c : constraints_) c.prepare();
    rows_ = 0;
    for (const Constraint& c : constraints_) rows_ += c.rows;
    for (const auto& level : levels_)
      for (int index : level)
        if (index < 0 || index >= static_cast<int>(constraints_.size()))
          throw std::invalid_argument("a level names a constraint that does not exist");
    for (int depth : stages_)
      if (depth < 1 || depth > static_cast<int>(levels_.size()))
        throw std::invalid_argument("a stage is deeper than the hierarchy");
    const int n = space_.dimension();
    if (lower_.size() != n || upper_.size() != n)
      throw std::invalid_argument("bounds must have the space's dimension");
    evaluations_.resize(constraints_.size());
  }

  Space& space() { return space_; }
  const std::vector<Constraint>& constraints() const { return constraints_; }
  int rows() const { return rows_; }

  // Every constraint at x (no Jacobian): (position, orientation) violation of each.
  void violations(const VecX& x, VecX& position, VecX& orientation) {
    space_.place(x);
    position.resize(constraints_.size());
    orientation.resize(constraints_.size());
    for (std::size_t k = 0; k < constraints_.size(); ++k) {
      constraints_[k].evaluate(space_, false, options.margin, evaluations_[k]);
      position[k] = evaluations_[k].position_violation;
      orientation[k] = evaluations_[k].orientation_violation;
    }
  }

  // The stacked residuals (equality: the coordinates) at x.
  VecX function(const VecX& x, bool equality) {
    space_.place(x);
    VecX out(std::max(rows_, 1));
    out.setZero();
    int row = 0;
    for (std::size_t k = 0; k < constraints_.size(); ++k) {
      constraints_[k].evaluate(space_, false, options.margin, evaluations_[k]);
      const Evaluation& e = evaluations_[k];
      out.segment(row, e.coordinates.size()) = equality ? e.coordinates : e.residual;
      row += static_cast<int>(e.coordinates.size());
    }
    return out;
  }

  // ∂function/∂x (rows × dimension).
  MatX jacobian(const VecX& x, bool equality) {
    space_.place(x);
    MatX out = MatX::Zero(std::max(rows_, 1), space_.dimension());
    int row = 0;
    for (std::size_t k = 0; k < constraints_.size(); ++k) {
      const Constraint& c = constraints_[k];
      c.evaluate(space_, true, options.margin, evaluations_[k]);
      const Evaluation& e = evaluations_[k];
      if (equality)
        out.middleRows(row, c.rows) = e.jacobian;
      else
        out.middleRows(row, c.rows) = c.residual_derivative(e.coordinates) * e.jacobian;
      row += c.rows;
    }
    return out;
  }

  ProjectionResult project(const VecX& x0, std::uint64_t seed) {
    Random random(seed);
    ProjectionResult result;
    VecX x = x0.cwiseMax(lower_).cwiseMin(upper_);
    std::vector<std::vector<int>> stage;
    for (int depth : stages_) {
      stage.assign(levels_.begin(), levels_.begin() + depth);
      const VecX start = x;
      Attempt best;
      bool solved = false;
      VecX seed_x = start;
      while (true) {
        Attempt attempt = descend(seed_x, stage, random, result.iterations);
        if (!best.valid || attempt.rank < best.rank) best = attempt;
        if (attempt.first_violated < 0) {
          solved = true;
          break;
        }
        if (result.restarts >= options.max_restarts) break;
        result.restarts += 1;
        seed_x = perturb(start, random, result.restarts);
      }
      if (!solved) {
        result.x = best.x;
        result.success = false;
        result.failed_level = best.first_violated;
        result.stage_depth = depth;
        result.worst_violation = best.worst;
        result.failed_position = best.failed_position;
        result.failed_orientation = best.failed_orientation;
        return result;
      }
      x = best.x;
      result.worst_violation = best.worst;
    }
    result.x = x;
    result.success = true;
    return result;
  }

  // True when every constraint holds at x within (position, orientation) tolerances.
  bool satisfied(const VecX& x, double position_tolerance, double orientation_tolerance) {
    space_.place(x);
    for (std::size_t k = 0; k < constraints_.size(); ++k) {
      constraints_[k].evaluate(space_, false, options.margin, evaluations_[k]);
      if (evaluations_[k].position_violation > position_tolerance ||
          evaluations_[k].orientation_violation > orientation_tolerance)
        return false;
    }
    return true;
  }

  ProjectionOptions options;

 private:
  struct Attempt {
    bool valid = false;
    VecX x;
    std::vector<double> rank;
    int first_violated = -1;
    double worst = 0.0;
    double failed_position = 0.0;
    double failed_orientation = 0.0;
  };

  bool violated(const Evaluation& e) const {
    return e.position_violation > options.position_tolerance ||
           e.orientation_violation > options.orientation_tolerance;
  }

  // Evaluate the levels at x; fills rank and first violated level of `attempt`.
  void assess(const VecX& x, const std::vector<std::vector<int>>& levels, bool jacobian,
              Attempt& attempt) {
    space_.place(x);
    attempt.valid = true;
    attempt.x = x;
    attempt.rank.assign(levels.size(), 0.0);
    attempt.first_violated = -1;
    attempt.worst = 0.0;
    for (std::size_t l = 0; l < levels.size(); ++l) {
      double sum = 0.0, position = 0.0, orientation = 0.0;
      bool any = false;
      for (int index : levels[l]) {
        Evaluation& e = evaluations_[index];
        constraints_[index].evaluate(space_, jacobian, options.margin, e);
        sum += e.position_violation + e.orientation_violation;
        position = std::max(position, e.position_violation);
        orientation = std::max(orientation, e.orientation_violation);
        attempt.worst = std::max({attempt.worst, e.position_violation, e.orientation_violation});
        any = any || violated(e);
      }
      if (any) {
        attempt.rank[l] = sum;
        if (attempt.first_violated < 0) {
          attempt.first_violated = static_cast<int>(l);
          attempt.failed_position = position;
          attempt.failed_orientation = orientation;
        }
      }
    }
  }

  void tasks(const std::vector<std::vector<int>>& levels, std::vector<MatX>& jacobians,
             std::vector<VecX>& errors) const {
    jacobians.clear();
    errors.clear();
    const int n = space_.dimension();
    for (const auto& level : levels) {
      int rows = 0;
      for (int index : level) rows += constraints_[index].rows;
      if (!rows) continue;
      MatX jac(rows, n);
      VecX err(rows);
      int row = 0;
      for (int index : level) {
        const Evaluation& e = evaluations_[index];
        const int m = constraints_[index].rows;
        if (!m) continue;
        const int n_pos = constraints_[index].n_position;
        double scale = 1.0;
        if (n_pos) {
          const double norm = e.error.head(n_pos).norm();
          if (norm > options.max_position_error) scale = options.max_position_error / norm;
        }
        if (m > n_pos) {
          const double peak = e.error.tail(m - n_pos).cwiseAbs().maxCoeff();
          if (peak > options.max_orientation_error)
            scale = std::min(scale, options.max_orientation_error / peak);
        }
        jac.middleRows(row, m) = e.jacobian;
        err.segment(row, m) = scale * e.error;
        row += m;
      }
      jacobians.push_back(std::move(jac));
      errors.push_back(std::move(err));
    }
  }

  VecX limit(const VecX& v) const {
    const double peak = v.size() ? v.cwiseAbs().maxCoeff() : 0.0;
    return peak > options.max_step ? VecX(v * (options.max_step / peak)) : v;
  }

  // One limited step from x (the levels evaluated at x with Jacobians).
  VecX step(const VecX& x, const std::vector<std::vector<int>>& levels) {
    std::vector<MatX> jacobians;
    std::vector<VecX> errors;
    tasks(levels, jacobians, errors);
    const int n = space_.dimension();
    if (jacobians.empty()) return x;
    VecX v = limit(hierarchical_dls(jacobians, errors, options.damping, n, options.nullspace_damping));
    if (options.saturate) {
      for (int round = 0; round < 2; ++round) {
        const VecX target = x + v;
        std::vector<int> fixed, keep;
        for (int k = 0; k < n; ++k) {
          if (target[k] > upper_[k] || target[k] < lower_[k])
            fixed.push_back(k);
          else
            keep.push_back(k);
        }
        if (fixed.empty()) break;
        VecX fixed_v(fixed.size());
        for (std::size_t k = 0; k < fixed.size(); ++k)
          fixed_v[k] = std::clamp(target[fixed[k]], lower_[fixed[k]], upper_[fixed[k]]) - x[fixed[k]];
        std::vector<MatX> reduced(jacobians.size());
        std::vector<VecX> reduced_errors(jacobians.size());
        for (std::size_t l = 0; l < jacobians.size(); ++l) {
          const MatX& jac = jacobians[l];
          MatX kept(jac.rows(), keep.size());
          VecX err = errors[l];
          for (std::size_t k = 0; k < keep.size(); ++k) kept.col(k) = jac.col(keep[k]);
          for (std::size_t k = 0; k < fixed.size(); ++k) err -= jac.col(fixed[k]) * fixed_v[k];
          reduced[l] = std::move(kept);
          reduced_errors[l] = std::move(err);
        }
        VecX free_v = keep.empty() ? VecX() :
            hierarchical_dls(reduced, reduced_errors, options.damping,
                             static_cast<int>(keep.size()), options.nullspace_damping);
        v.setZero();
        for (std::size_t k = 0; k < keep.size(); ++k) v[keep[k]] = free_v[k];
        for (std::size_t k = 0; k < fixed.size(); ++k) v[fixed[k]] = fixed_v[k];
        v = limit(v);
      }
    }
    return (x + v).cwiseMax(lower_).cwiseMin(upper_);
  }

  // x moved by a random velocity in the null space of the satisfied levels (evaluated at x).
  VecX kick(const VecX& x, const std::vector<std::vector<int>>& satisfied, Random& random) {
    const int n = space_.dimension();
    VecX v(n);
    for (int k = 0; k < n; ++k) v[k] = random.normal() * options.kick_size;
    int rows = 0;
    for (const auto& level : satisfied)
      for (int index : level) rows += constraints_[index].rows;
    if (rows) {
      Attempt at;
      assess(x, satisfied, true, at);
      MatX jac(rows, n);
      int row = 0;
      for (const auto& level : satisfied)
        for (int index : level) {
          const int m = constraints_[index].rows;
          jac.middleRows(row, m) = evaluations_[index].jacobian;
          row += m;
        }
      MatX system = jac * jac.transpose();
      system.diagonal().array() += options.nullspace_damping * options.nullspace_damping;
      v -= jac.transpose() * Eigen::LLT<MatX>(system).solve(jac * v);
    }
    return (x + limit(v)).cwiseMax(lower_).cwiseMin(upper_);
  }

  // x with Gaussian noise of restart × restart_sigma on the joint coordinates.
  VecX perturb(const VecX& x, Random& random, int restart) {
    VecX out = x;
    const double sigma = options.restart_sigma * restart;
    for (int k = space_.offset(); k < x.size(); ++k)
      out[k] = std::clamp(x[k] + random.normal() * sigma, lower_[k], upper_[k]);
    return out;
  }

  Attempt descend(VecX x, const std::vector<std::vector<int>>& levels, Random& random,
                  int& iterations) {
    std::vector<double> history;
    double lowest = std::numeric_limits<double>::infinity();
    int kicks = 0;
    Attempt best, current;
    for (int iteration = 0; iteration <= options.max_iterations; ++iteration) {
      assess(x, levels, true, current);
      double merit = 0.0;
      for (double r : current.rank) merit += r;
      lowest = std::min(lowest, merit);
      if (!best.valid || current.rank < best.rank) best = current;
      if (current.first_violated < 0) {
        iterations += iteration;
        return current;
      }
      if (iteration == options.max_iterations) break;
      history.push_back(lowest);
      const std::size_t window = static_cast<std::size_t>(options.stall_iterations);
      const bool stalled = history.size() > window &&
                           history.back() > options.stall_ratio * history[history.size() - 1 - window];
      if (stalled) {
        if (kicks >= options.max_kicks) {
          iterations += iteration;
          return best;
        }
        kicks += 1;
        history.clear();
        const std::vector<std::vector<int>> satisfied(levels.begin(), levels.begin() + current.first_violated);
        x = kick(best.x, satisfied, random);
        continue;
      }
      x = step(x, levels);
    }
    iterations += options.max_iterations;
    return best;
  }

  Space& space_;
  std::vector<Constraint> constraints_;
  std::vector<std::vector<int>> levels_;
  std::vector<int> stages_;
  VecX lower_, upper_;
  int rows_ = 0;
  std::vector<Evaluation> evaluations_;
};

}  // namespace r2op
