#include "robotics/model/dh_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <stdexcept>

#include "robotics/math/orientation.hpp"

namespace ganglion {

namespace {

struct DhRow {
  double a = 0.0, alpha = 0.0, d = 0.0, theta = 0.0;
};

class Loader {
 public:
  explicit Loader(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const {
    std::string where = origin_;
    if (node.IsDefined() && node.Mark().line >= 0) {
      where +=
          ":" + std::to_string(node.Mark().line + 1) + ":" + std::to_string(node.Mark().column + 1);
    }
    throw std::runtime_error(where + ": " + what);
  }

  // A number, or an expression "[-][k*]pi[/m]" for angles.
  double number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, "'" + key + "' must be a number");
    const std::string s = node.Scalar();
    try {
      std::size_t used = 0;
      const double v = std::stod(s, &used);
      if (used == s.size()) return v;
    } catch (const std::exception&) {
    }
    const auto pi_at = s.find("pi");
    if (pi_at == std::string::npos)
      fail(node, "'" + key + "': cannot read '" + s + "' as a number");
    double factor = 1.0;
    std::string head = s.substr(0, pi_at);
    if (head == "-")
      factor = -1.0;
    else if (!head.empty()) {
      if (head.back() != '*') fail(node, "'" + key + "': cannot read '" + s + "'");
      factor = std::stod(head.substr(0, head.size() - 1));
    }
    double divisor = 1.0;
    const std::string tail = s.substr(pi_at + 2);
    if (!tail.empty()) {
      if (tail.front() != '/') fail(node, "'" + key + "': cannot read '" + s + "'");
      divisor = std::stod(tail.substr(1));
    }
    return factor * std::numbers::pi / divisor;
  }

  // Rejects keys outside `allowed`, so a typo ("alpah") fails instead of silently meaning 0.
  void check_keys(const YAML::Node& map, std::initializer_list<const char*> allowed,
                  const char* what) const {
    if (!map.IsMap()) fail(map, std::string(what) + " must be a map");
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      bool known = false;
      std::string list;
      for (const char* a : allowed) {
        known = known || key == a;
        list += list.empty() ? a : std::string(", ") + a;
      }
      if (!known)
        fail(kv.first, "unknown key '" + key + "' in " + what + " (expected one of: " + list + ")");
    }
  }

  double number_or(const YAML::Node& map, const std::string& key, double fallback) const {
    const YAML::Node n = map[key];
    return n ? number(n, key) : fallback;
  }

