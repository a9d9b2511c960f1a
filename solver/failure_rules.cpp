// The registry of failure rules: one line per rule. The first is the paper's, the default of
// material.rule (a run that names no rule reads and writes no rule key: the goldens stay the same).
#include "solver/failure_rule.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "solver/angles.hpp"
#include "solver/rule_cohesionless.hpp"
#include "solver/rule_crack_band.hpp"
#include "solver/rule_hold_sigma3.hpp"
#include "solver/rule_nonlocal_onset.hpp"
#include "solver/rule_shu2020.hpp"

namespace rocksph {

std::span<const FailureRuleInfo> failure_rules() {
  static const FailureRuleInfo rules[] = {
      shu2020_rule(),
      hold_sigma3_rule(),
      cohesionless_rule(),
      crack_band_rule(),
      nonlocal_onset_rule(),
  };
  return rules;
}

std::span<const std::string_view> failure_rule_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> out;
    for (const FailureRuleInfo& r : failure_rules()) out.push_back(r.name);
    return out;
  }();
  return names;
}

const FailureRuleInfo* find_failure_rule(std::string_view name) {
  for (const FailureRuleInfo& r : failure_rules())
    if (r.name == name) return &r;
  return nullptr;
}

const FailureRuleInfo& failure_rule_info(FailureRuleIndex index) {
  const auto i = static_cast<std::size_t>(index);
  if (static_cast<int>(index) < 0 || i >= failure_rules().size())
    throw std::out_of_range("no failure rule " + std::to_string(static_cast<int>(index)));
  return failure_rules()[i];
}

FailureRuleIndex parse_failure_rule(std::string_view name) {
  const auto rules = failure_rules();
  for (std::size_t i = 0; i < rules.size(); ++i)
    if (rules[i].name == name) return static_cast<FailureRuleIndex>(i);
  const std::string shown(name.substr(0, 40));
  throw InputError("rule", "unknown failure rule '" + shown + (name.size() > 40 ? "...'" : "'") + " (" + failure_rule_list() + ")");
}

std::string failure_rule_list() {
  std::string out;
  for (const FailureRuleInfo& r : failure_rules()) out += (out.empty() ? "" : ", ") + std::string(r.name);
  return out;
}

std::unique_ptr<const FailureRule> make_failure_rule(const RunParams& p) {
  return failure_rule_info(p.material.rule).make(p);
}

Strength particle_strength(const Material& m, double cohesion) {
  return Strength(cohesion, radians(m.phi0_deg), radians(m.phi1_deg), m.k1, m.k2);
}

}  // namespace rocksph
