// The README's main job as a library call (verification/report/reproduce.hpp), on the small
// specimen: the steps in order, the four schemes written and read back, a missing golden said and
// not compared, the report written; a bad request, or a folder another command holds, refused by
// option before anything is run or made.
#include "verification/report/reproduce.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "verification/documents/output_set.hpp"
#include "small_specimen.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;

class Reproduce : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rocksph_reproduce." + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "no_goldens");
    request_.out = dir_ / "report";
    request_.jobs = 2;
    request_.golden_dir = dir_ / "no_goldens";
    request_.ensemble_seeds = 0;
    request_.base = small_specimen(2020);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string refused(const ReproduceRequest& r) {
    try {
      reproduce_paper(r, {});
    } catch (const InputError& e) {
      return e.field;
    }
    return "";
  }
  fs::path dir_;
  ReproduceRequest request_;
};

TEST_F(Reproduce, RunsTheStepsInOrderAndWritesTheReport) {
  std::vector<std::string> said;
  const ReportInputs in = reproduce_paper(request_, [&](const std::string& line) { said.push_back(line); });
  std::vector<std::string> steps;
  for (const auto& line : said)
    if (line.rfind("step ", 0) == 0) steps.push_back(line.substr(0, 8));
  EXPECT_EQ(steps, (std::vector<std::string>{"step 2/6", "step 3/6", "step 4/6", "step 5/6", "step 6/6"}));
  ASSERT_EQ(in.results.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(in.results[k].scheme, k + 1);
    EXPECT_TRUE(fs::exists(request_.out / "runs" / ("scheme" + std::to_string(k + 1)) / "result.json"));
    // The base went into every run: the small specimen, not the paper's.
    EXPECT_EQ(in.results[k].result.at("parameters").at("geometry").at("width").get<double>(), 0.012);
  }
  EXPECT_FALSE(in.verify.empty());
  EXPECT_FALSE(in.trends.empty());
  EXPECT_TRUE(in.golden.empty());  // no golden in golden_dir: said, not compared
  std::size_t not_compared = 0;
  for (const auto& line : said) not_compared += line.find("not compared") != std::string::npos;
  EXPECT_EQ(not_compared, 4u);
  EXPECT_TRUE(fs::exists(request_.out / "report.md"));
  EXPECT_TRUE(fs::exists(request_.out / "report.html"));
}

TEST_F(Reproduce, ABadRequestIsRefusedBeforeAnythingIsMade) {
  ReproduceRequest r = request_;
  r.jobs = 0;
  EXPECT_EQ(refused(r), "--jobs");
  r = request_;
  r.ensemble_seeds = -1;
  EXPECT_EQ(refused(r), "--ensemble-seeds");
  EXPECT_FALSE(fs::exists(request_.out));
  fs::create_directories(request_.out);
  const OutputLock held(request_.out, "--out");
  EXPECT_EQ(refused(request_), "--out");  // another command holds the folder
  EXPECT_FALSE(fs::exists(request_.out / "runs"));
}

}  // namespace
}  // namespace rocksph
