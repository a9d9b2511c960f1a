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

// The cohesion of every particle of the nx x ny lattice of spacing g.dx (row-major from the bottom
// left): one draw per particle, or with h.cell > 0 the draw of the cell each centre lies in.
std::vector<double> specimen_cohesion(int nx, int ny, const Geometry& g, const Heterogeneity& h);

// The cell (0-based, along one side) holding the centre (i + 1/2) dx, of `cells` cells of side `cell`.
int cell_index(int i, double dx, double cell, int cells);

// The scale actually used (x0, or the mean-matched scale).
double weibull_scale(const Heterogeneity& h);

}  // namespace rocksph
