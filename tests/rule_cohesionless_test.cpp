// The complete brittle drop (solver/rule_cohesionless.cpp) on worked cases of the paper's strength
// (c = 30 MPa, φ0 = 30°, φ1 = 5°, k1 = 1/1.8: Rt = 51.96, Rt0 = 28.87 MPa).
#include "solver/rule_cohesionless.hpp"

#include <gtest/gtest.h>

#include "verification/checks/analytic_checks.hpp"

namespace rocksph {
namespace {

const Strength& paper() {
  static const Strength s = particle_strength(Material{}, 30.0);
  return s;
}
double rt() { return paper().cohesion() / paper().tan_phi0(); }
DropResult drop(const Stress2& s, FailureState st) {
  return cohesionless_rule().make(RunParams{})->drop(s, paper(), st);
}

// Uniaxial shear failure (C = Rt): the mean held, the radius onto C sinφ1 (the paper's lands on
// (Rt + C) sinφ1, twice as large): σ1' = Rt (1 + sinφ1), σ3' = Rt (1 − sinφ1) >= 0.
TEST(RuleCohesionless, UniaxialShearFailureLandsOnTheLineThroughTheOrigin) {
  const Stress2 at = stress_at_shear_failure(rt(), paper());
  const DropResult r = drop(at, FailureState::intact);
  EXPECT_EQ(r.event, FailureEvent::shear);
  const Mohr after = mohr_of(r.stress);
  EXPECT_NEAR(after.centre, mohr_of(at).centre, 1e-12);
  EXPECT_NEAR(after.radius, rt() * paper().sin_phi1(), 1e-9);
  EXPECT_NEAR(after.sigma3(), rt() * (1 - paper().sin_phi1()), 1e-9);
}

// Tension beyond Rt0 with a tensile in-plane mean: nothing but zero stress is admissible.
TEST(RuleCohesionless, ATensileFailureUnderATensileMeanLeavesTheParticleStressFree) {
  const DropResult r = drop({29.5, -5.0, 0.0}, FailureState::intact);  // σ3 = −29.5 < −Rt0, C = −12.25
  EXPECT_EQ(r.event, FailureEvent::tensile);
  EXPECT_TRUE(r.capped);
  EXPECT_EQ(r.stress.sx, 0.0);
  EXPECT_EQ(r.stress.sy, 0.0);
  EXPECT_EQ(r.stress.txy, 0.0);
  EXPECT_EQ(drop(r.stress, r.state).event, FailureEvent::none);  // zero is a fixed point
}

// A tensile-failed particle compressed again carries no tension: its radius is held to C (σ3 = 0).
TEST(RuleCohesionless, ATensileFailedParticleKeepsNoTensileStrength) {
  const DropResult inside = drop({-5.0, -25.0, 0.0}, FailureState::tensile);  // C = 15, r0 = 10 < 15
  EXPECT_EQ(inside.k, 1.0);
  const DropResult r = drop({2.0, -30.0, 0.0}, FailureState::tensile);  // C = 14, r0 = 16: σ3 = −2
  EXPECT_EQ(r.state, FailureState::tensile);
  EXPECT_EQ(r.event, FailureEvent::none);
  EXPECT_NEAR(mohr_of(r.stress).sigma3(), 0.0, 1e-12);
  EXPECT_NEAR(mohr_of(r.stress).centre, 14.0, 1e-12);
}

}  // namespace
}  // namespace rocksph
