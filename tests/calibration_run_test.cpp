// The gate's calibration as a library (verification/gate/calibration_run.hpp): the options it refuses
// by name, and the pool it plans (the harmless realisations of Young's modulus on the first seeds,
// then each real change of the study on its seeds, over the reference parameters). Nothing is run
// here; tests/cli/gate.sh runs a small calibration end to end.
#include "verification/gate/calibration_run.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "solver/parameter_table.hpp"
#include "solver/run.hpp"
#include "verification/documents/config.hpp"
#include "verification/documents/result_io.hpp"
#include "refused_field.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

class CalibrationRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rocksph_calibration_run." + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    RunParams base;
    base.geometry.width = 0.006;
    base.geometry.height = 0.012;
    base.numerics.steps = 10;
    GoldenEnsemble g;
    g.base = base;
    g.schemes = {1, 4};
    g.seeds = {1, 2, 3, 4};
    g.reason = "test";
    for (std::size_t s = 0; s < 2; ++s) {
      g.members.emplace_back();
      for (auto seed : g.seeds) {
        RunParams p = base;
        p.heterogeneity.seed = seed;
        g.members[s].push_back(member_of_result(result_to_json(run_specimen(p, 1), json::object())));
      }
    }
    std::ofstream(dir_ / "golden.json") << golden_ensemble_json(g).dump();
    std::ofstream(dir_ / "base.json") << params_to_json(base).dump();
    std::ifstream in(std::string(ROCKSPH_SOURCE_DIR) + "/reference/gate.json");
    std::ofstream(dir_ / "margins.json") << in.rdbuf();
    request_.golden_file = dir_ / "golden.json";
    request_.margins_file = dir_ / "margins.json";
    request_.base_file = (dir_ / "base.json").string();
    request_.pool = dir_ / "pool";
    request_.null_seeds = 3;
    request_.change_seeds = 2;
    request_.sizes = "2,3";
    request_.trials = 40;
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string refused(const CalibrationRequest& r) { return refused_field([&] { calibration_inputs(r); }); }
  fs::path dir_;
  CalibrationRequest request_;
};

TEST_F(CalibrationRun, ThePoolIsTheHarmlessRealisationsThenEachChange) {
  const CalibrationInputs in = calibration_inputs(request_);
  EXPECT_EQ(in.scheme_list, "1,4");
  EXPECT_EQ(in.cs.sizes, (std::vector<std::size_t>{2, 3}));
  const PoolPlan p = plan_pool(request_, in);
  ASSERT_EQ(p.eps.size(), 2u);
  ASSERT_EQ(p.parts.size(), 2u + default_changes().size());
  EXPECT_EQ(p.parts[0].name, "null1");
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(p.parts[k].plan.seeds.size(), 3u);  // the null seeds
    // Only Young's modulus moves, by a harmless |eps| in [5e-6, 1e-5].
    const auto d = params_diff(in.reference, p.parts[k].plan.base);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].parameter->field(), "material.youngs");
    EXPECT_GE(std::abs(p.eps[k]), 5e-6);
    EXPECT_LE(std::abs(p.eps[k]), 1e-5);
  }
  for (std::size_t c = 0; c < p.changes.size(); ++c) {
    const PoolPart& part = p.parts[2 + c];
    EXPECT_EQ(part.name, p.changes[c].name);
    EXPECT_EQ(part.plan.seeds.size(), 2u);  // --change-seeds
    const auto d = params_diff(in.reference, part.plan.base);
    ASSERT_EQ(d.size(), 1u) << part.name;
    EXPECT_EQ(d[0].parameter, p.changes[c].parameter);
    EXPECT_EQ(std::get<double>(d[0].to), p.changes[c].value);
    EXPECT_EQ(std::get<double>(d[0].from), p.changes[c].reference);  // the table's default
  }
}

TEST_F(CalibrationRun, WithoutItsRunsThePoolIsRefusedUnlessNoRun) {
  const CalibrationInputs in = calibration_inputs(request_);
  PoolPlan p = plan_pool(request_, in);
  double wall = 0;
  std::size_t walls = 0;
  try {
    read_pool(request_, in, p, wall, walls, {});
    ADD_FAILURE() << "a pool without its runs was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "--pool");
  }
  // Under --no-run what is complete is used, but the golden runs alone are not a pool: refused
  // naming the pool and what it holds, before anything says what was read (issue 24).
  CalibrationRequest partial = request_;
  partial.no_run = true;
  std::vector<std::string> said;
  try {
    read_pool(partial, in, p, wall, walls, [&](const std::string& line) { said.push_back(line); });
    ADD_FAILURE() << "a pool with no harmless run was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "--pool");
    EXPECT_NE(std::string(e.what()).find("holds 0 of"), std::string::npos) << e.what();
  }
  for (const auto& line : said) EXPECT_EQ(line.find("pool read"), std::string::npos) << line;
}

TEST_F(CalibrationRun, BadOptionsAreRefusedByName) {
  CalibrationRequest r = request_;
  r.perturbations = 0;
  EXPECT_EQ(refused(r), "--perturbations");
  r = request_;
  r.null_seeds = 5;  // the golden has 4
  EXPECT_EQ(refused(r), "--null-seeds");
  r = request_;
  r.change_seeds = 1;
  EXPECT_EQ(refused(r), "--change-seeds");
  r = request_;
  r.trials = 39;
  EXPECT_EQ(refused(r), "--trials");
  r = request_;
  r.sizes = "2,5";
  EXPECT_EQ(refused(r), "--sizes");
  r.sizes = "2,3,2";  // computed twice into one key before
  EXPECT_EQ(refused(r), "--sizes");
  r = request_;
  r.trials = 100001;  // 1e11 ran for days before
  EXPECT_EQ(refused(r), "--trials");
  r = request_;
  r.base_file.clear();  // the golden was blessed with the small specimen, not the defaults
  EXPECT_EQ(refused(r).rfind("golden.base_parameters", 0), 0u);
}

}  // namespace
}  // namespace rocksph
