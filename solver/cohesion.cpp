#include "solver/cohesion.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sf_gamma.h>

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

}  // namespace rocksph
