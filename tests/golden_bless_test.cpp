// What bless decides about the scheme goldens (verification/golden/golden_bless.hpp): who may bless,
// each result as its golden, what changed against the golden it replaces, and the writes.
#include "verification/golden/golden_bless.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "solver/run.hpp"
#include "verification/checks/paper.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/golden/golden_validation.hpp"
#include "refused_field.hpp"
#include "small_specimen.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

const fs::path kTolerances = fs::path(ROCKSPH_SOURCE_DIR) / "reference" / "tolerances.json";

json blessed_result(double phi1_deg = Material{}.phi1_deg) {
  RunParams p = scheme_params(4, small_specimen(1));
  p.material.phi1_deg = phi1_deg;
  json r = result_to_json(run_specimen(p, 1), json::object());
  // Too few events on this small specimen for a b-value: null, and compare never passes a null
  // metric (a NaN), not even against itself; a golden of the paper's specimen has them.
  for (const char* k : {"b_value", "b_value_sigma", "b_pre_peak", "b_pre_peak_sigma", "b_post_peak", "b_post_peak_sigma"})
    if (r["summary"].contains(k) && r["summary"][k].is_null()) r["summary"].erase(k);
  return r;
}

class GoldenBless : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rocksph_golden_bless." + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(GoldenBless, APersonBlessesWithAReasonNeverCI) {
  const char* was = std::getenv("CI");
  const std::string saved = was ? was : "";
  ::unsetenv("CI");
  EXPECT_EQ(refused_field([] { check_bless_allowed("phi1 corrected"); }), "");
  EXPECT_EQ(refused_field([] { check_bless_allowed(" \t\n"); }), "--reason");
  for (const char* ci : {"true", "1", "yes"}) {
    ::setenv("CI", ci, 1);
    EXPECT_EQ(refused_field([] { check_bless_allowed("phi1 corrected"); }), "CI") << ci;
  }
  for (const char* not_ci : {"false", "0", ""}) {
    ::setenv("CI", not_ci, 1);
    EXPECT_EQ(refused_field([] { check_bless_allowed("phi1 corrected"); }), "") << not_ci;
  }
  if (was) ::setenv("CI", saved.c_str(), 1);
  else ::unsetenv("CI");
}

TEST_F(GoldenBless, EachGoldenSaysWhatChangedAgainstTheOneItReplacesAndIsWrittenOnlyWhenAsked) {
  const json result = blessed_result();
  // No old golden: nothing to say, nothing written yet.
  std::vector<SchemeGolden> first = scheme_goldens({result}, {4}, "first", dir_, kTolerances);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].file, dir_ / "scheme4.json");
  EXPECT_EQ(first[0].against_old, "");
  EXPECT_FALSE(fs::exists(first[0].file));
  write_scheme_goldens(first);
  EXPECT_NO_THROW(validate_golden_json(load_json_file(first[0].file)));
  EXPECT_EQ(load_json_file(first[0].file).at("provenance").at("reason"), "first");

  // The same run again: unchanged, bit for bit; a changed rule: moved, naming the metrics.
  EXPECT_EQ(scheme_goldens({result}, {4}, "again", dir_, kTolerances)[0].against_old,
            "unchanged within tolerance (bitwise identical)");
  const std::string moved = scheme_goldens({blessed_result(6.0)}, {4}, "phi1 6", dir_, kTolerances)[0].against_old;
  EXPECT_EQ(moved.rfind("moved: ", 0), 0u) << moved;
  // Without readable tolerances, or against a broken old golden: said, never refused.
  EXPECT_EQ(scheme_goldens({result}, {4}, "again", dir_, dir_ / "none.json")[0].against_old, "");
  std::ofstream(first[0].file) << "{";
  EXPECT_EQ(scheme_goldens({result}, {4}, "again", dir_, kTolerances)[0].against_old.rfind("old golden not comparable (", 0), 0u);
  // A result of another shape than its scheme's is refused as make_golden refuses it.
  EXPECT_THROW(scheme_goldens({result}, {1}, "wrong scheme", dir_, kTolerances), InputError);
}

}  // namespace
}  // namespace rocksph
