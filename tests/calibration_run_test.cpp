// The gate's calibration as a library (verification/gate/calibration_run.hpp): the options it refuses
// by name, and the pool it plans (the independent null gates of each harmless family on the first
// seeds, the bifurcation scan, each change of the dose ladder in its realisations, over the reference
// parameters). Nothing is run here; tests/cli/gate.sh runs a small calibration end to end.
#include "verification/gate/calibration_run.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "solver/parameter_table.hpp"
#include "solver/run.hpp"
#include "verification/documents/config.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/ensemble/ensemble.hpp"
#include "verification/gate/calibration_archive.hpp"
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
    request_.null_seeds = 4;
    request_.change_seeds = 2;
    request_.scan_seeds = 1;
    request_.seeds_per_look = 2;
    request_.gates_per_family = 2;
    request_.realisations = 2;
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string refused(const CalibrationRequest& r) { return refused_field([&] { calibration_inputs(r); }); }
  fs::path dir_;
  CalibrationRequest request_;
};

TEST_F(CalibrationRun, ThePoolIsTheNullGatesTheScanAndTheLadder) {
  const CalibrationInputs in = calibration_inputs(request_);
  EXPECT_EQ(in.scheme_list, "1,4");
  EXPECT_EQ(in.cs.seeds, 4u);
  const PoolPlan p = plan_pool(request_, in);
  const std::size_t F = p.families.size(), C = p.changes.size();
  const std::size_t S = std::size(scan_fractions);
  ASSERT_EQ(p.parts.size(), 2 * F + F * S + 2 * C);
  // The first gate of every family, the scan, the second gates, then the ladder's realisations.
  EXPECT_EQ(p.parts[0].name, "null-density-g01");
  EXPECT_EQ(p.parts[F].kind, PartKind::scan);
  EXPECT_EQ(p.parts[F + F * S].name, "null-density-g02");
  EXPECT_EQ(p.parts[2 * F + F * S].name, "ladder-phi1_5.25-r1");
  EXPECT_EQ(p.parts.back().name, "ladder-x0_33.66-r2");
  std::set<double> eps;
  for (const auto& part : p.parts) {
    const auto d = params_diff(in.reference, part.plan.base);
    if (part.kind == PartKind::null_gate) {
      // Only the family's parameter moves, by |eps| in [size, 2 size], on the null seeds.
      EXPECT_EQ(part.plan.seeds.size(), 4u);
      ASSERT_EQ(d.size(), 1u) << part.name;
      const HarmlessFamily& f = p.families[part.index];
      EXPECT_EQ(d[0].parameter, f.parameter);
      EXPECT_GE(std::abs(part.eps), f.size);
      EXPECT_LE(std::abs(part.eps), 2 * f.size);
      EXPECT_TRUE(eps.insert(part.eps).second) << "two gates share eps " << part.eps;
    } else if (part.kind == PartKind::scan) {
      EXPECT_EQ(part.plan.seeds.size(), 1u);
      ASSERT_EQ(d.size(), 1u) << part.name;
      EXPECT_LT(std::abs(part.eps), p.families[part.index].size);
    } else {
      // The change and a harmless eps of Young's modulus, on the change seeds.
      EXPECT_EQ(part.plan.seeds.size(), 2u);
      ASSERT_EQ(d.size(), 2u) << part.name;
      EXPECT_EQ(d[0].parameter->field(), "material.youngs");
      EXPECT_EQ(d[1].parameter, p.changes[part.index].parameter);
      EXPECT_EQ(std::get<double>(d[1].to), p.changes[part.index].value);
      EXPECT_EQ(std::get<double>(d[1].from), p.changes[part.index].reference);  // the table's default
      EXPECT_GE(std::abs(part.eps), ladder_youngs_size);
    }
  }
}

TEST_F(CalibrationRun, MoreGatesLaterKeepThePlanOfTheFirst) {
  const CalibrationInputs in = calibration_inputs(request_);
  const PoolPlan p = plan_pool(request_, in);
  CalibrationRequest more = request_;
  more.gates_per_family = 3;
  more.realisations = 3;
  const PoolPlan q = plan_pool(more, calibration_inputs(more));
  for (const auto& part : p.parts) {
    const auto it = std::find_if(q.parts.begin(), q.parts.end(), [&](const PoolPart& x) { return x.name == part.name; });
    ASSERT_NE(it, q.parts.end()) << part.name;
    EXPECT_TRUE(params_diff(part.plan.base, it->plan.base).empty()) << part.name;
  }
}

TEST_F(CalibrationRun, WithoutItsRunsThePoolIsRefusedUnlessNoRun) {
  const CalibrationInputs in = calibration_inputs(request_);
  const PoolPlan p = plan_pool(request_, in);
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
    ADD_FAILURE() << "a pool with no null gate was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "--pool");
    EXPECT_NE(std::string(e.what()).find("holds 0 of"), std::string::npos) << e.what();
  }
  for (const auto& line : said) EXPECT_EQ(line.find("pool read"), std::string::npos) << line;
}

