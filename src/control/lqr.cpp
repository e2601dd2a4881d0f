#include "control/lqr.hpp"

namespace swarmmap::control {

namespace {
Eigen::MatrixXd riccati_step(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                             const Eigen::MatrixXd& P) {
  const Eigen::MatrixXd S = R + B.transpose() * P * B;
  const Eigen::MatrixXd BtPA = B.transpose() * P * A;
  return A.transpose() * P * A - BtPA.transpose() * S.ldlt().solve(BtPA) + Q;
}
}  // namespace

LqrSolution solve_dlqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R, int max_iterations, double tolerance) {
  LqrSolution s;
  s.P = Q;
  for (s.iterations = 1; s.iterations <= max_iterations; ++s.iterations) {
    Eigen::MatrixXd next = riccati_step(A, B, Q, R, s.P);
    const double change = (next - s.P).cwiseAbs().maxCoeff();
    s.P = std::move(next);
    if (change <= tolerance * std::max(1.0, s.P.cwiseAbs().maxCoeff())) {
      s.converged = true;
      break;
    }
  }
  const Eigen::MatrixXd S = R + B.transpose() * s.P * B;
  s.K = S.ldlt().solve(B.transpose() * s.P * A);
  return s;
}

double dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& P) {
  return (riccati_step(A, B, Q, R, P) - P).cwiseAbs().maxCoeff();
}

}  // namespace swarmmap::control
