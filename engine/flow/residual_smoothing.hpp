#pragma once
// Implicit residual smoothing (Jameson & Baker 1983), once along each grid line of the O-mesh:
//   -eps Rbar_{k-1} + (1 + 2 eps) Rbar_k - eps Rbar_{k+1} = R_k,
// periodic around (i), with zero-gradient ends outwards (j). Lets the 5-stage scheme run at about
// twice its explicit Courant number; eps = max(0, ((cfl / cfl_explicit)^2 - 1) / 4). With the Courant
// number defined on the sum of the dual faces' spectral radii, the unsmoothed 5-stage scheme here
// is stable to about 7 (measured), so smoothing starts above that.
#include <vector>

#include "engine/core/parallel_rows.hpp"
#include "engine/flow/ideal_gas.hpp"

namespace flutterlab::flow {

class ResidualSmoothing {
 public:
  ResidualSmoothing() = default;
  ResidualSmoothing(int ni, int nj, double epsilon);
  /// For a Courant number cfl with a scheme whose explicit limit is cfl_explicit.
  static double epsilon_for(double cfl, double cfl_explicit = 7.0);
  /// Smooths R in place; the rings (around) and then the rays (outwards) split over `parallel`
  /// (nullptr: serial), each line solved as the serial loop solves it.
  void apply(std::vector<Conserved>& R, ParallelRows* parallel = nullptr) const;
  /// apply() in its two parts, for a caller that fuses the first into a loop over rows of its
  /// own: the rings of rows [j0, j1) (each row on its own), then, once every row's are done,
  /// the rays. Both do nothing when epsilon() is 0.
  void smooth_rings(std::vector<Conserved>& R, int j0, int j1) const;
  void smooth_rays(std::vector<Conserved>& R, ParallelRows* parallel = nullptr) const;
  double epsilon() const { return eps_; }

 private:
  void around(Conserved* R, int j0, int j1) const;
  void outwards(Conserved* R, int i0, int i1) const;
  int ni_ = 0, nj_ = 0;
  double eps_ = 0.0;
  // Factorised constant-coefficient systems: around (cyclic, by Sherman-Morrison) and outwards.
  std::vector<double> ci_, pi_, zi_, cj_, pj_;
  double sm_factor_ = 0.0;
};

}  // namespace flutterlab::flow
