#include "solver/specimen.hpp"

#include <cmath>

#include "solver/cohesion.hpp"

namespace rocksph {

Particles make_specimen(const RunParams& params) {
  validate(params);
  const auto& g = params.geometry;
  Particles p;
  p.nx = static_cast<int>(std::lround(g.width / g.dx));
  p.ny = static_cast<int>(std::lround(g.height / g.dx));
  const std::size_t n = static_cast<std::size_t>(p.nx) * p.ny;
  p.resize(n);
  p.mass = params.material.density * g.dx * g.dx;  // unit thickness
  for (int row = 0; row < p.ny; ++row) {
    for (int col = 0; col < p.nx; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * p.nx + col;
      p.x[i] = p.x0[i] = (col + 0.5) * g.dx;
      p.y[i] = p.y0[i] = (row + 0.5) * g.dx;
      p.rho[i] = params.material.density;
    }
  }
  p.cohesion = specimen_cohesion(p.nx, p.ny, g, params.heterogeneity);
  return p;
}


}  // namespace rocksph
