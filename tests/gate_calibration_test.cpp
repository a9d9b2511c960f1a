// The calibration on synthetic pools whose answer is known: independent null gates of exchangeable
// normal chaos give false alarms at about alpha and certify equivalence, counted over the gates; a
// shift of many chaos SDs is detected in every realisation; the chaos and field spreads come out as
// drawn.
#include <gtest/gtest.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <cmath>
#include <memory>

#include "verification/ensemble/ensemble.hpp"
#include "verification/gate/gate_calibration.hpp"

namespace rocksph {
namespace {

using json = nlohmann::json;

class SyntheticPool : public ::testing::Test {
 protected:
  // 16 fields, one scheme; peak = field + chaos (sd 0.1 MPa), AE = 700 + chaos (sd 10): the golden,
  // `gates` null gates, and two realisations of a change that adds `shift` to the peak.
  void build(double shift, std::size_t gates = 40) {
    std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> r(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
    gsl_rng_set(r.get(), 7);
    golden.schemes = {4};
    golden.members.assign(1, {});
    std::vector<double> field;
    for (std::uint64_t s = 1; s <= 16; ++s) golden.seeds.push_back(s), field.push_back(40 + gsl_ran_gaussian(r.get(), 2.0));
    auto make = [&](std::size_t i, double extra, const std::string& tag) {
      EnsembleMember m;
      m.seed = i + 1;
      m.fingerprint = tag + std::to_string(i);
      m.metrics.assign(metric_table().size(), 1.0);
      m.metrics[metric_index("peak_stress_MPa")] = field[i] + extra + gsl_ran_gaussian(r.get(), 0.1);
      m.metrics[metric_index("ae_total")] = 700 + gsl_ran_gaussian(r.get(), 10);
      return m;
    };
    auto realisation = [&](const std::string& name, std::size_t index, double extra) {
      Realisation x{name, index, 0, {{}}};
      for (std::size_t i = 0; i < 16; ++i) x.runs[0].push_back(make(i, extra, name));
      return x;
    };
    for (std::size_t i = 0; i < 16; ++i) golden.members[0].push_back(make(i, 0, "g"));
    pool.golden = &golden;
    pool.families = harmless_families();
    pool.changes = {dose_ladder()[2]};
    for (std::size_t g = 0; g < gates; ++g) pool.nulls.push_back(realisation("n" + std::to_string(g), g % 4, 0));
    pool.ladder = {realisation("c1", 0, shift), realisation("c2", 0, shift)};
    settings = gate_settings_from_json(json::parse(R"({"schema": "rocksph.gate/1", "alpha": 0.05,
      "elastic": {"tolerance": 1e-4, "why": "t"},
      "margins": [{"metric": "peak_stress_MPa", "kind": "relative", "value": 0.01, "why": "t"},
                  {"metric": "ae_total", "kind": "relative", "value": 0.05, "why": "t"}]})"));
    doc = json::parse(calibrate_gate(pool, settings, cs).dump());
  }
  GoldenEnsemble golden;
  CalibrationPool pool;
  GateSettings settings;
  CalibrationSettings cs;
  json doc;
};

TEST_F(SyntheticPool, NullGatesAreCountedOverIndependentRealisations) {
  build(2.0);
  const auto& n = doc["null"];
  EXPECT_EQ(n["independent_gates"], 40);
  EXPECT_EQ(n["per_size"]["16"]["independent_realisations"], 40);
  EXPECT_EQ(n["per_size"]["8"]["independent_realisations"], 80);  // the two halves of every gate
  EXPECT_EQ(n["per_size"]["sequential"]["independent_realisations"], 40);
  for (const char* k : {"8", "16", "sequential"}) {
    const auto& c = n["per_size"][k]["changed"];
    // At most alpha per gate: about 2 of 40 at the worst, and the exact interval over the gates.
    EXPECT_LE(c["count"].get<int>(), 4) << k;
    EXPECT_EQ(c["of"], n["per_size"][k]["independent_realisations"]);
    EXPECT_LT(c["ci95"][1].get<double>(), 0.25) << k;
  }
  // Chaos 0.1 MPa against a 0.4 MPa margin: every gate is shown inside its margins at 16 seeds, and
  // about alpha of them with a (false) detected shift, which is listed as such, not as equivalent.
  const auto& g16 = n["per_size"]["16"];
  EXPECT_EQ(g16["equivalent"]["count"].get<int>() + g16["shifted_within_margin"]["count"].get<int>(), 40);
  EXPECT_GT(g16["equivalent"]["rate"].get<double>(), 0.8);
  // The families' gates are dealt round, 10 each.
  EXPECT_EQ(n["families"][1]["gates"], 10);
  // The unadjusted p-values of a true null: about 5% below 0.05.
  EXPECT_EQ(n["p_values"]["cells"], 80);
  EXPECT_LT(n["p_values"]["share_below_0.05"].get<double>(), 0.15);
  const auto& spread = doc["chaos_vs_heterogeneity"]["per_scheme"]["scheme4"]["peak_stress_MPa"];
  EXPECT_NEAR(spread["chaos_sd"].get<double>(), 0.1, 0.015);
  EXPECT_NEAR(spread["field_sd"].get<double>(), 2.0, 0.9);
  // The golden is one more draw of the same chaos: its rank among the realisations is uniform.
  EXPECT_LT(std::abs(spread["golden_rank_z"].get<double>()), 3.0);
}

TEST_F(SyntheticPool, AShiftOfTwentyChaosSdIsDetectedInEveryRealisation) {
  build(2.0);
  const auto& p = doc["power"]["changes"][0];
  EXPECT_EQ(p["per_size"]["16"]["beyond_margin"]["count"], 2);  // 2 MPa against a 0.4 MPa margin
  EXPECT_EQ(p["per_size"]["16"]["independent_realisations"], 2);
  EXPECT_EQ(p["per_size"]["8"]["beyond_margin"]["count"], 4);
  EXPECT_NEAR(p["effect"]["scheme4"]["peak_stress_MPa"]["mean_difference"].get<double>(), 2.0, 0.1);
  // The change's paired SD is the null's (no heterogeneity of the effect was drawn).
  EXPECT_NEAR(p["effect"]["scheme4"]["peak_stress_MPa"]["paired_sd_over_null"].get<double>(), 1.0, 0.35);
  EXPECT_FALSE(p["blind_at_16_seeds"].get<bool>());
  EXPECT_LE(p["fewest_seeds_for_80_percent_power"]["seeds"].get<int>(), 4);
  // The minimal detectable effect lies far below the shift.
  EXPECT_LT(doc["minimal_detectable_effect"]["per_size"]["16"]["scheme4"]["peak_stress_MPa"]["effect"].get<double>(), 0.5);
}

TEST_F(SyntheticPool, NoShiftIsNotDetectedAndTheGateIsBlindToIt) {
  build(0.0);
  const auto& p = doc["power"]["changes"][0];
  EXPECT_EQ(p["per_size"]["16"]["changed"]["count"].get<int>() + p["per_size"]["16"]["beyond_margin"]["count"].get<int>(), 0);
  EXPECT_TRUE(p["blind_at_16_seeds"].get<bool>());
}

TEST_F(SyntheticPool, APoolWithoutANullGateIsRefused) {
  build(0.0, 1);
  pool.nulls.clear();
  EXPECT_THROW(calibrate_gate(pool, settings, cs), std::invalid_argument);
}

}  // namespace
}  // namespace rocksph
