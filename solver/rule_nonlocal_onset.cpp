#include "solver/rule_nonlocal_onset.hpp"

#include <cmath>

#include "solver/parameter_table.hpp"

namespace rocksph {
namespace {

class NonlocalOnset final : public FailureRule {
 public:
  // Called with one stress only, the average is that stress: the paper's map.
  DropResult drop(const Stress2& s, const Strength& m, FailureState state) const override {
    return stress_drop_unchecked(s, m, state);
  }
  // An intact particle fails when its average `onset` meets the paper's criteria (Eqs. 5, 10); its
  // own stress is then mapped onto its new state's surface, as the paper's drop does, and the event
  // is the onset's (tensile or shear, as the paper reports a tensile failure that also reaches the
  // initial line). Until then its stress is untouched, even beyond its own surface. A failed
  // particle's stress is mapped locally (the residual surface, the mode change, the cap).
  DropResult drop_nonlocal(const Stress2& s, const Stress2& onset, const Strength& m,
                           FailureState state) const override {
    if (state != FailureState::intact) return stress_drop_unchecked(s, m, state);
    const Onset o = failure_onset(mohr_of(onset), m, state);
    if (o.state == FailureState::intact) {
      const double r0 = mohr_of(s).radius;
      return DropResult{s, state, FailureEvent::none, 1.0, r0, r0, false};
    }
    DropResult r = stress_drop_unchecked(s, m, o.state);
    r.event = o.event;
    return r;
  }
  double yield_radius(FailureState state, double centre, const Strength& m) const override {
    return rocksph::yield_radius(state, centre, m);
  }
  // The paper's invariant: the drop is the paper's, from the state the onset gave.
  bool keeps_invariant(const Stress2& before, const DropResult& after, double tolerance) const override {
    return after.capped || std::abs(mohr_of(after.stress).centre - mohr_of(before).centre) <= tolerance;
  }
};

constexpr std::string_view kReads[] = {"material.phi0_deg", "material.phi1_deg", "material.k1", "material.k2",
                                       "material.onset_length"};

double onset_length(const RunParams& p) {
  check_range(*find_parameter("material.onset_length"), p);
  return p.material.onset_length;
}

}  // namespace

FailureRuleInfo nonlocal_onset_rule() {
  return {"nonlocal_onset",
          "the paper's drop with a nonlocal onset: an intact particle fails when its effective stress (C : strain) "
          "averaged over onset_length meets the paper's criteria; the drop and the failed states are the paper's, local",
          "the mean stress (sx + sy)/2 is unchanged, except at the edge cap",
          "Pijaudier-Cabot & Bazant 1987, J. Eng. Mech. 113:1512-1533; Bazant & Jirasek 2002, J. Eng. Mech. "
          "128:1119-1149 (docs/failure-rules.md)",
          kReads,
          [](const RunParams&) -> std::unique_ptr<const FailureRule> { return std::make_unique<NonlocalOnset>(); },
          true,
          onset_length};
}

}  // namespace rocksph
