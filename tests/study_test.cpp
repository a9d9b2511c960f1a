// The solution-verification study as a library (verification/convergence/study.hpp): its plan from a
// request (the series, the levels, the failure ensembles on fixed cells), the options it refuses by
// name, and a study without failure ensembles. Nothing is run here (cli.converge runs a small study).
#include "verification/convergence/study.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "refused_field.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;

class Study : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = fs::temp_directory_path() / ("rocksph_study." + std::to_string(::getpid()));
    fs::remove_all(out_);
    request_.out = out_.string();
  }
  void TearDown() override { fs::remove_all(out_); }
  static std::string refused(const StudyRequest& r) { return refused_field([&] { plan_study(r); }); }
  fs::path out_;
  StudyRequest request_;
};

TEST_F(Study, ThePlanHasEveryElasticSeriesAndAFailureEnsemblePerSpacing) {
  request_.dx = "2,1";
  request_.h_over_dx = "1.2,1.5";
  request_.other_dx = "2";
  const StudyPlan plan = plan_study(request_);
  ASSERT_EQ(plan.series.size(), 4u);  // two h/dx, plain and corrected
  EXPECT_EQ(plan.series[0].params.size(), 2u);  // the first h/dx over --dx
  EXPECT_EQ(plan.series[2].params.size(), 1u);  // the others over --other-h-spacings
  EXPECT_FALSE(plan.series[0].s.corrected);
  EXPECT_TRUE(plan.series[1].s.corrected);
  EXPECT_DOUBLE_EQ(plan.series[0].params[1].geometry.dx, 1e-3);
  EXPECT_DOUBLE_EQ(plan.series[3].params[0].geometry.h_over_dx, 1.5);
  ASSERT_EQ(plan.failure.size(), 2u);
  EXPECT_EQ(plan.schemes, 2u);  // 1,4
  for (const auto& [dx, ensemble] : plan.failure) {
    EXPECT_DOUBLE_EQ(ensemble.base.geometry.dx, dx);
    EXPECT_DOUBLE_EQ(ensemble.base.heterogeneity.cell, 1e-3);  // the same material at every dx
    EXPECT_EQ(ensemble.runs.size(), 2u * 3u);                   // schemes x seeds 1..3
  }
  EXPECT_EQ(mm(plan.failure[0].first), "2");
}

TEST_F(Study, OnlyWhatIsAskedIsPlanned) {
  StudyRequest r = request_;
  r.elastic_only = true;
  EXPECT_TRUE(plan_study(r).failure.empty());
  r = request_;
  r.failure_only = true;
  EXPECT_TRUE(plan_study(r).series.empty());
  // No failure ensembles: no failure schemes either (a study of schemes without levels crashed).
  r = request_;
  r.elastic_only = true;
  EXPECT_TRUE(run_failure(plan_study(r), r, nlohmann::json::object(), {}).empty());
}

TEST_F(Study, BadRequestsAreRefusedByOption) {
  StudyRequest r = request_;
  r.dx = "2,1,0.3";
  EXPECT_EQ(refused(r), "--dx");
  r = request_;
  r.other_dx = "2,1.5";
  EXPECT_EQ(refused(r), "--other-h-spacings");
  r = request_;
  r.h_over_dx = "1.2,x";
  EXPECT_EQ(refused(r), "--h-over-dx");
  r = request_;
  r.seeds = 1;
  EXPECT_EQ(refused(r), "--seeds");
  r = request_;
  r.cell_mm = 0;
  EXPECT_EQ(refused(r), "--cell");
  r = request_;
  r.elastic_only = r.failure_only = true;
  EXPECT_EQ(refused(r), "--elastic-only");
  r = request_;
  r.jobs = 0;
  EXPECT_EQ(refused(r), "--jobs");
}

}  // namespace
}  // namespace rocksph