  double required(const YAML::Node& map, const std::string& key) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, "missing key '" + key + "'");
    return number(n, key);
  }

  Eigen::Vector3d vec3(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() != 3) {
      fail(node, "'" + key + "' must be a list of 3 numbers, got " +
                     (node.IsSequence() ? std::to_string(node.size()) + " entries" : "a non-list"));
    }
    return {number(node[0], key), number(node[1], key), number(node[2], key)};
  }

  DhRow row(const YAML::Node& map) const {
    return DhRow{number_or(map, "a", 0.0), number_or(map, "alpha", 0.0), number_or(map, "d", 0.0),
                 number_or(map, "theta", 0.0)};
  }

  // A pose given as {dh: {...}} (one fixed row in `convention`) or {xyz, rpy}.
  Eigen::Isometry3d pose(const YAML::Node& map, bool modified) const {
    if (const YAML::Node dh = map["dh"]) {
      check_keys(dh, {"a", "alpha", "d", "theta"}, "a dh row");
    }
    if (const YAML::Node dh = map["dh"])
      return modified ? modified_row(row(dh)) : standard_row(row(dh));
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    if (const YAML::Node xyz = map["xyz"]) T.translation() = vec3(xyz, "xyz");
    if (const YAML::Node rpy = map["rpy"]) T.linear() = rotation_from_rpy(vec3(rpy, "rpy"));
    return T;
  }

  static Eigen::Isometry3d rot_x(double t) {
    return Eigen::Isometry3d(Eigen::AngleAxisd(t, Eigen::Vector3d::UnitX()));
  }
  static Eigen::Isometry3d rot_z(double t) {
    return Eigen::Isometry3d(Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ()));
  }
  static Eigen::Isometry3d trans(double x, double z) {
    return Eigen::Isometry3d(Eigen::Translation3d(x, 0.0, z));
  }
  // A = Rz(theta) Tz(d) Tx(a) Rx(alpha)
  static Eigen::Isometry3d standard_row(const DhRow& r) {
    return rot_z(r.theta) * trans(0.0, r.d) * trans(r.a, 0.0) * rot_x(r.alpha);
  }
  // A = Rx(alpha) Tx(a) Rz(theta) Tz(d)
  static Eigen::Isometry3d modified_row(const DhRow& r) {
    return rot_x(r.alpha) * trans(r.a, 0.0) * rot_z(r.theta) * trans(0.0, r.d);
  }

  JointLimits limits(const YAML::Node& map) const {
    JointLimits l;
    if (!map) return l;
    check_keys(map, {"lower", "upper", "velocity", "acceleration", "jerk", "effort"}, "limits");
    l.position_min = number_or(map, "lower", l.position_min);
    l.position_max = number_or(map, "upper", l.position_max);
    l.velocity = number_or(map, "velocity", l.velocity);
    l.acceleration = number_or(map, "acceleration", l.acceleration);
    l.jerk = number_or(map, "jerk", l.jerk);
    l.effort = number_or(map, "effort", l.effort);
    return l;
  }

  JointDrive drive(const YAML::Node& map) const {
    JointDrive d;
    if (!map) return d;
    check_keys(map,
               {"rotor_inertia", "gear_ratio", "viscous", "coulomb", "sigmoid_amplitude",
                "sigmoid_offset", "sigmoid_steepness"},
               "drive");
    d.rotor_inertia = number_or(map, "rotor_inertia", d.rotor_inertia);
    d.gear_ratio = number_or(map, "gear_ratio", d.gear_ratio);
    d.viscous_friction = number_or(map, "viscous", d.viscous_friction);
    d.coulomb_friction = number_or(map, "coulomb", d.coulomb_friction);
    d.sigmoid_amplitude = number_or(map, "sigmoid_amplitude", d.sigmoid_amplitude);
    d.sigmoid_offset = number_or(map, "sigmoid_offset", d.sigmoid_offset);
    d.sigmoid_steepness = number_or(map, "sigmoid_steepness", d.sigmoid_steepness);
    return d;
  }

  Inertia inertial(const YAML::Node& map) const {
    Inertia in;
    if (!map) return in;
    check_keys(map, {"mass", "com", "inertia"}, "inertial");
    in.mass = required(map, "mass");
    if (in.mass < 0.0) fail(map["mass"], "mass must be >= 0");
    if (const YAML::Node c = map["com"]) in.com = vec3(c, "com");
    if (const YAML::Node i = map["inertia"]) {
      if (!i.IsSequence() || i.size() != 6) {
        fail(i, "'inertia' must be [ixx, iyy, izz, ixy, ixz, iyz] (6 numbers)");
      }
      const double ixx = number(i[0], "ixx"), iyy = number(i[1], "iyy"), izz = number(i[2], "izz");
      const double ixy = number(i[3], "ixy"), ixz = number(i[4], "ixz"), iyz = number(i[5], "iyz");
      in.inertia << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
    }
    return in;
  }

  Model load(const YAML::Node& root) {
    if (!root.IsMap()) fail(root, "expected a map with keys name, convention, joints");
    check_keys(root, {"name", "convention", "gravity", "base", "joints", "frames"}, "the model");
    Model model;
    model.name = root["name"] ? root["name"].as<std::string>() : std::string("robot");
    const YAML::Node conv = root["convention"];
    if (!conv) fail(root, "missing key 'convention' (standard or modified)");
    const std::string c = conv.as<std::string>();
    if (c != "standard" && c != "modified") {
      fail(conv, "convention must be 'standard' or 'modified', got '" + c + "'");
    }
    const bool modified = c == "modified";
    if (const YAML::Node g = root["gravity"]) model.gravity = vec3(g, "gravity");

    const Eigen::Isometry3d base =
        root["base"] ? pose(root["base"], modified) : Eigen::Isometry3d::Identity();
    model.add_frame(Frame{"base", -1, Eigen::Isometry3d::Identity()});
    if (root["base"]) model.add_frame(Frame{"dh_frame0", -1, base});

    const YAML::Node joints = root["joints"];
    if (!joints || !joints.IsSequence() || joints.size() == 0) {
      fail(root, "'joints' must be a non-empty list");
    }
    // Pose of DH frame i-1 in the frame of body i-1 (or the base, for i = 1).
    Eigen::Isometry3d previous = base;
    for (std::size_t k = 0; k < joints.size(); ++k) {
      const YAML::Node j = joints[k];
      check_keys(
          j, {"name", "link", "type", "a", "alpha", "d", "theta", "limits", "inertial", "drive"},
          "a joint");
      Joint joint;
      joint.name = j["name"] ? j["name"].as<std::string>() : "joint" + std::to_string(k + 1);
      const std::string link =
          j["link"] ? j["link"].as<std::string>() : "link" + std::to_string(k + 1);
      const std::string type = j["type"] ? j["type"].as<std::string>() : std::string("revolute");
      if (type == "revolute")
        joint.type = JointType::kRevolute;
      else if (type == "prismatic")
        joint.type = JointType::kPrismatic;
      else
        fail(j["type"],
             "joint '" + joint.name + "': type must be revolute or prismatic, got '" + type + "'");
      const DhRow r = row(j);
      joint.parent = static_cast<int>(k) - 1;
      joint.axis = Eigen::Vector3d::UnitZ();
      joint.limits = limits(j["limits"]);
      joint.drive = drive(j["drive"]);
      // The constant part of A_i before the joint's motion about/along z.
      // (For a prismatic joint the row's d is the offset added to q.)
      const Eigen::Isometry3d offset = rot_z(r.theta) * trans(0.0, r.d);
      Inertia in = inertial(j["inertial"]);
      if (modified) {
        // A_i = Rx Tx [Rz(theta) Tz(d)] Motion(q): the body frame is DH frame i.
        joint.placement = previous * rot_x(r.alpha) * trans(r.a, 0.0) * offset;
        model.add_joint(std::move(joint), in, link);
        previous = Eigen::Isometry3d::Identity();
      } else {
        // A_i = [Rz(theta) Tz(d)] Motion(q) Tx(a) Rx(alpha): the body frame sits
        // on z_{i-1}; DH frame i is Tx(a) Rx(alpha) further on.
        const Eigen::Isometry3d to_link = trans(r.a, 0.0) * rot_x(r.alpha);
        joint.placement = previous * offset;
        const std::string axis_frame = joint.name + "_axis";
        const int body = model.add_joint(std::move(joint), in.transformed(to_link), axis_frame);
        model.add_frame(Frame{link, body, to_link});
        previous = to_link;
      }
    }

    if (const YAML::Node frames = root["frames"]) {
      for (const YAML::Node& f : frames) {
        check_keys(f, {"name", "parent", "dh", "xyz", "rpy"}, "a frame");
        if (!f["name"] || !f["parent"]) fail(f, "a frame needs 'name' and 'parent'");
        const std::string parent = f["parent"].as<std::string>();
        const int pid = model.find_frame(parent);
        if (pid < 0)
          fail(f["parent"],
               "frame '" + f["name"].as<std::string>() + "': no parent frame '" + parent + "'");
        const Frame& p = model.frames[static_cast<std::size_t>(pid)];
        model.add_frame(
            Frame{f["name"].as<std::string>(), p.body, p.placement * pose(f, modified)});
      }
    }
    return model;
  }

 private:
  std::string origin_;
};

}  // namespace

Model load_dh_string(const std::string& yaml, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(origin + ": " + e.what());
  }
  Loader loader(origin);
  try {
    return loader.load(root);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(origin + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(origin + ": " + e.what());
  }
}

Model load_dh_file(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  Loader loader(path);
  try {
    return loader.load(root);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace ganglion
