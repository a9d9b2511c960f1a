// The metric table: every entry computes a finite value of a real run, names are unique and found by
// name; and a new metric is one table entry: with an entry added (ExtraMetricForTesting), the run's
// values, the golden ensemble, the margins and the gate carry it with no other edit, and a golden
// blessed before it existed is read, lacks it, and a margin on it is refused in one line.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "solver/run.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/ensemble/ensemble_document.hpp"
#include "verification/ensemble/golden_ensemble.hpp"
#include "verification/ensemble/metrics.hpp"
#include "verification/gate/gate.hpp"
#include "refused_field.hpp"
#include "small_specimen.hpp"

namespace rocksph {
namespace {

using json = nlohmann::json;

RunParams small_metrics(std::uint64_t seed) { return small_specimen(seed); }

const json& result_of_seed(std::uint64_t seed) {
  static std::map<std::uint64_t, json> cache;
  auto it = cache.find(seed);
  if (it == cache.end()) it = cache.emplace(seed, result_to_json(run_specimen(small_metrics(seed), 1), json::object())).first;
  return it->second;
}

// sigma_a at the end over the peak: the kind of metric a contributor adds.
double residual_ratio(const RunView& r) {
  const auto& stress = r.result.at("curve").at("stress_MPa");
  return stress.back().get<double>() / r.summary("peak_stress_MPa");
}
const Metric kResidualRatio{"residual_ratio", "sigma_a at the end / sigma_c", "", "%.3f", 1, &residual_ratio};

TEST(MetricTable, EveryEntryIsNamedOnceAndFiniteOnARun) {
  std::set<std::string> names;
  const std::vector<double> values = metric_values(result_of_seed(1));
  ASSERT_EQ(values.size(), metric_table().size());
  for (std::size_t k = 0; k < metric_table().size(); ++k) {
    const Metric& m = metric_table()[k];
    EXPECT_TRUE(names.insert(m.name).second) << m.name;
    EXPECT_FALSE(std::string(m.meaning).empty()) << m.name;
    EXPECT_EQ(std::string(m.format).front(), '%') << m.name;
    EXPECT_GT(m.display_scale, 0) << m.name;
    EXPECT_TRUE(std::isfinite(values[k])) << m.name;
    EXPECT_EQ(metric_index(m.name), k);
    EXPECT_EQ(find_metric(m.name), &m);
  }
  EXPECT_EQ(find_metric("peak_stress"), nullptr);
  EXPECT_THROW(metric_index("peak_stress"), std::logic_error);
}

TEST(MetricTable, SummaryMetricsAreTheSummarysNumbersAndDerivedOnesFollowThem) {
  const json& r = result_of_seed(2);
  const std::vector<double> v = metric_values(r);
  const json& s = r.at("summary");
  EXPECT_EQ(v[metric_index("peak_stress_MPa")], s.at("peak_stress_MPa").get<double>());
  EXPECT_EQ(v[metric_index("ae_total")], s.at("ae_total").get<double>());
  const double particles = static_cast<double>(r.at("cohesion_MPa").size());
  EXPECT_DOUBLE_EQ(v[metric_index("ae_percent")], 100 * s.at("ae_total").get<double>() / particles);
  EXPECT_DOUBLE_EQ(v[metric_index("rate_max_after_peak_strain")],
                   s.at("ae_rate_max_strain").get<double>() - s.at("peak_strain").get<double>());
}

GoldenEnsemble golden_of_seeds(const std::vector<std::uint64_t>& seeds) {
  GoldenEnsemble g;
  g.base = small_metrics(0);
  g.schemes = {4};
  g.seeds = seeds;
  g.reason = "test";
  g.members.emplace_back();
  for (auto s : seeds) g.members[0].push_back(member_of_result(result_of_seed(s)));
  return g;
}

json margins_on(const std::string& metric) {
  return {{"schema", gate_settings_schema},
          {"alpha", 0.05},
          {"elastic", {{"tolerance", 1e-4}, {"why", "test"}}},
          {"margins", json::array({{{"metric", "peak_stress_MPa"}, {"kind", "relative"}, {"value", 0.02}, {"why", "test"}},
                                   {{"metric", metric}, {"kind", "absolute"}, {"value", 0.05}, {"why", "test"}}})}};
}

TEST(MetricTable, ANewMetricIsOneTableEntry) {
  const json old_golden = json::parse(golden_ensemble_json(golden_of_seeds({1, 2, 3})).dump());
  EXPECT_THROW(gate_settings_from_json(margins_on("residual_ratio")), InputError);  // not in the table yet

  const ExtraMetricForTesting added(kResidualRatio);
  const std::size_t k = metric_index("residual_ratio");
  // The run's values.
  const json& r = result_of_seed(1);
  EXPECT_DOUBLE_EQ(run_metrics(r).values.at(k), residual_ratio(run_view(r)));
  // The golden ensemble writes it and reads it back.
  const GoldenEnsemble fresh = golden_of_seeds({1, 2, 3});
  const GoldenEnsemble back = golden_ensemble_from_json(json::parse(golden_ensemble_json(fresh).dump()));
  ASSERT_TRUE(golden_has_metric(back, k));
  EXPECT_EQ(back.members[0][2].metrics.at(k), fresh.members[0][2].metrics.at(k));
  // The margins name it and the gate judges it: a cell of its own, the golden against itself.
  const GateSettings settings = gate_settings_from_json(margins_on("residual_ratio"));
  EXPECT_NO_THROW(check_margins_against_golden(settings, back));
  SchemeSample sample;
  sample.scheme = 4;
  for (const auto& m : back.members[0]) sample.reference.push_back(&m), sample.candidate.push_back(&m);
  for (std::size_t i = 0; i < metric_table().size(); ++i) sample.scale.push_back(golden_mean(back, 0, i));
  const GateLook look = judge_gate({sample}, settings, 0.05);
  ASSERT_EQ(look.cells.size(), 2u);
  EXPECT_EQ(look.cells[1].metric, "residual_ratio");
  EXPECT_EQ(look.overall, CellVerdict::identical);

  // A golden blessed before the entry: read, without the metric, and a margin on it refused by name.
  const GoldenEnsemble before = golden_ensemble_from_json(old_golden);
  EXPECT_FALSE(golden_has_metric(before, k));
  EXPECT_TRUE(std::isnan(before.members[0][0].metrics.at(k)));
  try {
    check_margins_against_golden(settings, before);
    FAIL() << "a margin on a metric the golden lacks was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "margins[1].metric");
    EXPECT_NE(std::string(e.what()).find("bless"), std::string::npos) << e.what();
  }
  // Rewritten, it still lists only what it holds.
  EXPECT_EQ(golden_ensemble_json(before)["metrics"].size(), metric_table().size() - 1);
}

TEST(MetricTable, AGoldenListingAnUnknownOrRepeatedMetricIsRefusedByField) {
  json g = json::parse(golden_ensemble_json(golden_of_seeds({1, 2})).dump());
  auto field_of = [](const json& doc) { return refused_field([&] { golden_ensemble_from_json(doc); }); };
  json unknown = g;
  unknown["metrics"][3] = "ae_totl";
  EXPECT_EQ(field_of(unknown), "golden.metrics[3]");
  json twice = g;
  twice["metrics"].push_back("peak_strain");
  EXPECT_EQ(field_of(twice), "golden.metrics[" + std::to_string(metric_table().size()) + "]");
  json none = g;
  none.erase("metrics");
  EXPECT_EQ(field_of(none), "golden.metrics");
}

}  // namespace
}  // namespace rocksph
