#include "solver/cohesion.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sf_gamma.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

namespace rocksph {

std::vector<double> uniform_field(std::size_t n, std::uint64_t seed) {
  std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
  gsl_rng_set(rng.get(), static_cast<unsigned long>(seed));
  std::vector<double> u(n);
  for (auto& v : u) v = gsl_rng_uniform_pos(rng.get());  // open interval: no c = 0 or infinity
  return u;
}

double weibull_scale(const Heterogeneity& h) {
  // Below the bound Gamma(1 + 1/m) overflows, and GSL's error handler would abort the process.
  if (h.uniform_cohesion == 0 && !(h.weibull_m >= min_weibull_shape(h)))
    throw InputError("heterogeneity.weibull_m", "must be at least " + std::to_string(min_weibull_shape(h)) +
                                                    " (the cohesions leave the finite positive doubles below it)");
  return h.mean_matched ? h.weibull_x0 / gsl_sf_gamma(1.0 + 1.0 / h.weibull_m) : h.weibull_x0;
}

std::vector<double> weibull_cohesion(const std::vector<double>& u, const Heterogeneity& h) {
  const double scale = weibull_scale(h);
  std::vector<double> c(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    c[i] = h.uniform_cohesion > 0 ? h.uniform_cohesion : gsl_cdf_weibull_Pinv(u[i], scale, h.weibull_m);
    // validate() bounds m for the generator's range; a field passed in from elsewhere is checked here.
    if (!(std::isfinite(c[i]) && c[i] > 0))
      throw InputError("heterogeneity.weibull_m", "gives the cohesion " + std::to_string(c[i]) + " Pa at u = " +
                                                      std::to_string(u[i]) + ": not a finite positive value");
  }
  return c;
}

int cell_index(int i, double dx, double cell, int cells) {
  // dx / cell is exact for the study's ratios (powers of two), so a centre on a cell edge lands on
  // it exactly and floor puts it in the upper cell, as documented.
  const double k = std::floor((i + 0.5) * (dx / cell));
  return static_cast<int>(std::clamp(k, 0.0, static_cast<double>(cells - 1)));
}

std::vector<double> specimen_cohesion(int nx, int ny, const Geometry& g, const Heterogeneity& h) {
  const std::size_t n = static_cast<std::size_t>(nx) * ny;
  if (!(h.cell > 0)) return weibull_cohesion(uniform_field(n, h.seed), h);
  // As many cells as cover the specimen; a side within 1e-9 of a whole number of cells is that number.
  auto cells_along = [&](double side) { return std::max(1, static_cast<int>(std::ceil(side / h.cell - 1e-9))); };
  const int cx = cells_along(g.width), cy = cells_along(g.height);
  const std::vector<double> field = weibull_cohesion(uniform_field(static_cast<std::size_t>(cx) * cy, h.seed), h);
  std::vector<int> col_cell(nx);
  for (int col = 0; col < nx; ++col) col_cell[col] = cell_index(col, g.dx, h.cell, cx);
  std::vector<double> c(n);
  for (int row = 0; row < ny; ++row) {
    const std::size_t base = static_cast<std::size_t>(cell_index(row, g.dx, h.cell, cy)) * cx;
    for (int col = 0; col < nx; ++col) c[static_cast<std::size_t>(row) * nx + col] = field[base + col_cell[col]];
  }
  return c;
}

}  // namespace rocksph
