#pragma once
// The eigensystem realization algorithm (Juang & Pappa, 1985): a discrete-time state-space model
//   x[n+1] = A x[n] + B u[n],   y[n] = C x[n] + D u[n]
// from the system's Markov parameters (its unit-pulse response) h[0] = D, h[k] = C A^(k-1) B.
// With the block Hankel matrices H(j) = [h(1 + j + r + s)]_(r, s) (r < rows, s < cols blocks),
// H(0) = U S V^T truncated to the order n:
//   A = S^-1/2 U^T H(1) V S^-1/2,   B = first m columns of S^1/2 V^T,   C = first p rows of U S^1/2.
// The order is the number of singular values above a relative tolerance, at most max_order (a
// balanced realization: the truncated states are the least observable and controllable ones).
#include <Eigen/Core>
#include <vector>

namespace flutterlab::rom {

struct DiscreteStateSpace {
  Eigen::MatrixXd A, B, C, D;
  double dt = 0.0;  // sample interval
};

struct EraOptions {
  int max_order = 40;
  double relative_tolerance = 1e-5;  // keep singular values above this times the largest
  int block_rows = 0;                // Hankel block rows; 0: half the available Markov parameters
};

struct EraResult {
  DiscreteStateSpace model;
  std::vector<double> singular_values;  // of H(0), largest first (all of them)
  int order = 0;
};

/// ERA on Markov parameters h[0..N] (each p x m, h[0] = D). Needs N >= 3. Throws InvalidInput
/// ("rom") when the sequence is empty or its blocks disagree in size.
EraResult realize(const std::vector<Eigen::MatrixXd>& markov, double dt, const EraOptions& options = {});
/// The pulse response h[0..n_steps] of a discrete model (for fit checks).
std::vector<Eigen::MatrixXd> markov_parameters(const DiscreteStateSpace& m, int n_steps);
/// The response y[0..] of a discrete model from rest to inputs u[0..] (columns).
Eigen::MatrixXd simulate(const DiscreteStateSpace& m, const Eigen::MatrixXd& u);
/// Largest |eigenvalue| of A (below 1: asymptotically stable).
double spectral_radius(const Eigen::MatrixXd& A);

}  // namespace flutterlab::rom
