#include "verification/documents/rule_reference.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "docs_section.hpp"
#include "solver/failure_rule.hpp"

namespace rocksph {
namespace {

std::string committed_rule_reference() { return rocksph::docs_section("failure-rules.md", "<!-- rule reference: begin", "<!-- rule reference: end"); }

// docs/failure-rules.md cannot drift from the registry: regenerate it with `rocksph rules`.
TEST(RuleReference, DocsSectionIsTheGeneratedText) {
  EXPECT_EQ(committed_rule_reference(), rule_reference_markdown())
      << "docs/failure-rules.md's rule reference differs from the registry: paste the output of `rocksph rules`";
}

TEST(RuleReference, EveryRuleHasItsHeadingAndEachParameterItsRow) {
  const std::string text = rule_reference_markdown();
  for (const FailureRuleInfo& r : failure_rules()) {
    EXPECT_NE(text.find("### `" + std::string(r.name) + "`"), std::string::npos) << r.name;
    for (std::string_view field : r.reads) EXPECT_NE(text.find("| `" + std::string(field) + "` |"), std::string::npos);
  }
  EXPECT_NE(text.find("### `shu2020` (the default)"), std::string::npos);
  // The rule's parameters come from the table, with its units: no second declaration to drift.
  EXPECT_NE(text.find("| `material.phi0_deg` | 30 | degrees | (0, 90) | initial friction angle |"), std::string::npos);
}

}  // namespace
}  // namespace rocksph
