// The brittle stress drop under invariant spherical stress (SPEC.md §5; paper Section 3, Eqs. 5-11).
//
// Choices this file makes where SPEC.md leaves room (each is tested in tests/stress_drop_test.cpp):
//
// * Floating point. The tensile criterion σ3 + Rt0 < 0 is evaluated as `C + Rt0 < r0`, i.e. with
//   the same rounded value C + Rt0 that appears in the intact yield radius. So "intact and not
//   failed" implies "r0 <= R_intact(C)" exactly, and an intact particle is never moved.
// * Untouched means bit-untouched: a state with r0 <= R(C) (inside or exactly on the surface of its
//   state) is returned as the very same doubles, with k = 1 and r1 = r0.
// * Drops are tolerance-free: a particle drops only when r0 > R(C) strictly. The rounded output
//   lies on R(C) to a few ulps of the stress scale, possibly a hair outside; applying the map again
//   then moves it by O(eps) of the stress scale. Idempotency is therefore defined (and tested) as
//   "unchanged to 1e-12 relative to the stress scale, same state, no event", not as bit equality.
// * An intact particle that meets a criterion fails (state and AE event change) even when its new
//   state's radius is >= r0 (k clamps to 1: stress untouched). This happens only for φ1 = φ0 with
//   the circle exactly on the initial line.
// * Steps 1 and 2 of SPEC.md §5 run in sequence within one call: an intact particle that fails in
//   tension while its circle also reaches the initial line becomes shear-failed at once. The event
//   is then `tensile` (its one AE event, mode tensile); the mode change is not reported separately.
//   Without this, the drop could land exactly on the initial line in the tensile state and a second
//   application would report a mode change, breaking idempotency. Consumers must take the AE mode
//   from the event, not from the state.
// * Edge cap (target radius < 0): σx = σy = Rt1, τ = 0. Its centre is C = -Rt1 exactly (the sum and
//   halving of equal doubles are exact), so R(C) = min((Rt - Rt1) sinφ, 0) = 0 = r0: the capped
//   stress lies on the surface of both failed states and is a fixed point. A tensile-failed capped
//   particle stays tensile on a second application because the initial line there, (Rt - Rt1) sinφ0,
//   is > 0 = r0, except at k1 = k2 = 1 (Rt1 = Rt, the cap point is the apex): but then the cap needs
//   C < -Rt1 = -Rt, where the initial line is negative, so step 2 has already made it shear-failed.
#include "solver/stress_drop.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "solver/errors.hpp"

