// Every registered failure rule against every property of the suite (failure_rule_suite.hpp): the
// test names are FailureRuleSuite/Each.Property/<rule>_<property>. A new rule in the registry is
// tested here with no new test.
#include "failure_rule_suite.hpp"

#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include "solver/failure_rule.hpp"

namespace rocksph::rule_suite {
namespace {

class Each : public ::testing::TestWithParam<std::tuple<std::size_t, std::size_t>> {};

TEST_P(Each, Property) {
  const auto [rule, property] = GetParam();
  const FailureRuleInfo& info = failure_rules()[rule];
  const RuleProperty& p = rule_properties()[property];
  EXPECT_TRUE(property_holds(p, info)) << info.name << " fails '" << p.name << "': " << p.says;
}

std::string case_name(const ::testing::TestParamInfo<Each::ParamType>& i) {
  return std::string(failure_rules()[std::get<0>(i.param)].name) + "_" +
         std::string(rule_properties()[std::get<1>(i.param)].name);
}

INSTANTIATE_TEST_SUITE_P(FailureRuleSuite, Each,
                         ::testing::Combine(::testing::Range<std::size_t>(0, failure_rules().size()),
                                            ::testing::Range<std::size_t>(0, rule_properties().size())),
                         case_name);

}  // namespace
}  // namespace rocksph::rule_suite
