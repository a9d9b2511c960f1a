#pragma once
// RapidCheck generators and comparisons for failure rules, shared by the family's property suite
// (failure_rule_suite.cpp) and the paper-only properties (stress_drop_properties_test.cpp).
// Doubles come from integer grids (gen::inRange is integer-only) so that every case is constructive:
// no gen::suchThat, no discards.
//
// Tolerances are relative to the stress scale S = max(|sx|, |sy|, |txy|, Rt): a map's arithmetic
// (mean ± k half-difference) rounds at eps·S, so a radius or centre after a drop is exact to a few
// ulps of S, not of itself. Idempotency is "unchanged to 1e-12 S" (see solver/stress_drop.cpp).
#include <rapidcheck.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <ostream>

#include "solver/stress_drop.hpp"

namespace rocksph {

// RapidCheck prints counterexamples through showValue, found by argument-dependent lookup.
inline void showValue(FailureState s, std::ostream& os) { os << to_string(s); }
inline void showValue(FailureEvent e, std::ostream& os) { os << to_string(e); }

namespace rule_gen {

constexpr double deg = std::numbers::pi / 180.0;

// A double on the grid {lo, lo + 1, ..., hi} * step.
inline double grid(int lo, int hi, double step) { return *rc::gen::inRange(lo, hi + 1) * step; }

// c 5..100 MPa, φ0 10..60°, φ1 1..φ0 (tenths of a degree), k1, k2 in (0, 1] (steps of 0.001).
inline Strength any_strength() {
  const int phi0_tenths = *rc::gen::inRange(100, 601);
  const int phi1_tenths = *rc::gen::inRange(10, phi0_tenths + 1);
  return Strength{grid(5000, 100000, 1e-3), phi0_tenths * 0.1 * deg, phi1_tenths * 0.1 * deg, grid(1, 1000, 1e-3),
                  grid(1, 1000, 1e-3)};
}

// σx, σy in [-300, 100] MPa, τ in [-150, 150] MPa, steps of 1 kPa. One case in four is drawn from
// the tensile corner (σx, σy in [-30, 100], |τ| <= 50), so that tensile failures and the edge cap
// are not rare.
inline Stress2 any_stress() {
  if (*rc::gen::inRange(0, 4) == 0)
    return Stress2{grid(-30000, 100000, 1e-3), grid(-30000, 100000, 1e-3), grid(-50000, 50000, 1e-3)};
  return Stress2{grid(-300000, 100000, 1e-3), grid(-300000, 100000, 1e-3), grid(-150000, 150000, 1e-3)};
}

// For a rule of strength m: one case in four near the apex of its surfaces (C in [−Rt, Rt], r up to
// 1.5 Rt, any axes), where the tension cut-off, the residual line and the edge cap meet and the
// rules of the family differ most; otherwise any_stress().
inline Stress2 any_stress(const Strength& m) {
  if (*rc::gen::inRange(0, 4) != 0) return any_stress();
  const double rt = m.cohesion() / m.tan_phi0();
  const double centre = rt * grid(-1000, 1000, 1e-3), r = rt * grid(0, 1500, 1e-3), theta = grid(0, 1799, 0.1) * deg;
  return Stress2{-centre + r * std::cos(2 * theta), -centre - r * std::cos(2 * theta), r * std::sin(2 * theta)};
}

inline FailureState any_state() {
  return *rc::gen::element(FailureState::intact, FailureState::tensile, FailureState::shear);
}

inline double rt_of(const Strength& m) { return m.cohesion() / m.tan_phi0(); }

inline double scale(const Stress2& s, const Strength& m) {
  return std::max({std::abs(s.sx), std::abs(s.sy), std::abs(s.txy), rt_of(m)});
}

inline bool bit_equal(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
inline bool bit_equal(const Stress2& a, const Stress2& b) {
  return bit_equal(a.sx, b.sx) && bit_equal(a.sy, b.sy) && bit_equal(a.txy, b.txy);
}
inline double max_diff(const Stress2& a, const Stress2& b) {
  return std::max({std::abs(a.sx - b.sx), std::abs(a.sy - b.sy), std::abs(a.txy - b.txy)});
}

// The tensor in axes turned by theta.
inline Stress2 rotate(const Stress2& s, double theta) {
  const double c2 = std::cos(2 * theta), s2 = std::sin(2 * theta);
  const double mean = 0.5 * (s.sx + s.sy), half = 0.5 * (s.sx - s.sy);
  return Stress2{mean + half * c2 + s.txy * s2, mean - half * c2 - s.txy * s2, -half * s2 + s.txy * c2};
}

inline void classify(const DropResult& r) {
  RC_CLASSIFY(r.capped, "capped");
  RC_CLASSIFY(!r.capped && r.k < 1.0, "dropped");
  RC_CLASSIFY(r.event == FailureEvent::none && r.k == 1.0, "untouched");
  RC_CLASSIFY(r.event == FailureEvent::tensile, "tensile event");
  RC_CLASSIFY(r.event == FailureEvent::shear, "shear event");
  RC_CLASSIFY(r.event == FailureEvent::mode_change, "mode change");
}

}  // namespace rule_gen
}  // namespace rocksph
