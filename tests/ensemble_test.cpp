// Ensembles (issue 6): statistics against hand-computed values, the sign test, the three verdicts,
// the plan, and resume (a truncated, corrupt or differently-parameterised result.json is redone).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "solver/run.hpp"
#include "verification/atomic_file.hpp"
#include "verification/config.hpp"
#include "verification/ensemble.hpp"
#include "verification/result_io.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;

TEST(Ensemble, SampleStatsOfAKnownSample) {
  // n = 8: mean 5, sum of squared deviations 32, sample sd sqrt(32/7), t_0.975,7 = 2.3646.
  const std::vector<double> x = {2, 4, 4, 4, 5, 5, 7, 9};
  const SampleStats s = sample_stats(x);
  EXPECT_EQ(s.n, 8u);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7.0), 1e-14);
  EXPECT_NEAR(s.sd, 2.13809, 1e-5);
  EXPECT_EQ(s.min, 2.0);
  EXPECT_EQ(s.max, 9.0);
  EXPECT_NEAR(s.t, 2.3646, 1e-4);
  const double half = 2.364624251592785 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0);  // 1.78748...
  EXPECT_NEAR(half, 1.78748, 1e-5);
  EXPECT_NEAR(s.ci_lo, 5.0 - half, 1e-9);
  EXPECT_NEAR(s.ci_hi, 5.0 + half, 1e-9);
}

TEST(Ensemble, SampleStatsOfTinySamples) {
  const SampleStats one = sample_stats({3.5});
  EXPECT_EQ(one.n, 1u);
  EXPECT_EQ(one.mean, 3.5);
  EXPECT_TRUE(std::isnan(one.sd));
  EXPECT_TRUE(std::isnan(one.ci_lo));
  const SampleStats none = sample_stats({});
  EXPECT_EQ(none.n, 0u);
  EXPECT_TRUE(std::isnan(none.mean));
  // n = 2: t_0.975,1 = 12.7062.
  const SampleStats two = sample_stats({1, 3});
  EXPECT_NEAR(two.t, 12.7062, 1e-4);
  EXPECT_NEAR(two.ci_hi - two.mean, 12.7062047 * std::sqrt(2.0) / std::sqrt(2.0), 1e-6);
}

TEST(Ensemble, SignTest) {
  EXPECT_NEAR(sign_test_p(8, 8), 0.00390625, 1e-15);        // 1/256
  EXPECT_NEAR(sign_test_p(7, 8), 9.0 / 256.0, 1e-15);       // (1 + 8)/256
  EXPECT_NEAR(sign_test_p(4, 8), 163.0 / 256.0, 1e-14);     // (70 + 56 + 28 + 8 + 1)/256
  EXPECT_NEAR(sign_test_p(3, 3), 0.125, 1e-15);
  EXPECT_EQ(sign_test_p(0, 8), 1.0);
  EXPECT_EQ(sign_test_p(0, 0), 1.0);
}

