#pragma once
// The failure-rule registry (solver/failure_rule.hpp) as Markdown: what `rocksph rules` prints and
// docs/failure-rules.md holds between its markers (tests/rule_reference_test.cpp).
#include <string>

namespace rocksph {

// Per rule, in registry order: a "### name" heading (the first marked as the default), its meaning,
// invariant and source, and a table of the parameters it reads (field, default, unit, range,
// description) taken from the parameter table. Each line ends in '\n'.
std::string rule_reference_markdown();

}  // namespace rocksph
