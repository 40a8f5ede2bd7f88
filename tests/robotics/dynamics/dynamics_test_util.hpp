#pragma once
/// @file dynamics_test_util.hpp
/// Helpers of the dynamics suites: the shipped models with their inertias,
/// the mixed tree with inertias, and the Lagrangian computed from the
/// kinematics module only (frame Jacobians of each centre of mass), so that
/// it shares no code with RNEA/CRBA/ABA.

#include <random>
#include <string>
#include <vector>

#include "robotics/kinematics/forward_kinematics.hpp"
#include "robotics/kinematics/jacobian.hpp"
#include "robotics/model/data.hpp"
#include "robotics/model/dh_loader.hpp"
#include "robotics/model/urdf_loader.hpp"
#include "robotics_test_util.hpp"

namespace ganglion::test {

/// A shipped model by its path under configs/models/, or "mixed".
inline Model load_dynamics_model(const std::string& file) {
  if (file == "mixed") {
    // mixed_test_model() has massless bodies: give each a distinct, valid inertia.
    Model m = mixed_test_model();
    for (std::size_t i = 0; i < m.inertias.size(); ++i) {
      const double k = 1.0 + 0.3 * static_cast<double>(i);
      Inertia& in = m.inertias[i];
      in.mass = 0.7 * k;
      in.com = Eigen::Vector3d(0.05 * k, -0.03, 0.02 * k);
      const Eigen::Matrix3d A =
          Eigen::AngleAxisd(0.4 * k, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
      in.inertia = A * Eigen::Vector3d(0.01 * k, 0.02, 0.025).asDiagonal() * A.transpose();
    }
    return m;
  }
  const std::string path = model_path(file);
  return path.ends_with(".urdf") ? load_urdf_file(path) : load_dh_file(path);
}

/// The model files the generic dynamics tests sweep over.
inline const std::vector<std::string>& dynamics_model_files() {
  static const std::vector<std::string> files{
      "panda/panda.urdf", "planar_2r/planar_2r.urdf",     "rrp/rrp.urdf",
      "scara/scara.urdf", "planar_hand/planar_hand.urdf", "mixed"};
  return files;
}

/// Index of the frame at body i's origin.
inline int body_frame(const Model& m, int body) {
  for (int k = 0; k < m.nframes(); ++k) {
    const Frame& f = m.frames[static_cast<std::size_t>(k)];
    if (f.body == body && f.placement.isApprox(Eigen::Isometry3d::Identity())) return k;
  }
  return -1;
}

/// Kinetic energy sum_i 1/2 m_i |v_Ci|^2 + 1/2 w_i^T (R_i Ic_i R_i^T) w_i with
/// v_Ci, w_i from the geometric Jacobian of each centre of mass; J.
inline double jacobian_kinetic_energy(const Model& m, Data& d, const JointVector& q,
                                      const JointVector& qdot) {
  forward_kinematics(m, d, q);
  double T = 0.0;
  for (int i = 0; i < m.nq(); ++i) {
    const Inertia& in = m.inertias[static_cast<std::size_t>(i)];
    const Jacobian& J = frame_point_jacobian(m, d, body_frame(m, i), in.com);
    const Eigen::Vector3d v = J.topRows<3>() * qdot;
    const Eigen::Vector3d w = J.bottomRows<3>() * qdot;
    const Eigen::Matrix3d& R = d.body_pose[static_cast<std::size_t>(i)].linear();
    T += 0.5 * in.mass * v.squaredNorm() + 0.5 * w.dot(R * in.inertia * R.transpose() * w);
  }
  return T;
}

/// Potential energy - sum_i m_i g^T p_Ci; J.
inline double fk_potential_energy(const Model& m, Data& d, const JointVector& q) {
  forward_kinematics(m, d, q);
  double U = 0.0;
  for (int i = 0; i < m.nq(); ++i) {
    const Inertia& in = m.inertias[static_cast<std::size_t>(i)];
    U -= in.mass * m.gravity.dot(d.body_pose[static_cast<std::size_t>(i)] * in.com);
  }
  return U;
}

/// Euler-Lagrange efforts tau = d/dt dL/dqdot - dL/dq by finite differences of
/// L = T - U along q(t) = q + qdot t + qddot t^2 / 2. dL/dqdot is exact by
/// central differences (L is quadratic in qdot).
inline JointVector lagrangian_efforts(const Model& m, const JointVector& q, const JointVector& qd,
                                      const JointVector& qdd) {
  Data d(m);
  const int n = m.nq();
  auto L = [&](const JointVector& qq, const JointVector& vv) {
    return jacobian_kinetic_energy(m, d, qq, vv) - fk_potential_energy(m, d, qq);
  };
  auto momentum = [&](const JointVector& qq, const JointVector& vv, int i) {
    const double h = 1e-3;
    JointVector vp = vv, vm = vv;
    vp[i] += h;
    vm[i] -= h;
    return (L(qq, vp) - L(qq, vm)) / (2.0 * h);
  };
  JointVector tau(n);
  const double dt = 1e-4;
  const JointVector q_plus = q + qd * dt + 0.5 * qdd * dt * dt;
  const JointVector q_minus = q - qd * dt + 0.5 * qdd * dt * dt;
  const JointVector v_plus = qd + qdd * dt;
  const JointVector v_minus = qd - qdd * dt;
  for (int i = 0; i < n; ++i) {
    const double dpdt = (momentum(q_plus, v_plus, i) - momentum(q_minus, v_minus, i)) / (2.0 * dt);
    const double h = 1e-6;
    JointVector qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const double dLdq = (L(qp, qd) - L(qm, qd)) / (2.0 * h);
    tau[i] = dpdt - dLdq;
  }
  return tau;
}

}  // namespace ganglion::test
