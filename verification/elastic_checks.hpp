#pragma once
// Elastic verification of the SPH solver (issue 3): wave speeds and the plane-strain modulus.
#include <vector>

#include "solver/params.hpp"
#include "verification/check.hpp"

namespace rocksph {

// "p_wave_speed", "bar_wave_speed", "elastic_modulus" (+ uniformity checks), on `threads` threads.
// The expected values come from `base`; the solver runs `*solver` when given (else `base`), so that
// a test can break the solver on purpose (a wrong modulus, a wrong smoothing length) and watch the
// checks fail.
std::vector<Check> elastic_checks(int threads, const RunParams& base = RunParams{}, const RunParams* solver = nullptr);

}  // namespace rocksph
