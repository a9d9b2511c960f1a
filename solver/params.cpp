#include "solver/params.hpp"

#include <cmath>
#include <sstream>

namespace rocksph {

Elastic::Elastic(const Material& m) {
  shear = m.youngs / (2.0 * (1.0 + m.poisson));
  lambda = m.youngs * m.poisson / ((1.0 + m.poisson) * (1.0 - 2.0 * m.poisson));
  p_wave = std::sqrt((lambda + 2.0 * shear) / m.density);
  bar_modulus = m.youngs / (1.0 - m.poisson * m.poisson);
}

namespace {
void require(bool ok, const char* field, const std::string& what) {
  if (!ok) throw InputError(field, what);
}
bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }
}  // namespace

void validate(const RunParams& p) {
  const auto& g = p.geometry;
  require(finite_positive(g.dx), "geometry.dx", "must be a finite positive spacing (m)");
  require(finite_positive(g.width), "geometry.width", "must be finite and positive (m)");
  require(finite_positive(g.height), "geometry.height", "must be finite and positive (m)");
  auto fits = [&](double len) {
    double n = len / g.dx;
    return std::abs(n - std::round(n)) < 1e-9 * n && std::round(n) >= 3;
  };
  require(fits(g.width), "geometry.width", "must be a whole number (>= 3) of spacings dx");
  require(fits(g.height), "geometry.height", "must be a whole number (>= 3) of spacings dx");
  require(std::isfinite(g.h_over_dx) && g.h_over_dx >= 0.8 && g.h_over_dx <= 2.0, "geometry.h_over_dx",
          "must lie in [0.8, 2]");
  require(std::isfinite(g.skin_over_dx) && g.skin_over_dx >= 0.0 && g.skin_over_dx <= 2.0,
          "geometry.skin_over_dx", "must lie in [0, 2]");

  const auto& m = p.material;
  require(finite_positive(m.density), "material.density", "must be finite and positive (kg/m^3)");
  require(finite_positive(m.youngs), "material.youngs", "must be finite and positive (Pa)");
  require(std::isfinite(m.poisson) && m.poisson > -1.0 && m.poisson < 0.5, "material.poisson",
          "must lie in (-1, 0.5)");
  require(std::isfinite(m.phi0_deg) && m.phi0_deg > 0 && m.phi0_deg < 90, "material.phi0_deg",
          "must lie in (0, 90) degrees");
  require(std::isfinite(m.phi1_deg) && m.phi1_deg > 0 && m.phi1_deg < 90, "material.phi1_deg",
          "must lie in (0, 90) degrees");
  require(m.phi1_deg <= m.phi0_deg, "material.phi1_deg", "must not exceed phi0_deg");
  require(std::isfinite(m.k1) && m.k1 > 0 && m.k1 <= 1, "material.k1", "must lie in (0, 1]");
  require(std::isfinite(m.k2) && m.k2 > 0 && m.k2 <= 1, "material.k2", "must lie in (0, 1]");

  const auto& h = p.heterogeneity;
  require(std::isfinite(h.weibull_m) && h.weibull_m > 0 && h.weibull_m <= 100, "heterogeneity.weibull_m",
          "must lie in (0, 100]");
  require(finite_positive(h.weibull_x0), "heterogeneity.weibull_x0", "must be finite and positive (Pa)");
  require(std::isfinite(h.uniform_cohesion) && h.uniform_cohesion >= 0, "heterogeneity.uniform_cohesion",
          "must be finite and >= 0 (Pa; 0 = Weibull)");

  const auto& l = p.loading;
  require(std::isfinite(l.platen_velocity) && l.platen_velocity >= 0 && l.platen_velocity < 100,
          "loading.platen_velocity", "must lie in [0, 100) m/s");

  const auto& n = p.numerics;
  require(finite_positive(n.dt), "numerics.dt", "must be finite and positive (s)");
  require(n.steps >= 0 && n.steps <= 100000000, "numerics.steps", "must lie in [0, 1e8]");
  require(std::isfinite(n.av_alpha) && n.av_alpha >= 0, "numerics.av_alpha", "must be finite and >= 0");
  require(std::isfinite(n.av_beta) && n.av_beta >= 0, "numerics.av_beta", "must be finite and >= 0");
  require(finite_positive(n.av_eta), "numerics.av_eta", "must be finite and positive");
  require(n.curve_every >= 1, "numerics.curve_every", "must be >= 1");
  require(n.ae_bin >= 1, "numerics.ae_bin", "must be >= 1");

  // Courant limit: dt * c_p / h <= 1 (the paper runs at 0.44); beyond it the leap-frog blows up.
  const double h_len = g.h_over_dx * g.dx;
  const double limit = h_len / Elastic(m).p_wave;
  if (n.dt > limit) {
    std::ostringstream os;
    os << "time step " << n.dt << " s exceeds the stability limit h/c_p = " << limit << " s";
    throw InputError("numerics.dt", os.str());
  }
}

double scheme_shape(int scheme) {
  switch (scheme) {
    case 1: return 2.5;
    case 2: return 3.0;
    case 3: return 4.0;
    case 4: return 5.0;
    default: throw InputError("scheme", "must be 1, 2, 3 or 4 (m = 2.5, 3, 4, 5)");
  }
}

}  // namespace rocksph
