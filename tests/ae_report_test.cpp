// The report's verdicts on the b-value (verification/report/ae_report.hpp): a change counts only
// beyond twice the combined Shi-Bolt error, and too few events give "cannot be told", never a verdict.
#include "verification/report/ae_report.hpp"

#include <gtest/gtest.h>

#include "solver/errors.hpp"

namespace rocksph {
namespace {

using json = nlohmann::json;

json b(double value, double sigma) { return {{"b", value}, {"sigma", sigma}, {"events", 150}}; }
json none() { return {{"b", nullptr}, {"sigma", nullptr}, {"events", 40}}; }

json stages(json s0, json s1, json s2, json post) {
  s0["stage"] = "pre-peak σ_a/σ_c < 0.5";
  s1["stage"] = "pre-peak σ_a/σ_c in [0.5, 0.8)";
  s2["stage"] = "pre-peak σ_a/σ_c in [0.8, 1]";
  post["stage"] = "post-peak";
  return {{"stages", {s0, s1, s2, post}}, {"pre_peak", b(1.2, 0.05)}};
}

TEST(AeReport, TheBValueFallsTowardsThePeakOnlyBeyondTwoSigma) {
  EXPECT_EQ(b_trend_before_peak(stages(b(1.5, 0.1), none(), b(0.9, 0.1), b(0.8, 0.1))).rfind("falls towards", 0), 0u);
  // 0.25 apart with a combined sigma of 0.141: 1.77 sigma, not resolved.
  EXPECT_EQ(b_trend_before_peak(stages(b(1.15, 0.1), none(), b(0.9, 0.1), b(0.8, 0.1))).rfind("no resolvable", 0), 0u);
  EXPECT_EQ(b_trend_before_peak(stages(b(0.7, 0.05), b(1.0, 0.05), none(), none())).rfind("rises towards", 0), 0u);
}

TEST(AeReport, OneEstimatedStageCannotTellATrend) {
  const std::string v = b_trend_before_peak(stages(none(), none(), b(0.9, 0.1), b(0.8, 0.1)));
  EXPECT_EQ(v.rfind("cannot be told", 0), 0u) << v;
}

TEST(AeReport, ThroughThePeakComparesTheEventsBeforeAndAfterIt) {
  EXPECT_EQ(b_change_through_peak(stages(none(), none(), none(), b(0.8, 0.05))), "falls through the peak (1.20 → 0.80)");
  json doc = stages(none(), none(), none(), b(0.8, 0.05));
  doc["pre_peak"] = none();
  EXPECT_EQ(b_change_through_peak(doc).rfind("cannot be told", 0), 0u);
}

TEST(AeReport, AnEnsembleWithoutACatalogueIsRefusedInOneLine) {
  const json e = {{"schemes", {{{"label", "scheme1"}, {"scheme", 1}, {"weibull_m", 2.5}}}},
                  {"per_scheme", {{"scheme1", {{"metrics", json::object()}}}}}};
  try {
    ae_catalogue_section(e, {}, "/nonexistent");
    FAIL() << "accepted";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("no ae_catalogue in per_scheme.scheme1"), std::string::npos) << err.what();
  }
}

}  // namespace
}  // namespace rocksph
