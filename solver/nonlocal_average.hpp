#pragma once
// The average a nonlocal onset reads (solver/rule_nonlocal_onset.hpp): a field of three components
// per particle (the solver gives it the effective stresses) averaged over the particles of the
// reference lattice around it with the Gaussian weight of Pijaudier-Cabot & Bažant 1987 (J. Eng.
// Mech. 113:1512-1533), α(r) = exp(−(2r/l)²), cut off where either offset passes l (there α <=
// e^−4 = 1.8%), and normalised by the weights of the particles the specimen has, so that a uniform
// field averages to itself at the faces and corners too.
//
// Why a Gaussian: it is a product of one weight per axis, and on the rectangular reference lattice
// (a total-Lagrangian average) so is its normalisation, so the average is two one-dimensional sums,
// along the rows and then along the columns: 2(2l/dx + 1) terms per particle instead of the
// π(l/dx)² of a circular stencil (at dx = 0.25 mm and l = 3 mm, 50 against 452, where the SPH step
// itself costs about as much as the 50).
#include <cstdint>
#include <vector>

#include "solver/stress_drop.hpp"

namespace rocksph {

// The weight of one axis, exp(−(2x/l)²) for |x| <= l, 0 beyond: α(r) is the product of two.
double nonlocal_weight(double x, double l);

class NonlocalAverage {
 public:
  NonlocalAverage() = default;
  // The nx x ny lattice of spacing dx (particle i at column i % nx, row i / nx), length l > 0.
  NonlocalAverage(int nx, int ny, double dx, double l);

  // The first sum: along particle i's row, of `stress` (3 per particle: sx, sy, txy) into out[0..2].
  void row_sum(std::int32_t i, const double* stress, double* out) const;
  // The second: along particle i's column, of the row sums (3 per particle), normalised: the
  // average. Each sum is gathered in a fixed order, so the bits do not depend on the thread count.
  Stress2 average(std::int32_t i, const double* row_sums) const;

  int reach() const { return reach_; }                         // offsets -reach..reach per axis
  double norm(std::int32_t i) const { return norm_x_[i % nx_] * norm_y_[i / nx_]; }  // i's sum of weights

 private:
  int nx_ = 0, ny_ = 0, reach_ = 0;
  std::vector<double> weight_;          // per offset -reach..reach
  std::vector<double> norm_x_, norm_y_;  // per column, per row: the sum of the weights inside the lattice
};

}  // namespace rocksph
