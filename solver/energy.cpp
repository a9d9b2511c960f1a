#include "solver/energy.hpp"

namespace rocksph {

double elastic_energy_density(const Stress2& s, double youngs, double poisson) {
  const double e_plane = youngs / (1.0 - poisson * poisson);
  const double nu_plane = poisson / (1.0 - poisson);
  const double shear = youngs / (2.0 * (1.0 + poisson));
  const double sum = s.sx + s.sy;
  const double r = mohr_of(s).radius;
  // The mean and the deviatoric parts separate: a drop that holds the sum and lowers r releases energy.
  return sum * sum * (1.0 - nu_plane) / (4.0 * e_plane) + r * r / (2.0 * shear);
}

double released_energy(const Stress2& before, const Stress2& after, double youngs, double poisson, double volume) {
  return (elastic_energy_density(before, youngs, poisson) - elastic_energy_density(after, youngs, poisson)) * volume;
}

}  // namespace rocksph
