#include "verification/checks/check_suite.hpp"

#include <cstdio>

#include "verification/checks/analytic_checks.hpp"
#include "verification/checks/elastic_checks.hpp"
#include "verification/checks/trends.hpp"

namespace rocksph {

std::vector<Check> verification_suite(const std::vector<nlohmann::json>& results, bool analytic_only, int threads) {
  std::vector<Check> checks = analytic_checks();
  if (!analytic_only && results.empty()) {
    std::vector<Check> elastic = elastic_checks(threads);
    checks.insert(checks.end(), elastic.begin(), elastic.end());
  }
  if (!results.empty()) {
    for (const auto& r : results) {
      const double m = r.at("parameters").at("heterogeneity").at("weibull_m").get<double>();
      char label[32];
      std::snprintf(label, sizeof label, "m%g", m);
      auto sanity = run_sanity_checks(r, label);
      checks.insert(checks.end(), sanity.begin(), sanity.end());
    }
    auto trends = trend_checks(results);
    checks.insert(checks.end(), trends.begin(), trends.end());
  }
  return checks;
}

}  // namespace rocksph
