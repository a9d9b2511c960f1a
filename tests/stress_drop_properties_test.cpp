// RapidCheck properties of the paper's stress-drop map alone (SPEC.md §5.6, §8 Eq. 13): what the
// family's suite (failure_rule_suite.hpp: purity, idempotence, frame invariance, admissibility,
// dissipation, ... and the held mean stress, shu2020's own invariant) does not say about this map.
// ctest runs each with RC_PARAMS="seed=20200077 max_success=1000" (>= 1000 cases). Generators and
// tolerances: rule_generators.hpp.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "rule_generators.hpp"
#include "solver/stress_drop.hpp"
#include "verification/checks/analytic_checks.hpp"

namespace rocksph {
namespace {

using namespace rule_gen;

RC_GTEST_PROP(StressDropProperties, CheckedAndUncheckedAreOneMap, ()) {
  const Stress2 s = any_stress();
  const Strength m = any_strength();
  const FailureState st = any_state();
  const DropResult a = stress_drop(s, m, st), u = stress_drop_unchecked(s, m, st);
  RC_ASSERT(bit_equal(u.stress, a.stress));
  RC_ASSERT(u.state == a.state && u.event == a.event && u.capped == a.capped);
  RC_ASSERT(bit_equal(u.k, a.k) && bit_equal(u.r1, a.r1));
}

RC_GTEST_PROP(StressDropProperties, DeviatorScaledByK, ()) {
  const Stress2 s = any_stress();
  const Strength m = any_strength();
  const DropResult r = stress_drop(s, m, any_state());
  if (r.capped) return;  // the cap sets the stress, it does not scale it
  const double S = scale(s, m);
  // Eqs. 7-9: the deviator is scaled by k >= 0, hence keeps its direction.
  RC_ASSERT(std::abs(0.5 * (r.stress.sx - r.stress.sy) - r.k * 0.5 * (s.sx - s.sy)) <= 1e-12 * S);
  RC_ASSERT(std::abs(r.stress.txy - r.k * s.txy) <= 1e-12 * S);
}

RC_GTEST_PROP(StressDropProperties, DroppedStateLiesOnNewYieldRadius, ()) {
  const Stress2 s = any_stress();
  const Strength m = any_strength();
  const DropResult r = stress_drop(s, m, any_state());
  if (r.k == 1.0 && !r.capped) return;  // untouched: nothing dropped
  const Mohr after = mohr_of(r.stress);
  const double S = scale(s, m);
  RC_ASSERT(std::abs(after.radius - yield_radius(r.state, after.centre, m)) <= 1e-12 * S);
  if (!r.capped) RC_ASSERT(std::abs(r.r1 - yield_radius(r.state, mohr_of(s).centre, m)) <= 1e-12 * S);
}

RC_GTEST_PROP(StressDropProperties, MohrAgreesWithEigen, ()) {
  const Stress2 s = any_stress();
  Eigen::Matrix2d t;
  t << s.sx, s.txy, s.txy, s.sy;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(t, Eigen::EigenvaluesOnly);
  const Mohr mc = mohr_of(s);
  const double S = std::max({std::abs(s.sx), std::abs(s.sy), std::abs(s.txy), 1e-300});
  // Eigen's ascending tension-positive eigenvalues are -σ1 <= -σ3 (compression-positive).
  RC_ASSERT(std::abs(-eig.eigenvalues()(0) - mc.sigma1()) <= 1e-10 * S);
  RC_ASSERT(std::abs(-eig.eigenvalues()(1) - mc.sigma3()) <= 1e-10 * S);
}

RC_GTEST_PROP(StressDropProperties, Eq13SignMatchesBracket, ()) {
  const int phi0_tenths = *rc::gen::inRange(100, 601);
  const double phi0 = phi0_tenths * 0.1 * deg, phi1 = *rc::gen::inRange(10, phi0_tenths) * 0.1 * deg;
  const double k1 = grid(1, 1000, 1e-3), k2 = grid(1, 1000, 1e-3);
  const double c1 = grid(5000, 95000, 1e-3), c2 = c1 + grid(10, 10000, 1e-3);
  const double s0 = std::sin(phi0), s1 = std::sin(phi1);
  // The centre range where a circle on the initial line fails in shear only (σ3 + Rt0 >= 0) and its
  // drop lands on the residual line rather than the cut-off: C >= Rt max(0, (sinφ0 - k1)/(1 -
  // sinφ0), (sinφ1 - k1 k2)/(1 - sinφ1)), plus a margin against rounding; then up to 3 Rt beyond.
  const auto particle = [&](double c) {
    const Strength m{c, phi0, phi1, k1, k2};
    const double rt = c / std::tan(phi0);
    const double lo = rt * (std::max({0.0, (s0 - k1) / (1 - s0), (s1 - k1 * k2) / (1 - s1)}) + 1e-6);
    const Stress2 s = stress_at_shear_failure(lo + grid(0, 3000, 1e-3) * rt, m);
    return std::pair{m, s};
  };
  const auto [m1, p1] = particle(c1);
  const auto [m2, p2] = particle(c2);
  const DropResult r1 = stress_drop(p1, m1, FailureState::intact), r2 = stress_drop(p2, m2, FailureState::intact);
  RC_ASSERT(r1.event == FailureEvent::shear && r2.event == FailureEvent::shear);
  const double C1 = mohr_of(p1).centre, C2 = mohr_of(p2).centre;
  const double S = std::max(C1 + rt_of(m1), C2 + rt_of(m2));
  RC_ASSERT(std::abs(r1.r1 - (rt_of(m1) + C1) * s1) <= 1e-12 * S);  // on the residual line (Eq. 6)
  RC_ASSERT(std::abs(r2.r1 - (rt_of(m2) + C2) * s1) <= 1e-12 * S);
  const double measured = (r2.r0 - r2.r1) - (r1.r0 - r1.r1);
  const double closed = eq13_d21(C1, c1, C2, c2, phi0, phi1);
  RC_ASSERT(std::abs(measured - closed) <= 1e-10 * S);
  const double bracket = C2 - C1 + (c2 - c1) / std::tan(phi0);
  RC_CLASSIFY(C2 >= C1, "case 1: C2 >= C1");
  RC_CLASSIFY(C2 < C1 && bracket > 0, "case 2: C2 < C1, bracket > 0");
  RC_CLASSIFY(bracket < 0, "case 3: bracket < 0");
  if (std::abs(closed) > 1e-9 * S) RC_ASSERT((measured > 0) == (bracket > 0));
  if (C2 >= C1) RC_ASSERT(measured > 0);  // the paper's case 1
}

}  // namespace
}  // namespace rocksph
