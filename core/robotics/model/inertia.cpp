#include "robotics/model/inertia.hpp"

namespace ganglion {

namespace {
// Steiner term m ([r]x^T [r]x) = m (|r|^2 I - r r^T): inertia of a point mass m at r about the
// origin.
Eigen::Matrix3d point_mass_inertia(double m, const Eigen::Vector3d& r) {
  return m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
}
}  // namespace

Inertia Inertia::transformed(const Eigen::Isometry3d& T) const {
  Inertia out;
  out.mass = mass;
  out.com = T * com;
  out.inertia = T.linear() * inertia * T.linear().transpose();
  return out;
}

Inertia Inertia::combine(const Inertia& a, const Inertia& b) {
  Inertia out;
  out.mass = a.mass + b.mass;
  if (out.mass <= 0.0) return out;
  out.com = (a.mass * a.com + b.mass * b.com) / out.mass;
  out.inertia = a.inertia + point_mass_inertia(a.mass, a.com - out.com) + b.inertia +
                point_mass_inertia(b.mass, b.com - out.com);
  return out;
}

}  // namespace ganglion
