#include "robotics/model/model.hpp"

#include <cmath>
#include <stdexcept>

namespace ganglion {

namespace {
AxisKind classify_axis(const Eigen::Vector3d& a) {
  if (a == Eigen::Vector3d::UnitX()) return AxisKind::kX;
  if (a == Eigen::Vector3d::UnitY()) return AxisKind::kY;
  if (a == Eigen::Vector3d::UnitZ()) return AxisKind::kZ;
  return AxisKind::kGeneral;
}
// Snaps rounding noise (cos(pi/2) = 6e-17) so axis-aligned placements are exact.
void snap_rotation(Eigen::Isometry3d& T) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      double& x = T.linear()(r, c);
      if (std::abs(x) < 1e-15)
        x = 0.0;
      else if (std::abs(x - 1.0) < 1e-15)
        x = 1.0;
      else if (std::abs(x + 1.0) < 1e-15)
        x = -1.0;
    }
  }
}

PlacementShape classify_placement(const Eigen::Isometry3d& T) {
  PlacementShape shape;
  shape.signed_permutation = true;
  for (int c = 0; c < 3; ++c) {
    int nonzero = 0;
    for (int r = 0; r < 3; ++r) {
      const double x = T.linear()(r, c);
      if (x == 0.0) continue;
      ++nonzero;
      if (x != 1.0 && x != -1.0) shape.signed_permutation = false;
      shape.index[c] = r;
      shape.sign[c] = x;
    }
    if (nonzero != 1) shape.signed_permutation = false;
  }
  return shape;
}

}  // namespace

int Model::add_joint(Joint joint, const Inertia& inertia, const std::string& body_frame_name) {
  const std::string who = "model '" + name + "': joint '" + joint.name + "'";
  if (nq() >= kMaxJoints) {
    throw std::invalid_argument(who + ": the model already has " + std::to_string(nq()) +
                                " joints, the most a JointVector holds is " +
                                std::to_string(kMaxJoints));
  }
  if (joint.parent < -1 || joint.parent >= nq()) {
    throw std::invalid_argument(who + ": parent body " + std::to_string(joint.parent) +
                                " does not exist (expected -1.." + std::to_string(nq() - 1) + ")");
  }
  const double norm = joint.axis.norm();
  if (std::abs(norm - 1.0) > 1e-9) {
    if (norm < 1e-9) throw std::invalid_argument(who + ": axis is zero");
    joint.axis /= norm;
  }
  // Snap near-unit axes so the fast paths apply to "0 0 1" written as 1e-17.
  for (int k = 0; k < 3; ++k) {
    if (std::abs(joint.axis[k]) < 1e-15) joint.axis[k] = 0.0;
  }
  for (const Joint& j : joints) {
    if (j.name == joint.name) throw std::invalid_argument(who + ": duplicate joint name");
  }
  if (joint.limits.position_min > joint.limits.position_max) {
    throw std::invalid_argument(who + ": position_min " +
                                std::to_string(joint.limits.position_min) + " > position_max " +
                                std::to_string(joint.limits.position_max));
  }
  snap_rotation(joint.placement);
  axis_kind.push_back(classify_axis(joint.axis));
  placement_shape.push_back(classify_placement(joint.placement));
  joints.push_back(std::move(joint));
  inertias.push_back(inertia);
  const int index = nq() - 1;
  add_frame(Frame{body_frame_name, index, Eigen::Isometry3d::Identity()});
  return index;
}

int Model::add_frame(Frame frame) {
  if (frame.body < -1 || frame.body >= nq()) {
    throw std::invalid_argument("model '" + name + "': frame '" + frame.name + "' is on body " +
                                std::to_string(frame.body) + ", expected -1.." +
                                std::to_string(nq() - 1));
  }
  if (find_frame(frame.name) >= 0) {
    throw std::invalid_argument("model '" + name + "': duplicate frame name '" + frame.name + "'");
  }
  FrameKind kind = FrameKind::kGeneral;
  if (frame.body < 0)
    kind = FrameKind::kOnBase;
  else if (frame.placement.matrix().isIdentity(0.0))
    kind = FrameKind::kBodyOrigin;
  else if (frame.placement.linear().isIdentity(0.0))
    kind = FrameKind::kTranslated;
  frame_kind.push_back(kind);
  frames.push_back(std::move(frame));
  return nframes() - 1;
}

int Model::find_frame(std::string_view frame_name) const {
  for (int i = 0; i < nframes(); ++i) {
    if (frames[static_cast<std::size_t>(i)].name == frame_name) return i;
  }
  return -1;
}

int Model::frame_id(std::string_view frame_name) const {
  const int id = find_frame(frame_name);
  if (id < 0) {
    throw std::out_of_range("model '" + name + "': no frame named '" + std::string(frame_name) +
                            "'");
  }
  return id;
}

int Model::joint_id(std::string_view joint_name) const {
  for (int i = 0; i < nq(); ++i) {
    if (joints[static_cast<std::size_t>(i)].name == joint_name) return i;
  }
  throw std::out_of_range("model '" + name + "': no joint named '" + std::string(joint_name) + "'");
}

void Model::check_joint_vector(const JointVector& v, std::string_view what) const {
  if (v.size() != nq()) {
    throw std::invalid_argument("model '" + name + "': " + std::string(what) + " has " +
                                std::to_string(v.size()) + " entries, the model has " +
                                std::to_string(nq()) + " joints");
  }
}

JointVector Model::position_min() const {
  JointVector v(nq());
  for (int i = 0; i < nq(); ++i) v[i] = joints[static_cast<std::size_t>(i)].limits.position_min;
  return v;
}

JointVector Model::position_max() const {
  JointVector v(nq());
  for (int i = 0; i < nq(); ++i) v[i] = joints[static_cast<std::size_t>(i)].limits.position_max;
  return v;
}

JointVector Model::neutral() const {
  JointVector v(nq());
  for (int i = 0; i < nq(); ++i) {
    const JointLimits& l = joints[static_cast<std::size_t>(i)].limits;
    v[i] = (std::isfinite(l.position_min) && std::isfinite(l.position_max))
               ? 0.5 * (l.position_min + l.position_max)
               : 0.0;
  }
  return v;
}

}  // namespace ganglion
