#include "observation/shift_degeneracy.h"

#include <Eigen/Eigenvalues>

namespace pfslam {

Eigen::Matrix2d scoreHessian(const double* scores, int k) {
  // Normal equations of s = c0 + c1·x + c2·y + c3·x² + c4·xy + c5·y² over the window.
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
  Vector6d rhs = Vector6d::Zero();
  const int side = 2 * k + 1;
  for (int dy = -k; dy <= k; ++dy) {
    for (int dx = -k; dx <= k; ++dx) {
      const double x = dx, y = dy;
      Vector6d row;
      row << 1.0, x, y, x * x, x * y, y * y;
      normal.noalias() += row * row.transpose();
      rhs += row * scores[(dy + k) * side + (dx + k)];
    }
  }
  const Vector6d c = normal.ldlt().solve(rhs);
  Eigen::Matrix2d h;
  h << 2.0 * c(3), c(4), c(4), 2.0 * c(5);
  return h;
}

std::optional<Eigen::Vector2d> degenerateDirection(const Eigen::Matrix2d& hessian, double ratio) {
  if (!(ratio > 0.0)) return std::nullopt;
  // Curvatures κ = −λ of the symmetric H; eigenvalues come in increasing order, so
  // column 0 is the most curved direction (κ₁) and column 1 the flattest (κ₂).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(hessian);
  const double strong = -eigen.eigenvalues()(0), weak = -eigen.eigenvalues()(1);
  if (!(strong > 0.0) || weak >= ratio * strong) return std::nullopt;
  return Eigen::Vector2d(eigen.eigenvectors().col(1));
}

Eigen::Vector2d constrainedShift(const Eigen::Matrix2d& hessian, const Eigen::Vector2d& shift,
                                 double ratio) {
  return withoutComponent(shift, degenerateDirection(hessian, ratio));
}

Eigen::Vector2d withoutComponent(const Eigen::Vector2d& v,
                                 const std::optional<Eigen::Vector2d>& flat) {
  return flat ? Eigen::Vector2d(v - flat->dot(v) * *flat) : v;
}

Pose2 withoutDegenerateMove(const Pose2& from, const Pose2& to,
                            const std::optional<Eigen::Vector2d>& flat) {
  if (!flat) return to;
  const Eigen::Vector2d move = withoutComponent({to.x - from.x, to.y - from.y}, flat);
  return Pose2{from.x + move.x(), from.y + move.y(), to.theta};
}

}  // namespace pfslam
