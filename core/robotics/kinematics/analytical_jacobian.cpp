#include "robotics/kinematics/analytical_jacobian.hpp"

#include "robotics/kinematics/jacobian.hpp"
#include "robotics/math/orientation.hpp"

namespace ganglion {

const Jacobian& analytical_jacobian(const Model& model, Data& data, int frame,
                                    EulerConvention convention) {
  const Jacobian& J = frame_jacobian(model, data, frame, ReferenceFrame::kWorldAligned);
  const Frame& f = model.frames[static_cast<std::size_t>(frame)];
  const Eigen::Matrix3d R =
      f.body < 0 ? f.placement.linear()
                 : (data.body_pose[static_cast<std::size_t>(f.body)] * f.placement).linear();
  const Eigen::Matrix3d T = convention == EulerConvention::kRpy
                                ? rpy_rate_map(rpy_from_rotation(R))
                                : zyz_rate_map(zyz_from_rotation(R));
  data.J_analytic.resize(6, model.nq());
  data.J_analytic.topRows<3>() = J.topRows<3>();
  data.J_analytic.bottomRows<3>().noalias() = T.inverse() * J.bottomRows<3>();
  return data.J_analytic;
}

}  // namespace ganglion