TEST(Ensemble, VerdictsForEachCase) {
  // Rising trend: every difference positive and the interval above zero -> robust.
  const Comparison robust = paired_comparison({10, 11, 12, 13}, {12, 13, 15, 14}, +1);
  EXPECT_EQ(robust.n, 4);
  EXPECT_EQ(robust.holds, 4);
  EXPECT_DOUBLE_EQ(robust.difference.mean, 2.0);
  EXPECT_GT(robust.difference.ci_lo, 0);
  EXPECT_EQ(robust.verdict, Verdict::robust);
  EXPECT_STREQ(verdict_name(robust.verdict), "robust");
  EXPECT_NEAR(robust.sign_p, 1.0 / 16.0, 1e-15);

  // Mean on the trend's side, the interval includes zero -> on average only.
  const Comparison average = paired_comparison({10, 10, 10, 10}, {14, 8, 13, 9}, +1);
  EXPECT_DOUBLE_EQ(average.difference.mean, 1.0);
  EXPECT_LT(average.difference.ci_lo, 0);
  EXPECT_EQ(average.holds, 2);
  EXPECT_EQ(average.verdict, Verdict::on_average_only);
  EXPECT_STREQ(verdict_name(average.verdict), "on average only");

  // Mean against the trend -> not reproduced, even where the interval excludes zero.
  const Comparison against = paired_comparison({10, 11, 12, 13}, {12, 13, 15, 14}, -1);
  EXPECT_EQ(against.holds, 0);
  EXPECT_EQ(against.verdict, Verdict::not_reproduced);
  EXPECT_STREQ(verdict_name(against.verdict), "not reproduced");

  // Falling trend (AE before the peak: 318 -> 105), robust.
  const Comparison falls = paired_comparison({318, 300, 330}, {105, 120, 98}, -1);
  EXPECT_LT(falls.difference.ci_hi, 0);
  EXPECT_EQ(falls.verdict, Verdict::robust);

  // Ties are counted and left out of the sign test; a zero mean is not reproduced.
  const Comparison ties = paired_comparison({1, 2, 3}, {1, 2, 3}, +1);
  EXPECT_EQ(ties.ties, 3);
  EXPECT_EQ(ties.holds, 0);
  EXPECT_EQ(ties.sign_p, 1.0);
  EXPECT_EQ(ties.verdict, Verdict::not_reproduced);

  // One seed: no interval, so at most "on average only".
  const Comparison one = one_sample_comparison({0.5}, +1);
  EXPECT_EQ(one.verdict, Verdict::on_average_only);
  EXPECT_THROW(paired_comparison({1, 2}, {1}, +1), std::invalid_argument);
}

TEST(Ensemble, Lists) {
  auto s = parse_scheme_list("4, 1,2");
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].label, "scheme4");
  EXPECT_EQ(s[0].m, 5.0);
  EXPECT_EQ(s[1].scheme, 1);
  auto m = parse_shape_list("2.5,3");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].label, "m2.5");
  EXPECT_EQ(m[1].label, "m3");
  EXPECT_EQ(m[1].scheme, 0);
  EXPECT_EQ(parse_seed_list("1,7,99"), (std::vector<std::uint64_t>{1, 7, 99}));
  EXPECT_EQ(seeds_up_to(3), (std::vector<std::uint64_t>{1, 2, 3}));
  auto field = [](auto f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.field;
    }
    return std::string("no error");
  };
  EXPECT_EQ(field([] { parse_scheme_list("1,9"); }), "--schemes");
  EXPECT_EQ(field([] { parse_scheme_list("1,,2"); }), "--schemes");
  EXPECT_EQ(field([] { parse_shape_list("2.5,x"); }), "--shapes");
  EXPECT_EQ(field([] { parse_shape_list("-1"); }), "--shapes");
  EXPECT_EQ(field([] { parse_seed_list("1,-7"); }), "--seed-list");
  EXPECT_EQ(field([] { seeds_up_to(0); }), "--seeds");
}

TEST(Ensemble, PlanSortsAndNamesRuns) {
  RunParams base;
  base.numerics.steps = 10;
  const EnsemblePlan p = plan_ensemble(base, parse_scheme_list("4,2"), {7, 3});
  ASSERT_EQ(p.runs.size(), 4u);
  EXPECT_EQ(p.schemes[0].label, "scheme2");  // ascending m
  EXPECT_EQ(p.seeds, (std::vector<std::uint64_t>{3, 7}));
  EXPECT_EQ(p.runs[0].dir, "scheme2/seed3");
  EXPECT_EQ(p.runs[1].dir, "scheme2/seed7");
  EXPECT_EQ(p.runs[2].dir, "scheme4/seed3");
  EXPECT_EQ(p.runs[3].params.heterogeneity.weibull_m, 5.0);
  EXPECT_EQ(p.runs[3].params.heterogeneity.seed, 7u);
  EXPECT_EQ(p.runs[3].params.numerics.steps, 10);
  EXPECT_THROW(plan_ensemble(base, parse_scheme_list("1,1"), {1}), InputError);
  EXPECT_THROW(plan_ensemble(base, parse_scheme_list("1"), {2, 2}), InputError);
  RunParams uniform = base;
  uniform.heterogeneity.uniform_cohesion = 30e6;
  EXPECT_THROW(plan_ensemble(uniform, parse_scheme_list("1"), {1}), InputError);
}

