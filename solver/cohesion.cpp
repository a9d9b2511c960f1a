#include "solver/cohesion.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sf_gamma.h>

#include <memory>

namespace rocksph {

std::vector<double> uniform_field(std::size_t n, std::uint64_t seed) {
  std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
  gsl_rng_set(rng.get(), static_cast<unsigned long>(seed));
  std::vector<double> u(n);
  for (auto& v : u) v = gsl_rng_uniform_pos(rng.get());  // open interval: no c = 0 or infinity
  return u;
}

double weibull_scale(const Heterogeneity& h) {
  return h.mean_matched ? h.weibull_x0 / gsl_sf_gamma(1.0 + 1.0 / h.weibull_m) : h.weibull_x0;
}

std::vector<double> weibull_cohesion(const std::vector<double>& u, const Heterogeneity& h) {
  const double scale = weibull_scale(h);
  std::vector<double> c(u.size());
  for (std::size_t i = 0; i < u.size(); ++i)
    c[i] = h.uniform_cohesion > 0 ? h.uniform_cohesion : gsl_cdf_weibull_Pinv(u[i], scale, h.weibull_m);
  return c;
}

}  // namespace rocksph
