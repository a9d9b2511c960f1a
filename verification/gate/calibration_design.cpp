#include "verification/gate/calibration_design.hpp"

#include <gsl/gsl_rng.h>

#include <memory>
#include <stdexcept>

namespace rocksph {

namespace {

const Parameter& number_parameter(const char* field) {
  const Parameter* p = find_parameter(field);
  if (!p || p->kind() != ParamKind::number) throw std::logic_error(std::string("calibration design: no number ") + field);
  return *p;
}

CalibrationChange change_of(const char* name, const char* field, double value) {
  const Parameter& p = number_parameter(field);
  return {name, &p, value, std::get<double>(p.default_value())};
}

}  // namespace

std::vector<HarmlessFamily> harmless_families() {
  // The sizes: each moved every final state and the final AE of 41-47 of 64 runs (issue 23's trial);
  // the scan and the null gates' own decorrelated share measure it again.
  return {{"density", &number_parameter("material.density"), 2e-5},
          {"poisson", &number_parameter("material.poisson"), 4e-5},
          {"av_alpha", &number_parameter("numerics.av_alpha"), 2e-4},
          {"platen_velocity", &number_parameter("loading.platen_velocity"), 2e-5}};
}

std::vector<double> family_perturbations(double size, std::size_t n, std::uint64_t seed) {
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> r(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(r.get(), static_cast<unsigned long>(seed));
  std::vector<double> eps;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = gsl_rng_uniform(r.get());
    const double sign = gsl_rng_uniform(r.get()) < 0.5 ? -1.0 : 1.0;
    eps.push_back(sign * size * (1.0 + u));
  }
  return eps;
}

std::uint64_t family_seed(std::uint64_t perturbation_seed, std::size_t f) { return perturbation_seed + 1000 * (f + 1); }
std::uint64_t ladder_seed(std::uint64_t perturbation_seed, std::size_t c) { return perturbation_seed + 100000 + 1000 * c; }

RunParams perturbed(const RunParams& reference, const Parameter& parameter, double eps) {
  RunParams r = reference;
  parameter.access.set(r, std::get<double>(parameter.value(reference)) * (1.0 + eps));
  return r;
}

std::vector<CalibrationChange> dose_ladder() {
  return {change_of("phi1_5.25", "material.phi1_deg", 5.25), change_of("phi1_5.5", "material.phi1_deg", 5.5),
          change_of("phi1_6", "material.phi1_deg", 6.0),     change_of("k2_0.55", "material.k2", 0.55),
          change_of("k2_0.7", "material.k2", 0.7),           change_of("x0_33.165", "heterogeneity.weibull_x0", 33.165e6),
          change_of("x0_33.33", "heterogeneity.weibull_x0", 33.33e6), change_of("x0_33.66", "heterogeneity.weibull_x0", 33.66e6)};
}

nlohmann::json change_config(const CalibrationChange& c) {
  return {{std::string(c.parameter->group), {{std::string(c.parameter->key), c.value}}}};
}

}  // namespace rocksph
