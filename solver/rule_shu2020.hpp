#pragma once
// The paper's rule (SHU et al. 2020, Section 3; SPEC.md §5): the brittle drop under invariant
// spherical stress, solver/stress_drop.cpp as it is, seen through the failure-rule interface.
#include "solver/failure_rule.hpp"

namespace rocksph {

FailureRuleInfo shu2020_rule();

}  // namespace rocksph
