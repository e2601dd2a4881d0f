// Discrete-time LQR: the gain K minimising sum x'Qx + u'Ru for x+ = Ax + Bu, from the discrete
// algebraic Riccati equation P = A'PA - A'PB (R + B'PB)^-1 B'PA + Q, solved by fixed-point
// iteration (converges for stabilisable (A, B) and detectable (A, Q^1/2)).
#pragma once

#include <Eigen/Dense>

namespace swarmmap::control {

struct LqrSolution {
  Eigen::MatrixXd K;  ///< u = -K x
  Eigen::MatrixXd P;  ///< the Riccati solution
  int iterations = 0;
  bool converged = false;
};

LqrSolution solve_dlqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R, int max_iterations = 10000,
                       double tolerance = 1e-12);

/// The residual of the DARE at P (max absolute entry): 0 for the exact solution.
double dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& P);

}  // namespace swarmmap::control
