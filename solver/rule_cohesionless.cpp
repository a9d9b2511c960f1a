#include "solver/rule_cohesionless.hpp"

#include <algorithm>
#include <cmath>

namespace rocksph {
namespace {

class Cohesionless final : public FailureRule {
 public:
  DropResult drop(const Stress2& s, const Strength& m, FailureState state) const override {
    const Mohr before = mohr_of(s);
    const Onset onset = failure_onset(before, m, state);
    DropResult out{s, onset.state, onset.event, 1.0, before.radius, before.radius, false};
    const double target = yield_radius(onset.state, before.centre, m);
    if (target < 0.0) {
      out.stress = Stress2{0.0, 0.0, 0.0};
      out.k = 0.0;
      out.r1 = 0.0;
      out.capped = true;
    } else if (before.radius > target) {  // r0 > target >= 0
      const double k = std::clamp(target / before.radius, 0.0, 1.0);
      out.stress = scaled_deviator(s, 0.5 * (s.sx + s.sy), k);  // the mean held
      out.k = k;
      out.r1 = target;
    }
    return out;
  }
  double yield_radius(FailureState state, double centre, const Strength& m) const override {
    switch (state) {
      case FailureState::intact: return rocksph::yield_radius(state, centre, m);
      case FailureState::tensile:
        return std::min((m.cohesion() / m.tan_phi0() + centre) * m.sin_phi0(), centre);
      case FailureState::shear: return std::min(centre * m.sin_phi1(), centre);
    }
    return 0.0;  // unreachable for a valid enum
  }
  // A failed particle carries no tension (σ3 >= 0 compression-positive), and the mean stress is
  // held except at the cap.
  bool keeps_invariant(const Stress2& before, const DropResult& after, double tolerance) const override {
    const Mohr b = mohr_of(before), a = mohr_of(after.stress);
    if (after.state != FailureState::intact && a.sigma3() < -tolerance) return false;
    return after.capped || std::abs(a.centre - b.centre) <= tolerance;
  }
};

// k2 is not read: the failed surfaces keep no tensile strength at all.
constexpr std::string_view kReads[] = {"material.phi0_deg", "material.phi1_deg", "material.k1"};

}  // namespace

FailureRuleInfo cohesionless_rule() {
  return {"cohesionless",
          "the complete brittle drop: the mean stress held, the Mohr radius scaled onto a failed surface "
          "without cohesion or tension (friction phi1 through the origin); stress-free in in-plane tension",
          "a failed particle carries no tension (sigma3 >= 0), and the mean stress is unchanged except at the edge cap",
          "Potyondy & Cundall 2004, Int. J. Rock Mech. Min. Sci. 41:1329-1364 (docs/failure-rules.md)",
          kReads,
          [](const RunParams&) -> std::unique_ptr<const FailureRule> { return std::make_unique<Cohesionless>(); }};
}

}  // namespace rocksph
