#include "robotics/model/urdf_loader.hpp"

#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ganglion {

namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return T;
}

// Inertia of a link in its own link frame (URDF gives it about the com, in the <inertial> frame).
Inertia link_inertia(const urdf::Link& link) {
  Inertia in;
  if (!link.inertial) return in;
  const urdf::Inertial& u = *link.inertial;
  Inertia local;
  local.mass = u.mass;
  local.inertia << u.ixx, u.ixy, u.ixz, u.ixy, u.iyy, u.iyz, u.ixz, u.iyz, u.izz;
  return local.transformed(to_isometry(u.origin));
}

class Builder {
 public:
  Builder(const urdf::ModelInterface& urdf, std::string origin)
      : urdf_(urdf), origin_(std::move(origin)) {}

  Model build() {
    model_.name = urdf_.getName();
    const urdf::LinkConstSharedPtr root = urdf_.getRoot();
    if (!root) throw std::runtime_error(origin_ + ": URDF has no root link");
    model_.add_frame(Frame{root->name, -1, Eigen::Isometry3d::Identity()});
    visit(*root, -1, Eigen::Isometry3d::Identity());
    return std::move(model_);
  }

 private:
  // `body`: Model body the link is fixed to (-1: base); `in_body`: link frame in that body frame.
  void visit(const urdf::Link& link, int body, const Eigen::Isometry3d& in_body) {
    for (const urdf::JointSharedPtr& uj : link.child_joints) {
      const urdf::LinkConstSharedPtr child = urdf_.getLink(uj->child_link_name);
      const Eigen::Isometry3d origin = in_body * to_isometry(uj->parent_to_joint_origin_transform);
      switch (uj->type) {
        case urdf::Joint::FIXED: {
          model_.add_frame(Frame{child->name, body, origin});
          if (body >= 0) {
            Inertia& bi = model_.inertias[static_cast<std::size_t>(body)];
            bi = Inertia::combine(bi, link_inertia(*child).transformed(origin));
          }
          visit(*child, body, origin);
          break;
        }
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC: {
          Joint joint;
          joint.name = uj->name;
          joint.type =
              uj->type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
          joint.parent = body;
          joint.placement = origin;
          joint.axis = Eigen::Vector3d(uj->axis.x, uj->axis.y, uj->axis.z);
          if (uj->limits) {
            if (uj->type != urdf::Joint::CONTINUOUS) {
              joint.limits.position_min = uj->limits->lower;
              joint.limits.position_max = uj->limits->upper;
            }
            if (uj->limits->velocity > 0.0) joint.limits.velocity = uj->limits->velocity;
            if (uj->limits->effort > 0.0) joint.limits.effort = uj->limits->effort;
          }
          if (uj->dynamics) {
            joint.drive.viscous_friction = uj->dynamics->damping;
            joint.drive.coulomb_friction = uj->dynamics->friction;
          }
          const int b = model_.add_joint(std::move(joint), link_inertia(*child), child->name);
          visit(*child, b, Eigen::Isometry3d::Identity());
          break;
        }
        default:
          throw std::runtime_error(origin_ + ": joint '" + uj->name +
                                   "' is floating or planar; only revolute, continuous, "
                                   "prismatic and fixed joints are supported");
      }
    }
  }

  const urdf::ModelInterface& urdf_;
  std::string origin_;
  Model model_;
};

}  // namespace

Model load_urdf_string(const std::string& xml, const std::string& origin) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
  if (!urdf) throw std::runtime_error(origin + ": not a valid URDF (urdfdom could not parse it)");
  try {
    return Builder(*urdf, origin).build();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(origin + ": " + e.what());
  }
}

Model load_urdf_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open URDF file");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_urdf_string(ss.str(), path);
}

}  // namespace ganglion
