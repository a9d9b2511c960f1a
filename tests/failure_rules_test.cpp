// The registry of failure rules (solver/failure_rules.cpp): its contract with the parameter table,
// the solver and the commands. Each rule's properties: failure_rule_suite_test.cpp.
#include "solver/failure_rule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "solver/parameter_table.hpp"

namespace rocksph {
namespace {

// The registry's contract with the rest of the code.
TEST(FailureRules, ThePapersRuleIsFirstAndTheDefault) {
  EXPECT_EQ(failure_rules().front().name, "shu2020");
  EXPECT_EQ(&failure_rule_info(RunParams{}.material.rule), &failure_rules().front());
  // The default is not written: a result of the paper's rule is the same document as before.
  const Parameter* e = find_parameter("material.rule");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->written, Written::unless_default);
  EXPECT_EQ(e->names.size(), failure_rules().size());
}

TEST(FailureRules, NamesAreUniqueAndEveryReadIsATableNumber) {
  for (std::size_t i = 0; i < failure_rules().size(); ++i) {
    const FailureRuleInfo& r = failure_rules()[i];
    EXPECT_EQ(parse_failure_rule(r.name), static_cast<FailureRuleIndex>(i)) << r.name;
    EXPECT_FALSE(r.meaning.empty() || r.invariant.empty() || r.source.empty()) << r.name;
    for (std::string_view field : r.reads) {
      const Parameter* e = find_parameter(field);
      ASSERT_NE(e, nullptr) << r.name << " reads " << field;
      EXPECT_EQ(e->kind(), ParamKind::number) << field;
    }
  }
}

TEST(FailureRules, AnUnknownNameIsRefusedNamingTheRules) {
  try {
    parse_failure_rule("mohr");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "rule");
    EXPECT_NE(e.reason.find("shu2020, hold_sigma3, cohesionless"), std::string::npos) << e.reason;
  }
  EXPECT_THROW(failure_rule_info(static_cast<FailureRuleIndex>(failure_rules().size())), std::out_of_range);
}

TEST(FailureRules, ParticleStrengthReadsTheMaterialsAnglesInDegrees) {
  Material m;
  m.phi0_deg = 40;
  m.phi1_deg = 10;
  const Strength s = particle_strength(m, 12e6);
  EXPECT_DOUBLE_EQ(s.cohesion(), 12e6);
  EXPECT_DOUBLE_EQ(s.sin_phi0(), std::sin(40 * std::numbers::pi / 180));
  EXPECT_DOUBLE_EQ(s.sin_phi1(), std::sin(10 * std::numbers::pi / 180));
  EXPECT_EQ(s.k1(), m.k1);
  EXPECT_EQ(s.k2(), m.k2);
  m.phi1_deg = 50;  // beyond phi0: the Strength refuses it, naming the field
  EXPECT_THROW(particle_strength(m, 12e6), InputError);
}

}  // namespace
}  // namespace rocksph
