// The ensemble document: from real results (same inputs, same bytes) and from synthetic schemes
// whose trends have known verdicts.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "solver/run.hpp"
#include "verification/ensemble/ensemble_document.hpp"
#include "verification/documents/result_io.hpp"

#include "ensemble_fixture.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;

// The ensemble of ensemble_fixture.hpp.
class EnsembleDocument : public SmallEnsembleOnDisk {};

TEST_F(EnsembleDocument, EnsembleDocumentFromTheResults) {
  std::vector<RunMetrics> per_run;
  for (std::size_t i = 0; i < plan_.runs.size(); ++i) per_run.push_back(run_metrics(read_result(file(i))));
  const auto doc = ensemble_json(plan_, per_run);
  EXPECT_EQ(doc["schema"], ensemble_schema);
  EXPECT_EQ(doc["per_scheme"]["scheme1"]["metrics"]["peak_stress_MPa"]["values"].size(), 2u);
  EXPECT_EQ(doc["per_scheme"]["scheme4"]["curve"]["strain"].size(), per_run[0].strain.size());
  ASSERT_EQ(doc["trends"].size(), ensemble_trends().size());
  EXPECT_EQ(doc["trends"][0]["comparisons"].size(), 1u);  // scheme1 -> scheme4
  EXPECT_EQ(doc["trends"][5]["name"], "ae_rate_max_after_peak");
  EXPECT_EQ(doc["trends"][5]["comparisons"].size(), 2u);  // per scheme
  // Same inputs, same bytes.
  EXPECT_EQ(ensemble_json_text(doc), ensemble_json_text(ensemble_json(plan_, per_run)));
  // Curves on different grids cannot be averaged pointwise.
  per_run[1].strain.pop_back();
  EXPECT_THROW(ensemble_json(plan_, per_run), std::runtime_error);
}

// Each scheme's AE catalogue is its seeds' clustered events, pooled: the count adds up, N(>= M) falls
// with M from the whole catalogue at the lowest bin, and the b-value is that of the pooled events.
TEST_F(EnsembleDocument, TheCatalogueIsPooledOverTheSeeds) {
  std::vector<RunMetrics> per_run;
  for (std::size_t i = 0; i < plan_.runs.size(); ++i) {
    per_run.push_back(run_metrics(read_result(file(i))));
    // The fixture's 10 steps fail nothing: a catalogue per run, one without a magnitude among them.
    const double d = 0.1 * static_cast<double>(i);
    per_run.back().catalogue = {{-4.0 - d, 0.9, true}, {-3.5, 0.95, true}, {-3.0 + d, 0.5, false}, {std::nan(""), 0.2, true}};
  }
  const auto doc = ensemble_json(plan_, per_run);
  const std::size_t nseeds = plan_.seeds.size();
  for (std::size_t s = 0; s < plan_.schemes.size(); ++s) {
    const auto& c = doc["per_scheme"][plan_.schemes[s].label]["ae_catalogue"];
    std::vector<CatalogueEntry> pooled;
    std::size_t with_magnitude = 0;
    for (std::size_t k = 0; k < nseeds; ++k)
      for (const CatalogueEntry& e : per_run[s * nseeds + k].catalogue) pooled.push_back(e), with_magnitude += std::isfinite(e.magnitude);
    ASSERT_GT(pooled.size(), 0u);
    EXPECT_EQ(c["events"].get<std::size_t>(), pooled.size());
    const auto& n = c["gutenberg_richter"]["at_least"];
    EXPECT_EQ(n[0].get<double>(), static_cast<double>(with_magnitude));
    for (std::size_t i = 1; i < n.size(); ++i) EXPECT_LE(n[i].get<double>(), n[i - 1].get<double>());
    EXPECT_EQ(c["b_value"]["whole"]["events"].get<int>(), b_values(pooled).whole.events);
  }
}

TEST(Ensemble, TrendsAcrossSyntheticSchemes) {
  RunParams base;
  EnsemblePlan p = plan_ensemble(base, parse_scheme_list("1,2,3"), {1, 2, 3});
  const auto& ms = metric_table();
  auto index = [](const char* n) { return metric_index(n); };
  std::vector<RunMetrics> per_run(p.runs.size());
  for (std::size_t i = 0; i < p.runs.size(); ++i) {
    const double s = static_cast<double>(p.runs[i].scheme_index), seed = static_cast<double>(p.runs[i].seed);
    per_run[i].values.assign(ms.size(), 0.0);
    per_run[i].values[index("peak_stress_MPa")] = 40 + 5 * s + seed;        // rises in every seed: robust
    per_run[i].values[index("ae_before_peak")] = 300 - 10 * s + 40 * (seed == 2 ? s : -s);  // noisy
    per_run[i].values[index("ae_total")] = 1000 + 10 * s;                    // rises: not reproduced
    per_run[i].strain = {0, 1, 2};
    per_run[i].stress_MPa = {0, s, seed};
    per_run[i].fingerprint = "0000000000000000";
  }
  const auto doc = ensemble_json(p, per_run);
  const auto& t = doc["trends"];
  EXPECT_EQ(t[0]["verdict"], "robust");
  EXPECT_EQ(t[0]["comparisons"][0]["holds"], 3);
  EXPECT_EQ(t[0]["first_to_last"]["from"], "scheme1");
  EXPECT_EQ(t[0]["first_to_last"]["to"], "scheme3");
  EXPECT_EQ(t[2]["name"], "ae_before_peak_falls");
  EXPECT_EQ(t[2]["verdict"], "on average only");
  EXPECT_EQ(t[3]["verdict"], "not reproduced");
  const auto& curve = doc["per_scheme"]["scheme2"]["curve"];
  EXPECT_EQ(curve["stress_MPa_mean"][2], 2.0);  // seeds 1, 2, 3
  EXPECT_EQ(curve["stress_MPa_min"][2], 1.0);
  EXPECT_EQ(curve["stress_MPa_max"][2], 3.0);
  EXPECT_EQ(curve["stress_MPa_sd"][2], 1.0);
}
}  // namespace
}  // namespace rocksph
