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

namespace rocksph {
namespace {

// The energy of a drop by hand: the paper's map holds s = σx + σy, so only the deviatoric part
// r²/(2G) changes, and r after the drop is the yield radius of the new state (SPEC.md §5), worked
// out here from c, φ0, φ1, k1, k2 without the map's code.
constexpr double kE = 25e9, kNu = 0.3, kG = kE / (2 * (1 + kNu)), kArea = 1e-6;  // a 1 mm particle
const double kSin30 = 0.5, kSin5 = std::sin(5.0 * std::acos(-1.0) / 180.0), kTan30 = std::tan(std::acos(-1.0) / 6);

TEST(ReleasedEnergy, ShearDropOfTheWorkedUniaxialCaseByHand) {
  // SPEC.md §5: uniaxial compression σ1 = 3.464c fails in shear and drops to r1 = (Rt + C) sinφ1.
  const double c = 30e6, rt = c / kTan30;
  const double sigma1 = 2 * c * std::cos(std::acos(-1.0) / 6) / (1 - kSin30) * (1 + 1e-12);
  const Stress2 before{0, -sigma1, 0};
  const Strength m(c, std::acos(-1.0) / 6, 5.0 * std::acos(-1.0) / 180.0, 1 / 1.8, 0.5);
  const DropResult d = stress_drop(before, m, FailureState::intact);
  ASSERT_EQ(d.event, FailureEvent::shear);
  const double centre = sigma1 / 2, r0 = sigma1 / 2, r1 = (rt + centre) * kSin5;
  const double by_hand = (r0 * r0 - r1 * r1) / (2 * kG) * kArea;
  EXPECT_NEAR(released_energy(before, d.stress, kE, kNu, kArea), by_hand, 1e-9 * by_hand);
  EXPECT_NEAR(by_hand, 0.13613, 1e-5);  // J/m: c = 30 MPa, r0 = 51.96 MPa, r1 = 9.06 MPa
}

TEST(ReleasedEnergy, TensileDropByHand) {
  // σx = 30 MPa (tension), σy = −10 MPa: C = −10 MPa, r0 = 20 MPa, σ3 = −30 MPa beyond −Rt0 =
  // −28.87 MPa: a tensile failure; r0 stays below the initial line (Rt + C) sinφ0 = 20.98 MPa, so
  // no shear with it, and the stress drops onto the residual cut-off r1 = C + Rt1 = 4.43 MPa.
  const double c = 30e6, rt = c / kTan30, rt1 = 0.5 * rt / 1.8;
  const Stress2 before{30e6, -10e6, 0};
  const Strength m(c, std::acos(-1.0) / 6, 5.0 * std::acos(-1.0) / 180.0, 1 / 1.8, 0.5);
  const DropResult d = stress_drop(before, m, FailureState::intact);
  ASSERT_EQ(d.event, FailureEvent::tensile);
  ASSERT_EQ(d.state, FailureState::tensile);
  const double r0 = 20e6, r1 = -10e6 + rt1;
  const double by_hand = (r0 * r0 - r1 * r1) / (2 * kG) * kArea;
  EXPECT_NEAR(released_energy(before, d.stress, kE, kNu, kArea), by_hand, 1e-9 * by_hand);
  // And against ½ σ:ε written out (the mean part cancels only because the map holds it).
  EXPECT_NEAR(by_hand, (half_stress_strain(before, kE, kNu) - half_stress_strain(d.stress, kE, kNu)) * kArea,
              1e-9 * by_hand);
}

TEST(ReleasedEnergy, TheEdgeCapReleasesTheMeanPartToo) {
  // σx = 30 MPa, σy = 0: the tensile target radius C + Rt1 < 0, so the cap sets σx = σy = Rt1:
  // s falls from 30 to 28.87 MPa and r from 15 MPa to 0.
  const double c = 30e6, rt1 = 0.5 * (c / kTan30) / 1.8;
  const Stress2 before{30e6, 0, 0};
  const Strength m(c, std::acos(-1.0) / 6, 5.0 * std::acos(-1.0) / 180.0, 1 / 1.8, 0.5);
  const DropResult d = stress_drop(before, m, FailureState::intact);
  ASSERT_TRUE(d.capped);
  const double want = (half_stress_strain(before, kE, kNu) - half_stress_strain({rt1, rt1, 0}, kE, kNu)) * kArea;
  EXPECT_NEAR(released_energy(before, d.stress, kE, kNu, kArea), want, 1e-9 * want);
  EXPECT_GT(want, 0);
}

}  // namespace
}  // namespace rocksph
