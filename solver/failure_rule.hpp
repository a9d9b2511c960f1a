#pragma once
// Failure rules as a family (docs/failure-rules.md): what happens to a particle's stress when it
// fails. A rule is a pure map of (stress, the particle's strength, its failure state) to (stress,
// state, AE event, the drop's figures), with no I/O and no state of its own. The paper's rule
// (solver/stress_drop.hpp, SPEC.md §5) is the registry's first entry and the default of
// material.rule; tests/failure_rule_suite.cpp holds every registered rule to one property suite.
//
// Adding a rule: its own rule_NAME.{hpp,cpp} and one line in failure_rules.cpp; nothing else.
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "solver/params.hpp"
#include "solver/stress_drop.hpp"

namespace rocksph {

class FailureRule {
 public:
  virtual ~FailureRule() = default;

  // The map on valid input: the stress passed check_stress, the state is a FailureState, the
  // strength is valid by construction. Pure (the same input gives the same bits); never returns NaN
  // or infinity.
  virtual DropResult drop(const Stress2& s, const Strength& m, FailureState state) const = 0;

  // The map of a rule with a nonlocal onset (FailureRuleInfo::onset_length): `onset` is the stress
  // its onset criterion reads (the solver's average over the rule's length), `s` the particle's own
  // stress, which the drop maps. A local rule ignores `onset`.
  virtual DropResult drop_nonlocal(const Stress2& s, const Stress2& /*onset*/, const Strength& m,
                                   FailureState state) const {
    return drop(s, m, state);
  }

  // R(C) of a state, C the compression-positive centre: a stress of that state with Mohr radius
  // r <= R(C) is admissible, and the rule leaves it untouched. Negative where no stress of that
  // centre is admissible.
  virtual double yield_radius(FailureState state, double centre, const Strength& m) const = 0;

  // The rule's own invariant (FailureRuleInfo::invariant says it in words): whether `after`, the
  // map of `before`, keeps it, to `tolerance` in stress. The property suite checks it on every case.
  virtual bool keeps_invariant(const Stress2& before, const DropResult& after, double tolerance) const = 0;
};

struct FailureRuleInfo {
  std::string_view name;       // the value of material.rule
  std::string_view meaning;    // one line: what the drop holds and where it lands
  std::string_view invariant;  // one line: what keeps_invariant checks
  std::string_view source;     // where the rule comes from
  // The parameter-table fields the rule reads ("material.phi0_deg"): rocksph rules lists them and
  // rocksph drop offers them as options, from the table's own entries.
  std::span<const std::string_view> reads;
  std::unique_ptr<const FailureRule> (*make)(const RunParams&);
  // Whether a drop keeps the principal directions (checked by the property suite where true).
  bool keeps_principal_axes = true;
  // A rule with a nonlocal onset: the radius (m) of the average its onset reads, from the
  // parameters (InputError naming a bad one); the solver then calls drop_nonlocal. nullptr: local.
  double (*onset_length)(const RunParams&) = nullptr;
};

// Every rule, in registry order; the first is the paper's (the default of material.rule).
std::span<const FailureRuleInfo> failure_rules();
std::span<const std::string_view> failure_rule_names();  // the same order: material.rule's names
const FailureRuleInfo* find_failure_rule(std::string_view name);
const FailureRuleInfo& failure_rule_info(FailureRuleIndex index);  // std::out_of_range beyond the registry
// The index of a rule's name; InputError("rule", ...) naming the rules for any other text.
FailureRuleIndex parse_failure_rule(std::string_view name);
std::string failure_rule_list();  // "shu2020, hold_sigma3, cohesionless"

// The rule material.rule names, built for these parameters.
std::unique_ptr<const FailureRule> make_failure_rule(const RunParams& p);

// The stress of tension-positive mean (sx + sy)/2 = `mean` whose deviator is that of s scaled by k
// (Eqs. 7-9 with the mean given). The drops of the family that keep the principal axes build their
// stress with it.
inline Stress2 scaled_deviator(const Stress2& s, double mean, double k) {
  const double half_diff = 0.5 * (s.sx - s.sy);
  return Stress2{mean + k * half_diff, mean - k * half_diff, k * s.txy};
}

// The strength of one particle of cohesion c (Pa) from the material's angles (degrees) and ratios:
// the solver and rocksph drop build it the same way.
Strength particle_strength(const Material& m, double cohesion);

}  // namespace rocksph
