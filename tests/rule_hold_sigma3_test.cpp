// The drop at constant σ3 (solver/rule_hold_sigma3.cpp) on worked cases of the paper's strength
// (c = 30 MPa, φ0 = 30°, φ1 = 5°, SPEC.md §2), against closed forms derived in docs/failure-rules.md.
#include "solver/rule_hold_sigma3.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "verification/checks/analytic_checks.hpp"

namespace rocksph {
namespace {

const Strength& paper_rule_hold_sigma3() {
  static const Strength s = particle_strength(Material{}, 30.0);
  return s;
}
double rt_rule_hold_sigma3() { return paper_rule_hold_sigma3().cohesion() / paper_rule_hold_sigma3().tan_phi0(); }

// Uniaxial (σ3 = 0): shear failure at σ1 = 2 Rt = 3.464 c; σ3 stays 0 and σ1 falls to the residual
// line through σ3 = 0: σ1' = 2 Rt sinφ1 / (1 − sinφ1) = 9.9223 MPa (the paper's rule: σ1 = 61.0, σ3 = 42.9).
TEST(RuleHoldSigma3, UniaxialShearFailureKeepsSigma3AndDropsSigma1ToTheResidualLine) {
  const Stress2 at = stress_at_shear_failure(rt_rule_hold_sigma3(), paper_rule_hold_sigma3());  // C = Rt: σ3 = 0 along x
  ASSERT_NEAR(mohr_of(at).sigma3(), 0.0, 1e-12);
  const DropResult r = hold_sigma3_rule().make(RunParams{})->drop(at, paper_rule_hold_sigma3(), FailureState::intact);
  EXPECT_EQ(r.event, FailureEvent::shear);
  EXPECT_EQ(r.state, FailureState::shear);
  const Mohr after = mohr_of(r.stress);
  const double s1 = paper_rule_hold_sigma3().sin_phi1();
  EXPECT_NEAR(after.sigma3(), mohr_of(at).sigma3(), 1e-12);
  EXPECT_NEAR(after.sigma1(), 2 * rt_rule_hold_sigma3() * s1 / (1 - s1), 1e-12);
  EXPECT_NEAR(after.sigma1(), 9.9223, 1e-4);
  EXPECT_NEAR(r.r1, after.radius, 1e-12);
}

// Confined (σ3 = 10 MPa): the circle through σ3 tangent to (Rt + C) sinφ1.
TEST(RuleHoldSigma3, ConfinedShearFailureLandsOnTheResidualLineAtTheSameSigma3) {
  const double s0 = paper_rule_hold_sigma3().sin_phi0(), sigma3 = 10.0;
  const double centre = (sigma3 + rt_rule_hold_sigma3() * s0) / (1 - s0);  // C - r0 = σ3 with r0 = (Rt + C) sinφ0
  const Stress2 at = stress_at_shear_failure(centre, paper_rule_hold_sigma3());
  const DropResult r = hold_sigma3_rule().make(RunParams{})->drop(at, paper_rule_hold_sigma3(), FailureState::intact);
  const Mohr after = mohr_of(r.stress);
  EXPECT_NEAR(after.sigma3(), sigma3, 1e-9);
  EXPECT_NEAR(after.radius, (rt_rule_hold_sigma3() + after.centre) * paper_rule_hold_sigma3().sin_phi1(), 1e-9);
  EXPECT_LT(after.centre, mohr_of(at).centre);  // the mean is not held: σ1 fell, σ3 did not move
}

// A tensile σ3 (the classical analyses hold a confining one): the paper's drop, bit for bit.
TEST(RuleHoldSigma3, WithATensileSigma3ItIsThePapersDrop) {
  const Stress2 in{5.0, -120.0, 3.0};  // σ3 ≈ −5 MPa (tension), beyond the initial line
  const DropResult a = hold_sigma3_rule().make(RunParams{})->drop(in, paper_rule_hold_sigma3(), FailureState::intact);
  const DropResult b = stress_drop_unchecked(in, paper_rule_hold_sigma3(), FailureState::intact);
  ASSERT_LT(mohr_of(in).sigma3(), 0.0);
  EXPECT_EQ(a.event, FailureEvent::shear);
  EXPECT_EQ(a.stress.sx, b.stress.sx);
  EXPECT_EQ(a.stress.sy, b.stress.sy);
  EXPECT_EQ(a.stress.txy, b.stress.txy);
}

}  // namespace
}  // namespace rocksph
