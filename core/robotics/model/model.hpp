#pragma once
/// @file model.hpp
/// The immutable robot model: a kinematic tree of 1-DoF joints with link
/// inertias, limits, drives and named frames. Built once by a loader
/// (urdf_loader.hpp, dh_loader.hpp) or by hand with add_joint / add_frame,
/// then passed as `const Model&` to every algorithm together with a Data.
///
/// Structure (as in Featherstone's and Pinocchio's models): joint i moves body
/// i; parents come before children (parent[i] < i), so a forward sweep over i
/// visits each body after its parent. One generalized coordinate per joint:
/// nq = nv = number of joints, and q[i] belongs to joint i.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "robotics/model/inertia.hpp"
#include "robotics/model/joint.hpp"
#include "robotics/types/joint_vector.hpp"

namespace ganglion {

/// A named frame rigidly attached to a body (or to the base): a link's own
/// frame, a merged fixed link, a flange, a tool centre point, a DH frame.
struct Frame {
  std::string name;                                             ///< unique frame name
  int body = -1;                                                ///< body it is fixed to, -1: base
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();  ///< frame in the body frame
};

/// How a joint's axis lines up with its joint frame; lets FK skip the general
/// Rodrigues formula for the common axis-aligned case. Derived, not a parameter.
enum class AxisKind { kX, kY, kZ, kGeneral };

/// Shape of a joint placement's rotation, derived by add_joint: when every
/// column is a signed unit vector (identity, the +-pi/2 twists of DH tables),
/// FK multiplies by it with column copies instead of a 3x3 product.
struct PlacementShape {
  bool signed_permutation = false;   ///< column j of the rotation is sign[j] * e_{index[j]}
  int index[3] = {0, 1, 2};          ///< source axis of each column
  double sign[3] = {1.0, 1.0, 1.0};  ///< +-1
};

/// How a frame sits on its body; derived by add_frame so FK can skip work.
enum class FrameKind {
  kOnBase,      ///< fixed to the base: its pose never changes (set once by Data's constructor)
  kBodyOrigin,  ///< identity placement: the body's pose
  kTranslated,  ///< placement is a pure translation
  kGeneral,     ///< any other placement
};

/// Robot model. Treat as immutable once built: algorithms take it by const
/// reference, and a Data made from it stays valid only while it is unchanged.
struct Model {
  std::string name;                 ///< robot name
  std::vector<Joint> joints;        ///< the tree, parents first (nq entries)
  std::vector<Inertia> inertias;    ///< body inertia of body i in body frame i (nq entries)
  std::vector<Frame> frames;        ///< named frames; every body has one named after its link
  std::vector<AxisKind> axis_kind;  ///< derived from joints[i].axis by add_joint (nq entries)
  std::vector<PlacementShape> placement_shape;  ///< derived from joints[i].placement (nq entries)
  std::vector<FrameKind> frame_kind;  ///< derived from frames[k] by add_frame (nframes entries)
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< gravity in the base frame (3), m/s^2

  /// Number of joints = generalized coordinates = velocities.
  int nq() const { return static_cast<int>(joints.size()); }
  /// Number of named frames.
  int nframes() const { return static_cast<int>(frames.size()); }

  /// Appends a joint moving a new body with inertia `inertia` (body frame),
  /// and a frame `body_frame_name` on that body at its origin. Returns the
  /// joint/body index. Throws std::invalid_argument on a bad parent, a
  /// non-unit axis, a duplicate name or more than kMaxJoints joints.
  /// Rotation entries within 1e-15 of 0 or +-1 (the rounding of cos(pi/2))
  /// are snapped to them.
  int add_joint(Joint joint, const Inertia& inertia, const std::string& body_frame_name);

  /// Appends a frame; returns its index. Throws on a bad body or a duplicate name.
  int add_frame(Frame frame);

  /// Index of the frame called `name`; throws std::out_of_range naming the
  /// frame and the model if there is none.
  int frame_id(std::string_view name) const;
  /// Index of the frame called `name`, or -1.
  int find_frame(std::string_view name) const;
  /// Index of the joint called `name`; throws std::out_of_range if none.
  int joint_id(std::string_view name) const;

  /// Throws std::invalid_argument unless v has nq entries, with a message
  /// naming `what`: "panda: q has 6 entries, the model has 7 joints".
  void check_joint_vector(const JointVector& v, std::string_view what) const;

  /// Lower / upper position limits (nq), rad or m.
  JointVector position_min() const;
  JointVector position_max() const;
  /// The middle of the position range, or 0 for an unbounded joint (nq), rad or m.
  JointVector neutral() const;
};

}  // namespace ganglion
