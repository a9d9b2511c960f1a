#pragma once
// The particle state as structure-of-arrays (one vector per field, particle order = lattice order:
// i = row * nx + column, row 0 at the bottom).
#include <cstddef>
#include <vector>

#include "solver/stress_drop.hpp"

namespace rocksph {

struct Particles {
  int nx = 0, ny = 0;          // lattice columns and rows
  double mass = 0;             // every particle: rho dx^2 (unit thickness)
  std::vector<double> x, y;    // current position, m
  std::vector<double> x0, y0;  // initial position, m
  std::vector<double> vx, vy;  // velocity, m/s (staggered: v at n - 1/2 between steps)
  std::vector<double> rho;     // density, kg/m^3
  std::vector<double> sxx, syy, sxy;  // Cauchy stress, tension-positive, Pa
  std::vector<double> cohesion;       // Pa
  std::vector<FailureState> state;
  std::vector<int> fail_step;  // step of the particle's AE event, -1 if none

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
};

}  // namespace rocksph
