// The ensemble's plan (lists, sorting, run folders) and resume: a truncated, corrupt, differently
// parameterised or hostile result.json is redone.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "solver/run.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/documents/config.hpp"
#include "verification/ensemble/ensemble_plan.hpp"
#include "verification/documents/result_io.hpp"

#include "ensemble_fixture.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;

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

TEST(Ensemble, AShapeBelowTheMinimumIsFiledUnderTheOptionOnce) {
  try {
    plan_ensemble(RunParams{}, parse_shape_list("0.01"), {1});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "--shapes");
    EXPECT_EQ(std::string(e.what()).find("heterogeneity.weibull_m"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()), "--shapes: " + e.reason);
  }
}

// The ensemble of ensemble_fixture.hpp.
class EnsembleResume : public SmallEnsembleOnDisk {};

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
