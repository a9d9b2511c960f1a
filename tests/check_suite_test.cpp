// What `rocksph verify` runs (verification/checks/check_suite.hpp): the analytic checks always, the
// elastic ones only without results and without --analytic-only, and with results each run's sanity
// checks under its shape's label plus the paper's trends.
#include "verification/checks/check_suite.hpp"

#include <gtest/gtest.h>

#include <string>

#include "solver/run.hpp"
#include "verification/checks/analytic_checks.hpp"
#include "verification/checks/paper.hpp"
#include "verification/documents/result_io.hpp"
#include "small_specimen.hpp"

namespace rocksph {
namespace {

std::size_t checks_named(const std::vector<Check>& checks, const std::string& prefix) {
  std::size_t n = 0;
  for (const Check& c : checks) n += c.name.rfind(prefix, 0) == 0;
  return n;
}

TEST(CheckSuite, AnalyticOnlyIsTheAnalyticChecks) {
  const std::vector<Check> analytic = analytic_checks();
  const std::vector<Check> suite = verification_suite({}, true, 1);
  ASSERT_EQ(suite.size(), analytic.size());
  for (std::size_t k = 0; k < suite.size(); ++k) EXPECT_EQ(suite[k].name, analytic[k].name);
}

TEST(CheckSuite, WithResultsEachRunsSanityAndThePapersTrendsAndNoElasticRun) {
  std::vector<nlohmann::json> results;
  for (int scheme = 1; scheme <= 4; ++scheme)
    results.push_back(result_to_json(run_specimen(scheme_params(scheme, small_specimen(1)), 1), nlohmann::json::object()));
  const std::vector<Check> suite = verification_suite(results, false, 1);
  EXPECT_EQ(checks_named(suite, "elastic"), 0u);
  EXPECT_EQ(suite.size(), analytic_checks().size() + checks_named(suite, "m2.5") + checks_named(suite, "m3") + checks_named(suite, "m4") +
                              checks_named(suite, "m5") + checks_named(suite, "trend."));
  for (const char* label : {"m2.5", "m3", "m4", "m5"}) EXPECT_GT(checks_named(suite, label), 0u) << label;
  EXPECT_GT(checks_named(suite, "trend."), 0u);
}

}  // namespace
}  // namespace rocksph
