#pragma once
// A small ensemble on disk for the tests of the ensemble's files: schemes 1 and 4 on seeds 1 and 2, a
// 6 x 12 mm specimen, 10 steps, each run's files written by write_result into a folder of its own
// (named after the test suite and the process), removed after the test.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "solver/run.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/ensemble/ensemble_plan.hpp"

namespace rocksph {

class SmallEnsembleOnDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string suite = ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name();
    dir_ = std::filesystem::temp_directory_path() / ("rocksph_" + suite + "." + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    base_.geometry.width = 0.006;
    base_.geometry.height = 0.012;
    base_.numerics.steps = 10;
    plan_ = plan_ensemble(base_, parse_scheme_list("1,4"), {1, 2});
    for (const auto& r : plan_.runs) write_result(dir_ / r.dir, run_specimen(r.params, 1), nlohmann::json::object());
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path file(std::size_t run) const { return dir_ / plan_.runs[run].dir / "result.json"; }

  std::filesystem::path dir_;
  RunParams base_;
  EnsemblePlan plan_;
};

}  // namespace rocksph
