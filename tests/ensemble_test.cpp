// Running an ensemble: the runs' files and ensemble.json do not depend on the job count, and a
// second invocation keeps every complete run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "verification/ensemble/ensemble.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;

std::string text_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Ensemble, TheSameBytesWhateverTheJobCountAndResumed) {
  const fs::path dir = fs::temp_directory_path() / ("rocksph_ensemble_run_test." + std::to_string(::getpid()));
  fs::remove_all(dir);
  RunParams base;
  base.geometry.width = 0.006;
  base.geometry.height = 0.012;
  base.numerics.steps = 10;
  const EnsemblePlan plan = plan_ensemble(base, parse_scheme_list("1,4"), {1, 2});
  std::vector<std::string> lines;
  const auto one = run_local_ensemble(plan, dir / "one", 1, nlohmann::json::object(),
                                      [&](const std::string& l) { lines.push_back(l); });
  const auto two = run_local_ensemble(plan, dir / "two", 2, nlohmann::json::object());
  EXPECT_EQ(text_of(dir / "one" / "ensemble.json"), text_of(dir / "two" / "ensemble.json"));
  EXPECT_EQ(one, two);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front(), "4 runs, 0 complete, 4 to do on 1 job(s)");
  EXPECT_NE(lines.back().find("run 4 of 4 done: "), std::string::npos) << lines.back();
  lines.clear();
  run_local_ensemble(plan, dir / "one", 1, nlohmann::json::object(), [&](const std::string& l) { lines.push_back(l); });
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines.front(), "4 runs, 4 complete, 0 to do on 1 job(s)");
  const auto prov = nlohmann::json::parse(text_of(dir / "one" / "provenance.json"));
  EXPECT_EQ(prov["ensemble"]["history"].size(), 1u);
  EXPECT_EQ(prov["ensemble"]["kept"], 4);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rocksph