class EnsembleResume : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rocksph_ensemble_test." + std::to_string(::getpid()));
    fs::remove_all(dir_);
    base_.geometry.width = 0.006;
    base_.geometry.height = 0.012;
    base_.numerics.steps = 10;
    plan_ = plan_ensemble(base_, parse_scheme_list("1,4"), {1, 2});
    for (const auto& r : plan_.runs) write_result(dir_ / r.dir, run_specimen(r.params, 1), nlohmann::json::object());
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path file(std::size_t run) const { return dir_ / plan_.runs[run].dir / "result.json"; }

  fs::path dir_;
  RunParams base_;
  EnsemblePlan plan_;
};

TEST_F(EnsembleResume, CompleteRunsAreKept) {
  EXPECT_TRUE(check_existing_run(file(0), plan_.runs[0].params).keep);
  EXPECT_TRUE(runs_to_do(plan_, dir_).empty());
  // The same seed under another scheme is another run: scheme4/seed1 does not stand in for scheme1/seed1.
  EXPECT_EQ(check_existing_run(file(2), plan_.runs[0].params).reason,
            "parameters differ: heterogeneity.weibull_m is 5.0, planned 2.5");
}

TEST_F(EnsembleResume, MissingTruncatedCorruptOrDifferentRunsAreRedone) {
  fs::remove(file(0));                                              // missing
  const std::string text = read_file(file(1));
  write_file_atomic(file(1), text.substr(0, text.size() / 2));      // truncated
  std::string corrupt = read_file(file(2));
  corrupt.replace(corrupt.find("\"summary\""), 9, "\"summery\"");  // valid JSON, a key missing
  write_file_atomic(file(2), corrupt);
  // run 3: a complete result of other parameters (12 steps, not 10).
  RunParams other = plan_.runs[3].params;
  other.numerics.steps = 12;
  write_result(dir_ / plan_.runs[3].dir, run_specimen(other, 1), nlohmann::json::object());

  EXPECT_EQ(check_existing_run(file(0), plan_.runs[0].params).reason, "missing");
  const ExistingRun truncated = check_existing_run(file(1), plan_.runs[1].params);
  EXPECT_FALSE(truncated.keep);
  EXPECT_NE(truncated.reason.find("malformed JSON"), std::string::npos) << truncated.reason;
  const ExistingRun bad = check_existing_run(file(2), plan_.runs[2].params);
  EXPECT_FALSE(bad.keep);
  EXPECT_NE(bad.reason.find("summary"), std::string::npos) << bad.reason;
  const ExistingRun differ = check_existing_run(file(3), plan_.runs[3].params);
  EXPECT_FALSE(differ.keep);
  EXPECT_EQ(differ.reason, "parameters differ: numerics.steps is 12, planned 10");

  std::vector<std::string> reasons;
  EXPECT_EQ(runs_to_do(plan_, dir_, &reasons), (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(reasons.size(), 3u);  // the missing one needs no reason
}

TEST_F(EnsembleResume, EnsembleDocumentFromTheResults) {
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

TEST(Ensemble, TrendsAcrossSyntheticSchemes) {
  RunParams base;
  EnsemblePlan p = plan_ensemble(base, parse_scheme_list("1,2,3"), {1, 2, 3});
  const auto& ms = ensemble_metrics();
  auto index = [&](const std::string& n) {
    for (std::size_t k = 0; k < ms.size(); ++k)
      if (n == ms[k].name) return k;
    ADD_FAILURE() << n;
    return std::size_t{0};
  };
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

namespace rocksph {
namespace {

TEST(EnsembleResumeHostile, ADeeplyNestedPlantedResultIsRedoneNotACrash) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("rocksph_ens_deep." + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  write_file_atomic(dir / "result.json", "{\"schema\": " + deep + "}");
  const ExistingRun e = check_existing_run(dir / "result.json", RunParams{});
  EXPECT_FALSE(e.keep);
  EXPECT_NE(e.reason.find("nested deeper than 64 levels"), std::string::npos) << e.reason.substr(0, 300);
  EXPECT_LT(e.reason.size(), 400u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rocksph
