#include "kinematics/forward_kinematics.hpp"

#include <Eigen/Geometry>
#include <limits>

#include "common/model_params.hpp"
#include "robotics/kinematics/forward_kinematics.hpp"
#include "robotics/kinematics/jacobian.hpp"

namespace ganglion::components {

namespace {}  // namespace

ForwardKinematics::ForwardKinematics() = default;
ForwardKinematics::~ForwardKinematics() = default;

std::vector<ParamSpec> ForwardKinematics::param_specs() {
  return {
      model_param(),
      param::string("frame").doc("name of the model frame to publish (e.g. 'flange')"),
  };
}

void ForwardKinematics::on_configure(const Params& params) {
  model_ = std::make_unique<Model>(load_model_param(params));
  frame_ = frame_index_param(params, *model_);
  data_ = std::make_unique<Data>(*model_);
}

UpdateStatus ForwardKinematics::update(const Tick&) noexcept {
  if (!state.is_fresh()) return UpdateStatus::kOk;
  const JointState& s = state.value();
  const int n = model_->nq();
  if (s.size() != n || s.qdot.size() != n) {
    fault("state has the wrong number of joints for the model");
    return UpdateStatus::kFault;
  }
  if (!s.q.allFinite() || !s.qdot.allFinite()) {
    fault("state is not finite");
    return UpdateStatus::kFault;
  }
  const Eigen::Isometry3d& T = frame_forward_kinematics(*model_, *data_, s.q, frame_);
  Pose& p = pose.value();
  p.position = T.translation();
  p.orientation = Eigen::Quaterniond(T.linear());
  p.orientation.normalize();
  pose.commit();
  const Jacobian& J = frame_jacobian(*model_, *data_, frame_, ReferenceFrame::kWorldAligned);
  Twist& v = twist.value();
  v.linear.noalias() = J.topRows<3>() * s.qdot;
  v.angular.noalias() = J.bottomRows<3>() * s.qdot;
  twist.commit();
  return UpdateStatus::kOk;
}

}  // namespace ganglion::components