// The archive (verification/gate/calibration_archive.hpp): a whole part read from the pool's folder
// is archived; with its folder gone it reads back the same; an archived part of another plan, of
// other seeds, or lacking a metric of this build is refused naming the file, never mixed in.
TEST_F(CalibrationRun, TheArchiveCarriesWholePartsAndRefusesAnotherPlans) {
  CalibrationRequest r = request_;
  r.archive = dir_ / "archive";
  r.no_run = true;
  const CalibrationInputs in = calibration_inputs(r);
  const PoolPlan p = plan_pool(r, in);
  const PoolPart& part = p.parts[0];
  run_local_ensemble(part.plan, r.pool / part.name, 2, json::object());
  double wall = 0;
  std::size_t walls = 0;
  const CalibrationPool from_runs = read_pool(r, in, p, wall, walls, {});
  const fs::path file = archived_part_file(r.archive, part.name);
  ASSERT_TRUE(fs::exists(file));
  EXPECT_EQ(walls, part.plan.runs.size());
  fs::remove_all(r.pool / part.name);
  double wall2 = 0;
  std::size_t walls2 = 0;
  const CalibrationPool from_archive = read_pool(r, in, p, wall2, walls2, {});
  EXPECT_EQ(walls2, walls);
  EXPECT_EQ(wall2, wall);
  ASSERT_EQ(from_archive.nulls.size(), 1u);
  ASSERT_EQ(from_runs.nulls.size(), 1u);
  const auto& a = from_archive.nulls[0].runs;
  const auto& b = from_runs.nulls[0].runs;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t s = 0; s < a.size(); ++s) {
    ASSERT_EQ(a[s].size(), b[s].size());
    for (std::size_t k = 0; k < a[s].size(); ++k) {
      EXPECT_EQ(a[s][k].seed, b[s][k].seed);
      EXPECT_EQ(a[s][k].fingerprint, b[s][k].fingerprint);
      EXPECT_EQ(a[s][k].first_ae_step, b[s][k].first_ae_step);
      EXPECT_EQ(a[s][k].metrics, b[s][k].metrics);
      EXPECT_EQ(a[s][k].elastic_stress_MPa, b[s][k].elastic_stress_MPa);
    }
  }
  auto refusal = [&](const json& doc, const std::string& as_part) {
    std::ofstream(archived_part_file(r.archive, as_part)) << doc.dump();
    std::string what;
    try {
      read_pool(r, in, p, wall, walls, {});
    } catch (const InputError& e) {
      EXPECT_EQ(e.field, "--archive");
      what = e.reason;
    }
    fs::remove(archived_part_file(r.archive, as_part));
    return what;
  };
  json doc;
  std::ifstream(file) >> doc;
  // The first gate's runs filed as the second's: another eps of the density.
  EXPECT_NE(refusal(doc, p.parts[1].name).find("its parameters are not the plan's (planned -> archived: material.density"),
            std::string::npos);
  json fewer = doc;
  fewer["seeds"] = {1, 2, 3};
  for (auto& [key, list] : fewer["runs"].items()) list.erase(list.size() - 1);
  EXPECT_NE(refusal(fewer, part.name).find("its seeds are not the plan's"), std::string::npos);
  json older = doc;
  older["metrics"].erase(older["metrics"].size() - 1);
  EXPECT_NE(refusal(older, part.name).find("it lacks the metric"), std::string::npos);
  json broken = doc;
  broken.erase("runs");
  EXPECT_NE(refusal(broken, part.name).find(file.string()), std::string::npos);
}

TEST_F(CalibrationRun, BadOptionsAreRefusedByName) {
  CalibrationRequest r = request_;
  r.gates_per_family = 0;
  EXPECT_EQ(refused(r), "--gates-per-family");
  r = request_;
  r.realisations = 17;
  EXPECT_EQ(refused(r), "--realisations");
  r = request_;
  r.null_seeds = 5;  // the golden has 4
  EXPECT_EQ(refused(r), "--null-seeds");
  r = request_;
  r.change_seeds = 1;
  EXPECT_EQ(refused(r), "--change-seeds");
  r = request_;
  r.scan_seeds = 0;
  EXPECT_EQ(refused(r), "--scan-seeds");
  r = request_;
  r.seeds_per_look = 4;  // a look of every null seed is no sequential gate
  EXPECT_EQ(refused(r), "--seeds-per-look");
  r = request_;
  r.archive = dir_ / "golden.json";  // a file, not a folder
  EXPECT_EQ(refused(r), "--archive");
  r = request_;
  r.base_file.clear();  // the golden was blessed with the small specimen, not the defaults
  EXPECT_EQ(refused(r).rfind("golden.base_parameters", 0), 0u);
}

}  // namespace
}  // namespace rocksph
