#pragma once
// A small specimen for the tests (12 x 24 particles) loaded ten times faster than the paper's, so
// that particles fail within 300 steps.
#include <cstdint>

#include "solver/params.hpp"

namespace rocksph {

inline RunParams small_specimen(std::uint64_t seed, double weibull_m = Heterogeneity{}.weibull_m) {
  RunParams p;
  p.geometry.width = 0.012;
  p.geometry.height = 0.024;
  p.numerics.steps = 300;
  p.loading.platen_velocity = 2.0;
  p.heterogeneity.seed = seed;
  p.heterogeneity.weibull_m = weibull_m;
  return p;
}

}  // namespace rocksph
