// RapidCheck properties of the stress-drop map (SPEC.md §5.6, §8 Eq. 13). ctest runs each with
// RC_PARAMS="seed=20200077 max_success=1000" (>= 1000 cases). Doubles come from integer grids
// (gen::inRange is integer-only) so that every case is constructive: no gen::suchThat, no discards.
//
// Tolerances are relative to the stress scale S = max(|sx|, |sy|, |txy|, Rt): the map's arithmetic
// (mean ± k half-difference) rounds at eps·S, so a radius or centre after a drop is exact to a few
// ulps of S, not of itself. Idempotency is "unchanged to 1e-12 S" (see solver/stress_drop.cpp).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <ostream>

#include "solver/stress_drop.hpp"
#include "verification/checks/analytic_checks.hpp"

namespace rocksph {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

}  // namespace

// RapidCheck prints counterexamples through showValue, found by argument-dependent lookup.
void showValue(FailureState s, std::ostream& os) { os << to_string(s); }
void showValue(FailureEvent e, std::ostream& os) { os << to_string(e); }

namespace {

// A double on the grid {lo, lo + 1, ..., hi} * step.
double grid(int lo, int hi, double step) { return *rc::gen::inRange(lo, hi + 1) * step; }

// c 5..100 MPa, φ0 10..60°, φ1 1..φ0 (tenths of a degree), k1, k2 in (0, 1] (steps of 0.001).
Strength any_strength() {
  const int phi0_tenths = *rc::gen::inRange(100, 601);
  const int phi1_tenths = *rc::gen::inRange(10, phi0_tenths + 1);
  return Strength{grid(5000, 100000, 1e-3), phi0_tenths * 0.1 * deg, phi1_tenths * 0.1 * deg,
                  grid(1, 1000, 1e-3), grid(1, 1000, 1e-3)};
}

// σx, σy in [-300, 100] MPa, τ in [-150, 150] MPa, steps of 1 kPa. One case in four is drawn from
// the tensile corner (σx, σy in [-30, 100], |τ| <= 50), so that tensile failures and the edge cap
// are not rare.
Stress2 any_stress() {
  if (*rc::gen::inRange(0, 4) == 0)
    return Stress2{grid(-30000, 100000, 1e-3), grid(-30000, 100000, 1e-3), grid(-50000, 50000, 1e-3)};
  return Stress2{grid(-300000, 100000, 1e-3), grid(-300000, 100000, 1e-3), grid(-150000, 150000, 1e-3)};
}

FailureState any_state() {
  return *rc::gen::element(FailureState::intact, FailureState::tensile, FailureState::shear);
}

double rt_of(const Strength& m) { return m.cohesion() / m.tan_phi0(); }

double scale(const Stress2& s, const Strength& m) {
  return std::max({std::abs(s.sx), std::abs(s.sy), std::abs(s.txy), rt_of(m)});
}

bool bit_equal(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool bit_equal(const Stress2& a, const Stress2& b) {
  return bit_equal(a.sx, b.sx) && bit_equal(a.sy, b.sy) && bit_equal(a.txy, b.txy);
}
double max_diff(const Stress2& a, const Stress2& b) {
  return std::max({std::abs(a.sx - b.sx), std::abs(a.sy - b.sy), std::abs(a.txy - b.txy)});
}

// The tensor in axes turned by theta.
Stress2 rotate(const Stress2& s, double theta) {
  const double c2 = std::cos(2 * theta), s2 = std::sin(2 * theta);
  const double mean = 0.5 * (s.sx + s.sy), half = 0.5 * (s.sx - s.sy);
  return Stress2{mean + half * c2 + s.txy * s2, mean - half * c2 - s.txy * s2, -half * s2 + s.txy * c2};
}

void classify(const DropResult& r) {
  RC_CLASSIFY(r.capped, "capped");
  RC_CLASSIFY(!r.capped && r.k < 1.0, "dropped");
  RC_CLASSIFY(r.event == FailureEvent::none && r.k == 1.0, "untouched");
  RC_CLASSIFY(r.event == FailureEvent::tensile, "tensile event");
  RC_CLASSIFY(r.event == FailureEvent::shear, "shear event");
  RC_CLASSIFY(r.event == FailureEvent::mode_change, "mode change");
}

RC_GTEST_PROP(StressDropProperties, PureAndDeterministic, ()) {
  const Stress2 s = any_stress();
  const Strength m = any_strength();
  const FailureState st = any_state();
  const DropResult a = stress_drop(s, m, st), b = stress_drop(s, m, st);
  RC_ASSERT(bit_equal(a.stress, b.stress));
  RC_ASSERT(a.state == b.state);
  RC_ASSERT(a.event == b.event);
  RC_ASSERT(bit_equal(a.k, b.k));
  RC_ASSERT(bit_equal(a.r0, b.r0));
  RC_ASSERT(bit_equal(a.r1, b.r1));
  RC_ASSERT(a.capped == b.capped);
  // The unchecked hot path is the same map.
  const DropResult u = stress_drop_unchecked(s, m, st);
  RC_ASSERT(bit_equal(u.stress, a.stress));
  RC_ASSERT(u.state == a.state && u.event == a.event);
}

RC_GTEST_PROP(StressDropProperties, Idempotent, ()) {
  const Stress2 s = any_stress();
  const Strength m = any_strength();
  const DropResult first = stress_drop(s, m, any_state());
  classify(first);
  const DropResult second = stress_drop(first.stress, m, first.state);
  RC_ASSERT(max_diff(second.stress, first.stress) <= 1e-12 * scale(s, m));
  RC_ASSERT(second.state == first.state);
  RC_ASSERT(second.event == FailureEvent::none);
}

RC_GTEST_PROP(StressDropProperties, FrameInvariant, ()) {
  const Stress2 s = any_stress();
  const Strength m = any_strength();
  const FailureState st = any_state();
  const double theta = grid(0, 3599, 0.1) * deg;
  const DropResult direct = stress_drop(s, m, st);
  const DropResult turned = stress_drop(rotate(s, theta), m, st);
  RC_ASSERT(turned.event == direct.event);
  RC_ASSERT(turned.state == direct.state);
  RC_ASSERT(turned.capped == direct.capped);
  RC_ASSERT(max_diff(rotate(turned.stress, -theta), direct.stress) <= 1e-9 * scale(s, m));
}

RC_GTEST_PROP(StressDropProperties, CentrePreservedUnlessCapped, ()) {
  const Stress2 s = any_stress();
  const Strength m = any_strength();
  const DropResult r = stress_drop(s, m, any_state());
  RC_CLASSIFY(r.capped, "capped");
  if (r.capped) return;  // capped: C moves to -Rt1 by design
  RC_ASSERT(std::abs(mohr_of(r.stress).centre - mohr_of(s).centre) <= 1e-12 * scale(s, m));
}

RC_GTEST_PROP(StressDropProperties, PrincipalAxesPreserved, ()) {
  const Stress2 s = any_stress();
  const Strength m = any_strength();
  const DropResult r = stress_drop(s, m, any_state());
  if (r.capped || r.r0 == 0.0 || r.r1 == 0.0) return;  // no direction to keep
  const double S = scale(s, m);
  // The deviator is scaled by k >= 0, hence keeps its direction ...
  RC_ASSERT(std::abs(0.5 * (r.stress.sx - r.stress.sy) - r.k * 0.5 * (s.sx - s.sy)) <= 1e-12 * S);
  RC_ASSERT(std::abs(r.stress.txy - r.k * s.txy) <= 1e-12 * S);
  // ... and the principal angle is unchanged (where the output deviator is not lost in rounding).
  if (r.r1 > 1e-3 * S) {
    const double before = 0.5 * std::atan2(2 * s.txy, s.sx - s.sy);
    const double after = 0.5 * std::atan2(2 * r.stress.txy, r.stress.sx - r.stress.sy);
    const double d = std::remainder(after - before, std::numbers::pi);  // axes are modulo pi
    RC_ASSERT(std::abs(d) <= 1e-9);
  }
}

RC_GTEST_PROP(StressDropProperties, RadiusNeverIncreasesAndKInUnitInterval, ()) {
  const Stress2 s = any_stress();
  const Strength m = any_strength();
  const DropResult r = stress_drop(s, m, any_state());
  classify(r);
  RC_ASSERT(r.k >= 0.0 && r.k <= 1.0);
  RC_ASSERT(r.r1 <= r.r0);
  RC_ASSERT(mohr_of(r.stress).radius <= r.r0 + 1e-12 * scale(s, m));
  RC_ASSERT(std::isfinite(r.stress.sx) && std::isfinite(r.stress.sy) && std::isfinite(r.stress.txy));
  RC_ASSERT(std::isfinite(r.k) && std::isfinite(r.r0) && std::isfinite(r.r1));
}

RC_GTEST_PROP(StressDropProperties, InsideYieldRadiusIsBitUntouched, ()) {
  const Strength m = any_strength();
  const FailureState st = any_state();
  const double rt = rt_of(m), rt1 = m.k2() * m.k1() * rt;
  // A circle at a fraction f < 1 of R(C), with C > -Rt1 so that R(C) > 0 for every state.
  const double centre = -rt1 + grid(1, 400000, 1e-3);
  const double f = grid(0, 999, 1e-3), theta = grid(0, 1799, 0.1) * deg;
  const double r = f * yield_radius(st, centre, m);
  const Stress2 s{-centre + r * std::cos(2 * theta), -centre - r * std::cos(2 * theta), r * std::sin(2 * theta)};
  const DropResult out = stress_drop(s, m, st);
  RC_ASSERT(bit_equal(out.stress, s));
  RC_ASSERT(out.state == st);
  RC_ASSERT(out.event == FailureEvent::none);
  RC_ASSERT(out.k == 1.0 && !out.capped);
  RC_ASSERT(bit_equal(out.r1, out.r0));
}

RC_GTEST_PROP(StressDropProperties, UnfailedIntactIsBitUntouched, ()) {
  // Over random stresses: whenever an intact particle does not fail, nothing moves.
  const Stress2 s = any_stress();
  const Strength m = any_strength();
  const DropResult r = stress_drop(s, m, FailureState::intact);
  RC_CLASSIFY(r.event == FailureEvent::none, "not failed");
  if (r.event == FailureEvent::none) {
    RC_ASSERT(r.state == FailureState::intact);
    RC_ASSERT(bit_equal(r.stress, s));
    RC_ASSERT(mohr_of(s).radius <= yield_radius(FailureState::intact, mohr_of(s).centre, m));
  } else {
    RC_ASSERT(r.state != FailureState::intact);
  }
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
