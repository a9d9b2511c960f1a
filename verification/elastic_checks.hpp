#pragma once
// Elastic verification of the SPH solver (issue 3): wave speeds and the plane-strain modulus.
#include <vector>

#include "solver/params.hpp"
#include "verification/check.hpp"

namespace rocksph {

// "p_wave_speed", "bar_wave_speed", "elastic_modulus" (+ uniformity checks), on `threads` threads.
// `base` lets a test break the solver on purpose (wrong modulus) and watch the checks fail.
std::vector<Check> elastic_checks(int threads, const RunParams& base = RunParams{});

}  // namespace rocksph
