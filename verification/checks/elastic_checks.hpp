#pragma once
// Elastic verification of the SPH solver: wave speeds and the plane-strain modulus.
#include <vector>

#include "solver/params.hpp"
#include "verification/checks/check.hpp"

namespace rocksph {

// "p_wave_speed", "bar_wave_speed", "elastic_modulus" (+ uniformity checks), on `threads` threads.
// The expected values come from `base`; the solver runs `*solver` when given (else `base`), so that
// a test can break the solver on purpose (a wrong modulus, a wrong smoothing length) and watch the
// checks fail.
// The measurements behind the checks, each on the lattice of p (p.geometry.dx, h_over_dx, the
// gradient correction; the specimen's own sizes are fixed in mm so that a refined lattice measures
// the same physical column): the front speed in a laterally confined column 200 mm high and
// p_wave_column_width() wide (1D strain), in a free 10 x 600 mm bar, and the slope of sigma_a-eps_a of p's specimen with failure
// off over eps_a in [0.3e-3, end]. Each returns 0 when the front never reaches every station.
double p_wave_column_width(const RunParams& p);  // max(4 mm, 8 dx, 4h in whole dx)
double measured_p_wave_speed(const RunParams& p, int threads);
double measured_bar_wave_speed(const RunParams& p, int threads);
double measured_modulus(const RunParams& p, int threads);

std::vector<Check> elastic_checks(int threads, const RunParams& base = RunParams{}, const RunParams* solver = nullptr);

}  // namespace rocksph