namespace rocksph {

std::string_view to_string(FailureState s) {
  switch (s) {
    case FailureState::intact: return "intact";
    case FailureState::tensile: return "tensile";
    case FailureState::shear: return "shear";
  }
  return "invalid";
}

std::string_view to_string(FailureEvent e) {
  switch (e) {
    case FailureEvent::none: return "none";
    case FailureEvent::tensile: return "tensile";
    case FailureEvent::shear: return "shear";
    case FailureEvent::mode_change: return "mode_change";
  }
  return "invalid";
}

FailureState parse_failure_state(std::string_view s) {
  if (s == "intact") return FailureState::intact;
  if (s == "tensile") return FailureState::tensile;
  if (s == "shear") return FailureState::shear;
  throw InputError("state", "unknown failure state '" + std::string(s.substr(0, 40)) + (s.size() > 40 ? "..." : "") + "' (intact, tensile, shear)");
}

Mohr mohr_of(const Stress2& s) {
  const double half_diff = 0.5 * (s.sx - s.sy);
  return Mohr{-0.5 * (s.sx + s.sy), std::sqrt(half_diff * half_diff + s.txy * s.txy)};
}

namespace {

// The strengths derived once per call. Every criterion and radius below is built from these
// same rounded values, so comparisons between them are consistent in floating point.
struct Derived {
  double rt;    // Rt = c / tanφ0, theoretical tensile strength (the apex is at C = -Rt)
  double rt0;   // Rt0 = k1 Rt, actual
  double rt1;   // Rt1 = k2 Rt0, residual
  double sin0;  // sinφ0
  double sin1;  // sinφ1
};

Derived derive(const Strength& m) {
  const double rt = m.cohesion() / m.tan_phi0();
  const double rt0 = m.k1() * rt;
  return Derived{rt, rt0, m.k2() * rt0, m.sin_phi0(), m.sin_phi1()};
}

// The initial Mohr-Coulomb line (Rt + C) sinφ0.
double initial_line(double centre, const Derived& d) { return (d.rt + centre) * d.sin0; }

double radius(FailureState state, double centre, const Derived& d) {
  switch (state) {
    case FailureState::intact: return std::min(initial_line(centre, d), centre + d.rt0);
    case FailureState::tensile: return std::min(initial_line(centre, d), centre + d.rt1);
    case FailureState::shear: return std::min((d.rt + centre) * d.sin1, centre + d.rt1);
  }
  return 0.0;  // unreachable for a valid enum
}

// Steps 1 and 2 of SPEC.md §5: the state transition and its event, judged on the input stress.
void transition(double centre, double r0, const Derived& d, FailureState& state, FailureEvent& event) {
  const double line0 = initial_line(centre, d);
  if (state == FailureState::intact) {
    if (centre + d.rt0 < r0) {  // σ3 + Rt0 < 0, rounded like the intact cut-off radius
      state = FailureState::tensile;
      event = FailureEvent::tensile;
    } else if (r0 >= line0) {
      state = FailureState::shear;
      event = FailureEvent::shear;
    }
  }
  if (state == FailureState::tensile && r0 >= line0) {
    state = FailureState::shear;
    if (event == FailureEvent::none) event = FailureEvent::mode_change;
  }
}

void require(bool ok, const char* field, const std::string& what) {
  if (!ok) throw InputError(field, what);
}

// Beyond this the square in Eq. 5 could overflow; no rock stress comes near it in any unit.
constexpr double max_magnitude = 1e100;

bool finite_bounded(double v) { return std::isfinite(v) && std::abs(v) <= max_magnitude; }

}  // namespace

Strength::Strength(double cohesion, double phi0, double phi1, double k1, double k2)
    : cohesion_(cohesion), tan_phi0_(std::tan(phi0)), sin_phi0_(std::sin(phi0)), sin_phi1_(std::sin(phi1)), k1_(k1),
      k2_(k2) {
  require(finite_bounded(cohesion) && cohesion > 0.0, "c", "must be finite and > 0");
  require(std::isfinite(phi0) && phi0 > 0.0 && phi0 < std::numbers::pi / 2, "phi0",
          "must lie in (0, pi/2) rad, i.e. (0, 90) degrees");
  require(std::isfinite(phi1) && phi1 > 0.0 && phi1 <= phi0, "phi1", "must lie in (0, phi0]");
  require(std::isfinite(k1) && k1 > 0.0 && k1 <= 1.0, "k1", "must lie in (0, 1]");
  require(std::isfinite(k2) && k2 > 0.0 && k2 <= 1.0, "k2", "must lie in (0, 1]");
}

double yield_radius(FailureState state, double centre, const Strength& m) {
  return radius(state, centre, derive(m));
}

Onset failure_onset(const Mohr& before, const Strength& m, FailureState state) {
  Onset out{state, FailureEvent::none};
  transition(before.centre, before.radius, derive(m), out.state, out.event);
  return out;
}

void check_stress(const Stress2& s) {
  const std::string bound = "must be finite with magnitude <= 1e100";
  require(finite_bounded(s.sx), "sx", bound);
  require(finite_bounded(s.sy), "sy", bound);
  require(finite_bounded(s.txy), "txy", bound);
}

DropResult stress_drop_unchecked(const Stress2& s, const Strength& m, FailureState state) {
  const Derived d = derive(m);
  const Mohr mc = mohr_of(s);
  DropResult out{s, state, FailureEvent::none, 1.0, mc.radius, mc.radius, false};
  transition(mc.centre, mc.radius, d, out.state, out.event);

  const double target = radius(out.state, mc.centre, d);
  if (target < 0.0) {
    // Step 5: mean in-plane tension beyond Rt1, no mean-preserving state exists.
    out.stress = Stress2{d.rt1, d.rt1, 0.0};
    out.k = 0.0;
    out.r1 = 0.0;
    out.capped = true;
  } else if (mc.radius > target) {
    // Steps 3 and 4: scale the deviator by k (Eqs. 7-9). r0 > target >= 0, so r0 > 0 here.
    const double k = std::clamp(target / mc.radius, 0.0, 1.0);
    const double mean = 0.5 * (s.sx + s.sy);
    const double half_diff = 0.5 * (s.sx - s.sy);
    out.stress = Stress2{mean + k * half_diff, mean - k * half_diff, k * s.txy};
    out.k = k;
    out.r1 = target;
  }
  return out;
}

DropResult stress_drop(const Stress2& s, const Strength& m, FailureState state) {
  check_stress(s);
  require(static_cast<unsigned>(state) <= static_cast<unsigned>(FailureState::shear), "state",
          "invalid failure state");
  return stress_drop_unchecked(s, m, state);
}

}  // namespace rocksph
