// The runner: results in plan order that do not depend on the job count, the hooks, and the first
// error stopping the runs.
#include <gtest/gtest.h>

#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "verification/checks/paper.hpp"
#include "verification/ensemble/runner.hpp"

namespace rocksph {
namespace {

// Three small runs of different schemes (a 6 x 12 mm specimen, 10, 12 and 14 steps).
std::vector<PlannedRun> small_plan() {
  RunParams base;
  base.geometry.width = 0.006;
  base.geometry.height = 0.012;
  base.numerics.steps = 10;
  std::vector<PlannedRun> plan;
  int steps = 10;
  for (int scheme : {1, 4, 2}) {
    plan.push_back({"scheme" + std::to_string(scheme), scheme_params(scheme, base)});
    plan.back().params.numerics.steps = steps;  // each run its own length: another final state
    steps += 2;
  }
  return plan;
}

TEST(Runner, ResultsInPlanOrderWhateverTheJobCount) {
  const auto plan = small_plan();
  RunnerOptions one;
  const std::vector<RunResult> a = run_plan(plan, one);
  RunnerOptions three;
  three.jobs = 3;
  std::mutex m;
  std::vector<std::size_t> started, finished;
  three.started = [&](std::size_t k) {
    std::lock_guard lock(m);
    started.push_back(k);
  };
  three.finished = [&](std::size_t k, RunResult& r) {
    std::lock_guard lock(m);
    finished.push_back(k);
    EXPECT_EQ(r.params.heterogeneity.weibull_m, plan[k].params.heterogeneity.weibull_m);
  };
  const std::vector<RunResult> b = run_plan(plan, three);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(a[k].params.heterogeneity.weibull_m, plan[k].params.heterogeneity.weibull_m);
    EXPECT_EQ(a[k].params.numerics.steps, plan[k].params.numerics.steps);
    EXPECT_EQ(a[k].summary.fingerprint, b[k].summary.fingerprint) << plan[k].label;
  }
  EXPECT_NE(a[0].summary.fingerprint, a[1].summary.fingerprint);
  EXPECT_EQ(started.size(), 3u);
  EXPECT_EQ(finished.size(), 3u);
}

TEST(Runner, TheFirstErrorStopsTheRunsAndIsRethrown) {
  const auto plan = small_plan();
  RunnerOptions o;
  int started = 0;
  o.started = [&](std::size_t k) {
    ++started;
    if (k == 0) throw std::runtime_error("refused " + plan[k].label);
  };
  try {
    run_plan(plan, o);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "refused scheme1");
  }
  EXPECT_EQ(started, 1);  // one job: the runs after the failed one never start
}

TEST(Runner, OnlyTheGivenEntries) {
  const auto plan = small_plan();
  Runner runner(plan, {2}, RunnerOptions{});
  EXPECT_EQ(runner.count(), 1u);
  std::optional<std::size_t> k;
  while (!(k = runner.next(std::chrono::milliseconds(200)))) {
  }
  EXPECT_EQ(*k, 2u);
}

// The runs at a time must fit together: each run alone passed validate(), two of them did not fit
// (issue 24: two 16.4 GB runs started on a 25 GB machine, also under --max-memory 20G).
TEST(Runner, JobsThatDoNotFitInMemoryTogetherAreRefusedBeforeAnyStarts) {
  std::vector<PlannedRun> plan = small_plan();  // 72 particles each: 73,728 bytes
  set_memory_limit(3 * 72 * kBytesPerParticle - 1);
  EXPECT_NO_THROW(check_memory_of_jobs(plan, {0, 1, 2}, 2));
  try {
    check_memory_of_jobs(plan, {0, 1, 2}, 3);
    ADD_FAILURE() << "three runs beyond the limit accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "--jobs");
    EXPECT_NE(e.reason.find("--max-memory"), std::string::npos) << e.reason;
  }
  EXPECT_THROW(Runner(plan, {0, 1, 2}, RunnerOptions{3, 1, {}, {}}), InputError);
  EXPECT_NO_THROW(check_memory_of_jobs(plan, {0, 1, 2}, 1));  // one at a time fits
  set_memory_limit(0);
}

TEST(Runner, ReferenceRunsAreTheSchemesOnTheDefaultSeed) {
  const auto runs = reference_runs({3, 1});
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].label, "scheme3");
  EXPECT_EQ(runs[0].params.heterogeneity.weibull_m, scheme_shape(3));
  EXPECT_EQ(runs[1].params.heterogeneity.seed, RunParams{}.heterogeneity.seed);
  EXPECT_EQ(particle_count(RunParams{}), 50L * 100L);
}

}  // namespace
}  // namespace rocksph
