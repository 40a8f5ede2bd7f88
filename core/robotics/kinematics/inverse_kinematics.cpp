#include "robotics/kinematics/inverse_kinematics.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "robotics/kinematics/forward_kinematics.hpp"
#include "robotics/kinematics/jacobian.hpp"
#include "robotics/math/orientation.hpp"

namespace ganglion {

namespace {

// splitmix64: a tiny, allocation-free generator for the restarts.
std::uint64_t next_random(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double uniform(std::uint64_t& state, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(next_random(state) >> 11) * 0x1.0p-53;
}

void clamp_to_limits(const Model& model, JointVector& q) {
  for (int i = 0; i < model.nq(); ++i) {
    const JointLimits& l = model.joints[static_cast<std::size_t>(i)].limits;
    q[i] = std::clamp(q[i], l.position_min, l.position_max);
  }
}

// The step of one law, given the task rows J (M x n) and error e (M); M = 6
// (pose) or 3 (position) is a template argument so the M x M factorizations
// are fixed-size (unrolled) code.
template <int M>
void differential_step(const Model& model, Data& data, const JointVector& q,
                       const Eigen::Matrix<double, 6, 1>& err, const IkOptions& options) {
  using SquareM = Eigen::Matrix<double, M, M>;
  using VectorM = Eigen::Matrix<double, M, 1>;
  const int n = model.nq();
  const auto J = data.J.template topRows<M>();
  const VectorM e = err.template head<M>();
  JointVector& dq = data.ik_dq;
  dq.resize(n);

  if (options.method == IkMethod::kJacobianTranspose) {
    dq.noalias() = J.transpose() * e;
    const VectorM JJte = J * dq;
    const double denom = JJte.squaredNorm();
    dq *= denom > 0.0 ? e.dot(JJte) / denom : 0.0;
  } else {
    // A0 = J J^T (+ a tiny ridge so the factorization survives rank loss).
    SquareM A0;
    A0.noalias() = J * J.transpose();
    A0.diagonal().array() += 1e-12 * (1.0 + A0.trace());
    const Eigen::LDLT<SquareM> exact(A0);
    double lambda2 = 0.0;
    if (options.method == IkMethod::kDampedLeastSquares) {
      const double w = std::sqrt(std::max(0.0, exact.vectorD().prod()));  // sqrt(det(J J^T))
      const double w0 = options.manipulability_threshold;
      if (w < w0) {
        const double s = 1.0 - w / w0;
        lambda2 = options.damping * options.damping * s * s;
      }
    }
    if (lambda2 > 0.0) {
      SquareM A = A0;
      A.diagonal().array() += lambda2;
      const Eigen::LDLT<SquareM> damped(A);
      const VectorM y = damped.solve(e);
      dq.noalias() = J.transpose() * y;
    } else {
      const VectorM y = exact.solve(e);
      dq.noalias() = J.transpose() * y;
    }
    if (options.nullspace_gain != 0.0) {
      // (I - J+ J) z with the exact pseudo-inverse J+ = J^T (J J^T)^-1, so that
      // the secondary task leaves the primary one alone even while damped.
      const JointVector rest = options.rest.size() == n ? options.rest : model.neutral();
      const JointVector z = options.nullspace_gain * (rest - q);
      const VectorM Jz = J * z;
      const VectorM yz = exact.solve(Jz);
      dq += z;
      dq.noalias() -= J.transpose() * yz;
    }
  }
  const double biggest = dq.cwiseAbs().maxCoeff();
  if (biggest > options.max_step) dq *= options.max_step / biggest;
}

void differential_step(const Model& model, Data& data, const JointVector& q,
                       const Eigen::Matrix<double, 6, 1>& err, const IkOptions& options) {
  if (options.task == IkTask::kPose)
    differential_step<6>(model, data, q, err, options);
  else
    differential_step<3>(model, data, q, err, options);
}

}  // namespace

Eigen::Matrix<double, 6, 1> ik_error(const Model& model, Data& data, const JointVector& q,
                                     int frame, const Eigen::Isometry3d& target, IkTask task) {
  const Eigen::Isometry3d& T = frame_forward_kinematics(model, data, q, frame);
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.translation() - T.translation();
  if (task == IkTask::kPose)
    e.tail<3>() = orientation_error(target.linear(), T.linear());
  else
    e.tail<3>().setZero();
  return e;
}

const JointVector& ik_step(const Model& model, Data& data, const JointVector& q, int frame,
                           const Eigen::Isometry3d& target, const IkOptions& options) {
  assert(q.size() == model.nq());
  const Eigen::Matrix<double, 6, 1> e = ik_error(model, data, q, frame, target, options.task);
  frame_jacobian(model, data, frame, ReferenceFrame::kWorldAligned);
  differential_step(model, data, q, e, options);
  return data.ik_dq;
}

IkResult solve_ik(const Model& model, Data& data, int frame, const Eigen::Isometry3d& target,
                  const JointVector& q_init, const IkOptions& options) {
  assert(q_init.size() == model.nq());
  const int n = model.nq();
  IkResult result;
  std::uint64_t rng = options.seed;
  double best_cost = std::numeric_limits<double>::infinity();

  JointVector& q = data.ik_q;
  q = q_init;
  if (options.respect_limits) clamp_to_limits(model, q);
  for (int attempt = 0; attempt <= options.max_restarts; ++attempt) {
    if (attempt > 0) {
      ++result.restarts;
      for (int i = 0; i < n; ++i) {
        const JointLimits& l = model.joints[static_cast<std::size_t>(i)].limits;
        const double lo = std::isfinite(l.position_min) ? l.position_min : -M_PI;
        const double hi = std::isfinite(l.position_max) ? l.position_max : M_PI;
        q[i] = uniform(rng, lo, hi);
      }
    }
    for (int it = 0; it <= options.max_iterations; ++it) {
      const Eigen::Matrix<double, 6, 1> e = ik_error(model, data, q, frame, target, options.task);
      const double ep = e.head<3>().norm();
      const double eo = e.tail<3>().norm();
      const double cost = ep / options.position_tolerance + eo / options.orientation_tolerance;
      if (cost < best_cost) {
        best_cost = cost;
        data.ik_best_q = q;
        result.position_error = ep;
        result.orientation_error = eo;
      }
      if (ep <= options.position_tolerance && eo <= options.orientation_tolerance) {
        result.status = IkStatus::kConverged;
        result.converged = true;
        return result;
      }
      if (it == options.max_iterations) break;
      frame_jacobian(model, data, frame, ReferenceFrame::kWorldAligned);
      differential_step(model, data, q, e, options);
      q += data.ik_dq;
      if (options.respect_limits) clamp_to_limits(model, q);
      ++result.iterations;
    }
  }
  q = data.ik_best_q;
  result.status = IkStatus::kMaxIterations;
  return result;
}

}  // namespace ganglion
