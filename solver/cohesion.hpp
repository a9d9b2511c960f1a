#pragma once
// Weibull-distributed cohesion (paper Eq. 12, SPEC.md §6).
#include <cstdint>
#include <vector>

#include "solver/params.hpp"

namespace rocksph {

// One uniform u_i in (0, 1) per particle from GSL's mt19937 seeded with `seed`: the same numbers
// on any platform, and the same field for every scheme.
std::vector<double> uniform_field(std::size_t n, std::uint64_t seed);

// c_i = x0 (-ln(1 - u_i))^(1/m) through GSL's Weibull inverse CDF; x0 is the scale, or
// x0 / Gamma(1 + 1/m) when mean_matched (so that the mean is x0).
std::vector<double> weibull_cohesion(const std::vector<double>& u, const Heterogeneity& h);

// The scale actually used (x0, or the mean-matched scale).
double weibull_scale(const Heterogeneity& h);

}  // namespace rocksph
