// The calibration on synthetic pools whose answer is known: exchangeable normal chaos gives a false
// alarm rate at or below alpha, a shift of many chaos SDs is always detected, and the chaos and
// field spreads come out as drawn. The harmless perturbations are seeded and in range.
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

TEST(GateCalibration, HarmlessPerturbationsAreSeededAndSmall) {
  const auto a = harmless_perturbations(8, 20201010), b = harmless_perturbations(8, 20201010);
  EXPECT_EQ(a, b);
  bool both_signs[2] = {false, false};
  for (double e : a) {
    EXPECT_GE(std::abs(e), 5e-6);
    EXPECT_LE(std::abs(e), 1e-5);
    both_signs[e > 0] = true;
  }
  EXPECT_TRUE(both_signs[0] && both_signs[1]);
  EXPECT_NE(harmless_perturbations(1, 1), harmless_perturbations(1, 2));
  // The first, as the committed pool's null1 folder was run with (youngs 25000233422.17234 Pa).
  EXPECT_EQ(25e9 * (1.0 + a[0]), 25000233422.17234);
}

TEST(GateCalibration, DefaultChangesAreTheStudy) {
  const auto c = default_changes();
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(change_config(c[0]), json::parse(R"({"material": {"phi1_deg": 6.0}})"));
  EXPECT_NEAR(c[0].relative_change(), 0.2, 1e-15);
  EXPECT_NEAR(c[4].relative_change(), 0.3 / 33, 1e-12);
}

class SyntheticPool : public ::testing::Test {
 protected:
  // 16 fields x 3 realisations, one scheme; peak = field + chaos (sd 0.1); the change adds `shift`.
  void build(double shift) {
    std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> r(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
    gsl_rng_set(r.get(), 7);
    golden.schemes = {4};
    golden.members.assign(1, {});
    pool.realisations.assign(1, {});
    pool.changes.assign(1, std::vector<std::vector<EnsembleMember>>(1));
    CalibrationChange c{"shift", find_parameter("material.youngs"), 1, 1, 16};
    pool.change_list = {c};
    for (std::uint64_t s = 1; s <= 16; ++s) {
      golden.seeds.push_back(s);
      const double field = 40 + gsl_ran_gaussian(r.get(), 2.0);
      auto make = [&](double extra, const std::string& tag) {
        EnsembleMember m;
        m.seed = s;
        m.fingerprint = tag + std::to_string(s);
        m.metrics.assign(metric_table().size(), 1.0);
        m.metrics[metric_index("peak_stress_MPa")] = field + extra + gsl_ran_gaussian(r.get(), 0.1);
        m.metrics[metric_index("ae_total")] = 700 + gsl_ran_gaussian(r.get(), 10);
        return m;
      };
      golden.members[0].push_back(make(0, "g"));
      pool.realisations[0].push_back({golden.members[0].back(), make(0, "n1-"), make(0, "n2-")});
      pool.changes[0][0].push_back(make(shift, "c"));
    }
    pool.golden = &golden;
    settings = gate_settings_from_json(json::parse(R"({"schema": "rocksph.gate/1", "alpha": 0.05,
      "elastic": {"tolerance": 1e-4, "why": "t"},
      "margins": [{"metric": "peak_stress_MPa", "kind": "relative", "value": 0.01, "why": "t"},
                  {"metric": "ae_total", "kind": "relative", "value": 0.05, "why": "t"}]})"));
    cs.sizes = {8, 16};
    cs.trials = 200;
    doc = json::parse(calibrate_gate(pool, settings, cs).dump());
  }
  GoldenEnsemble golden;
  CalibrationPool pool;
  GateSettings settings;
  CalibrationSettings cs;
  json doc;
};

// A size beyond the pool's seeds is refused, not left out (issue 24: --sizes 2,3,4 gave 2 and 3).
TEST_F(SyntheticPool, ASizeBeyondThePoolsSeedsIsRefused) {
  build(2.0);
  CalibrationSettings more = cs;
  more.sizes.push_back(golden.seeds.size() + 1);
  try {
    calibrate_gate(pool, settings, more);
    ADD_FAILURE() << "size " << more.sizes.back() << " accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "--sizes");
  }
}

TEST_F(SyntheticPool, NullTrialsFalseAlarmAtMostAlpha) {
  build(2.0);
  for (const char* n : {"8", "16", "sequential"}) {
    const auto& t = doc["null"]["per_size"][n];
    EXPECT_EQ(t["trials"], 200);
    EXPECT_LE(t["changed"]["rate"].get<double>(), 0.05) << n;
    EXPECT_LE(t["changed"]["ci95"][0].get<double>(), 0.05) << n;
  }
  // Chaos 0.1 MPa against a 0.4 MPa margin: equivalence is nearly always shown at 16 seeds.
  EXPECT_GT(doc["null"]["per_size"]["16"]["equivalent"]["rate"].get<double>(), 0.9);
  const auto& spread = doc["chaos_vs_heterogeneity"]["per_scheme"]["scheme4"]["peak_stress_MPa"];
  EXPECT_NEAR(spread["chaos_sd"].get<double>(), 0.1, 0.03);
  EXPECT_NEAR(spread["field_sd"].get<double>(), 2.0, 0.9);
}

TEST_F(SyntheticPool, AShiftOfTwentyChaosSdIsAlwaysDetected) {
  build(2.0);
  const auto& p = doc["power"]["changes"][0];
  EXPECT_EQ(p["per_size"]["8"]["changed"]["rate"].get<double>(), 1.0);
  EXPECT_EQ(p["per_size"]["16"]["changed"]["rate"].get<double>(), 1.0);
  EXPECT_NEAR(p["effect"]["scheme4"]["peak_stress_MPa"]["mean_difference"].get<double>(), 2.0, 0.1);
  // The minimal detectable effect lies far below the shift.
  EXPECT_LT(doc["minimal_detectable_effect"]["per_size"]["16"]["scheme4"]["peak_stress_MPa"]["effect"].get<double>(), 0.5);
}

TEST_F(SyntheticPool, NoShiftIsNotDetected) {
  build(0.0);
  EXPECT_LE(doc["power"]["changes"][0]["per_size"]["16"]["changed"]["rate"].get<double>(), 0.05);
}

}  // namespace
}  // namespace rocksph
