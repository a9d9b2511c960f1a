// The energy density of solver/energy.hpp against ½ σ:ε, with ε from the plane-strain compliance
// written out independently (SPEC.md §11): εx = ((1 − ν²)σx − ν(1 + ν)σy) / E, γxy = τ / G.
#include "solver/energy.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rocksph {
namespace {

double half_stress_strain(const Stress2& s, double e, double nu) {
  const double ex = ((1 - nu * nu) * s.sx - nu * (1 + nu) * s.sy) / e;
  const double ey = ((1 - nu * nu) * s.sy - nu * (1 + nu) * s.sx) / e;
  const double gxy = s.txy * 2 * (1 + nu) / e;
  return 0.5 * (s.sx * ex + s.sy * ey + s.txy * gxy);
}

TEST(ElasticEnergy, IsHalfStressTimesPlaneStrainStrain) {
  const Stress2 cases[] = {{-30e6, -10e6, 4e6}, {5e6, -70e6, -12e6}, {2e6, 2e6, 0}, {0, 0, 9e6}};
  for (const double nu : {-0.5, 0.0, 0.2, 0.3, 0.49})
    for (const Stress2& s : cases) {
      const double want = half_stress_strain(s, 25e9, nu);
      EXPECT_NEAR(elastic_energy_density(s, 25e9, nu), want, 1e-12 * want) << "nu " << nu << " sx " << s.sx;
    }
}

TEST(ElasticEnergy, UniaxialIsSigmaSquaredOverTwiceTheBarModulus) {
  // σy alone under plane strain: w = σ² (1 − ν²) / (2E) = σ² / (2E').
  const double e = 25e9, nu = 0.3, sigma = -40e6;
  EXPECT_NEAR(elastic_energy_density({0, sigma, 0}, e, nu), sigma * sigma * (1 - nu * nu) / (2 * e), 1e-9);
}

TEST(ElasticEnergy, HoldingTheSumAndLoweringTheRadiusReleasesEnergy) {
  const Stress2 before{-10e6, -50e6, 5e6}, after{-25e6, -35e6, 1e6};  // same sum, smaller radius
  EXPECT_LT(elastic_energy_density(after, 25e9, 0.3), elastic_energy_density(before, 25e9, 0.3));
}

}  // namespace
}  // namespace rocksph
