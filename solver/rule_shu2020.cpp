// The paper's rule through the family's interface. The map itself stays in stress_drop.cpp, so
// that a default run calls exactly what it called before the family existed (the goldens are the
// same bits).
#include "solver/rule_shu2020.hpp"

#include <cmath>

namespace rocksph {
namespace {

class Shu2020 final : public FailureRule {
 public:
  DropResult drop(const Stress2& s, const Strength& m, FailureState state) const override {
    return stress_drop_unchecked(s, m, state);
  }
  double yield_radius(FailureState state, double centre, const Strength& m) const override {
    return rocksph::yield_radius(state, centre, m);
  }
  // Eqs. 7-9 hold the mean stress (σx + σy)/2; only the edge cap (SPEC.md §5.5) moves it.
  bool keeps_invariant(const Stress2& before, const DropResult& after, double tolerance) const override {
    return after.capped || std::abs(mohr_of(after.stress).centre - mohr_of(before).centre) <= tolerance;
  }
};

constexpr std::string_view kReads[] = {"material.phi0_deg", "material.phi1_deg", "material.k1", "material.k2"};

}  // namespace

FailureRuleInfo shu2020_rule() {
  return {"shu2020",
          "the paper's drop: the mean stress held, the Mohr radius scaled onto the residual surface "
          "(friction phi1 through the same apex, tension cut-off Rt1)",
          "the mean stress (sx + sy)/2 is unchanged, except at the edge cap",
          "SHU et al., Rock and Soil Mechanics 41(10), 2020, Section 3, Eqs. 5-11 (SPEC.md §5)",
          kReads,
          [](const RunParams&) -> std::unique_ptr<const FailureRule> { return std::make_unique<Shu2020>(); }};
}

}  // namespace rocksph
