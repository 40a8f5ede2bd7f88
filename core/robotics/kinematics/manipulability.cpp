#include "robotics/kinematics/manipulability.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace ganglion {

namespace {
using Gram = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, 6>;

Gram gram(const Jacobian& J, int rows) {
  Gram G(rows, rows);
  G.noalias() = J.topRows(rows) * J.topRows(rows).transpose();
  return G;
}
}  // namespace

double manipulability(const Jacobian& J, int rows) {
  if (J.cols() < rows) return 0.0;  // J J^T is rank deficient with fewer joints than rows
  return std::sqrt(std::max(0.0, gram(J, rows).determinant()));
}

double smallest_singular_value(const Jacobian& J, int rows) {
  if (J.cols() < rows) return 0.0;
  Eigen::SelfAdjointEigenSolver<Gram> eig(gram(J, rows), Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, eig.eigenvalues().minCoeff()));
}

}  // namespace ganglion
