#include "robotics/dynamics/rnea.hpp"

#include <cassert>

#include "robotics/dynamics/joint_transforms.hpp"

namespace ganglion {

namespace {

// One RNEA pass (Featherstone Table 5.1), in body coordinates, (linear; angular).
// qdot / qddot may be null (zero); g is the gravity to apply (3), m/s^2.
//
// Forward sweep, parents first. Gravity enters as a fictitious base
// acceleration a_0 = (-g; 0), so every body feels it without a separate term:
//   v_i = X_i v_p + S_i qdot_i
//   a_i = X_i a_p + S_i qddot_i + v_i x S_i qdot_i
//   f_i = I_i a_i + v_i x* I_i v_i - f_ext_i
// with I_i v = (h; Ic w + c x h), h = m (v + w x c) the body's momentum.
// Backward sweep, children first:
//   tau_i = S_i^T f_i,   f_p += X_i^T f_i.
void rnea_pass(const Model& model, Data& data, const JointVector& q, const JointVector* qdot,
               const JointVector* qddot, const Eigen::Vector3d& g,
               const SpatialColumns* f_ext = nullptr) {
  assert(q.size() == model.nq() && "rnea: q has the wrong size");
  assert((qdot == nullptr || qdot->size() == model.nq()) && "rnea: qdot has the wrong size");
  assert((qddot == nullptr || qddot->size() == model.nq()) && "rnea: qddot has the wrong size");
  assert((f_ext == nullptr || f_ext->cols() == model.nq()) && "rnea: f_ext has the wrong size");
  const int n = model.nq();
  update_joint_transforms(model, data, q);
  data.tau.resize(n);
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const Joint& joint = model.joints[ui];
    const Eigen::Matrix3d& R = data.joint_rotation[ui];
    const Eigen::Vector3d t = data.joint_translation.col(i);
    Eigen::Vector3d v, w, dv, dw;  // linear / angular velocity and acceleration, body axes
    if (joint.parent < 0) {
      v.setZero();
      w.setZero();
      dv.noalias() = -(R.transpose() * g);
      dw.setZero();
    } else {
      const auto p = joint.parent;
      const Eigen::Vector3d wp = data.body_v.col(p).tail<3>();
      const Eigen::Vector3d dwp = data.body_a.col(p).tail<3>();
      v.noalias() = R.transpose() * (data.body_v.col(p).head<3>() + wp.cross(t));
      w.noalias() = R.transpose() * wp;
      dv.noalias() = R.transpose() * (data.body_a.col(p).head<3>() + dwp.cross(t));
      dw.noalias() = R.transpose() * dwp;
    }
    const double qd = qdot != nullptr ? (*qdot)[i] : 0.0;
    const double qdd = qddot != nullptr ? (*qddot)[i] : 0.0;
    const Eigen::Vector3d& s = joint.axis;
    if (joint.type == JointType::kRevolute) {
      w += qd * s;
      dw += qdd * s + qd * w.cross(s);
      dv += qd * v.cross(s);
    } else {
      v += qd * s;
      dv += qdd * s + qd * w.cross(s);
    }
    data.body_v.col(i) << v, w;
    data.body_a.col(i) << dv, dw;
    // f = I a + v x* (I v).
    const Inertia& in = model.inertias[ui];
    const Eigen::Vector3d h = in.mass * (v + w.cross(in.com));      // linear momentum, kg*m/s
    const Eigen::Vector3d k = in.inertia * w + in.com.cross(h);     // angular momentum, kg*m^2/s
    const Eigen::Vector3d fa = in.mass * (dv + dw.cross(in.com));   // I a, linear part, N
    const Eigen::Vector3d na = in.inertia * dw + in.com.cross(fa);  // I a, angular part, N*m
    data.body_f.col(i).head<3>() = fa + w.cross(h);
    data.body_f.col(i).tail<3>() = na + w.cross(k) + v.cross(h);
    if (f_ext != nullptr) data.body_f.col(i) -= f_ext->col(i);  // the joint carries the rest
  }
  for (int i = n - 1; i >= 0; --i) {
    const auto ui = static_cast<std::size_t>(i);
    const Joint& joint = model.joints[ui];
    const auto f = data.body_f.col(i);
    data.tau[i] = joint.type == JointType::kRevolute ? joint.axis.dot(f.tail<3>())
                                                     : joint.axis.dot(f.head<3>());
    if (qddot != nullptr) data.tau[i] += rotor_inertia(joint) * (*qddot)[i];
    if (joint.parent >= 0) {
      const Eigen::Matrix3d& R = data.joint_rotation[ui];
      const Eigen::Vector3d t = data.joint_translation.col(i);
      const Eigen::Vector3d fp = R * f.head<3>();
      data.body_f.col(joint.parent).head<3>() += fp;
      data.body_f.col(joint.parent).tail<3>() += R * f.tail<3>() + t.cross(fp);
    }
  }
}

}  // namespace

const JointVector& rnea(const Model& model, Data& data, const JointVector& q,
                        const JointVector& qdot, const JointVector& qddot) {
  rnea_pass(model, data, q, &qdot, &qddot, model.gravity);
  return data.tau;
}

const JointVector& rnea(const Model& model, Data& data, const JointVector& q,
                        const JointVector& qdot, const JointVector& qddot,
                        const SpatialColumns& f_ext) {
  rnea_pass(model, data, q, &qdot, &qddot, model.gravity, &f_ext);
  return data.tau;
}

const JointVector& gravity(const Model& model, Data& data, const JointVector& q) {
  rnea_pass(model, data, q, nullptr, nullptr, model.gravity);
  return data.tau;
}

const JointVector& nonlinear_effects(const Model& model, Data& data, const JointVector& q,
                                     const JointVector& qdot) {
  rnea_pass(model, data, q, &qdot, nullptr, model.gravity);
  return data.tau;
}

const JointVector& coriolis_times_qdot(const Model& model, Data& data, const JointVector& q,
                                       const JointVector& qdot) {
  rnea_pass(model, data, q, &qdot, nullptr, Eigen::Vector3d::Zero());
  return data.tau;
}

}  // namespace ganglion
