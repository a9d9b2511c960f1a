// The golden ensemble: what a run contributes (the first AE event and the curve before it), the
// document written and read back, and its validation naming the field.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "solver/run.hpp"
#include "verification/ensemble/ensemble.hpp"
#include "verification/ensemble/golden_ensemble.hpp"
#include "verification/checks/paper.hpp"
#include "verification/documents/result_io.hpp"
#include "small_specimen.hpp"

namespace rocksph {
namespace {

using json = nlohmann::json;

RunParams small_golden_ensemble(std::uint64_t seed, double m) { return small_specimen(seed, m); }

TEST(GoldenEnsemble, AMemberIsTheRunUpToItsFirstEvent) {
  const json r = result_to_json(run_specimen(small_golden_ensemble(3, 5), 1), json::object());
  const EnsembleMember m = member_of_result(r);
  EXPECT_EQ(m.seed, 3u);
  EXPECT_EQ(m.fingerprint, r["summary"]["fingerprint"]);
  ASSERT_FALSE(r["events"].empty());
  long first = r["events"][0]["step"];
  for (const auto& e : r["events"]) first = std::min<long>(first, e["step"]);
  EXPECT_EQ(m.first_ae_step, first);
  ASSERT_FALSE(m.elastic_step.empty());
  EXPECT_LT(m.elastic_step.back(), first);
  // Every curve sample before the first event is in, none after.
  std::size_t before = 0;
  for (const auto& s : r["curve"]["step"]) before += s.get<long>() < first;
  EXPECT_EQ(m.elastic_step.size(), before);
  EXPECT_EQ(m.metrics.size(), metric_table().size());
  EXPECT_EQ(m.metrics[metric_index("peak_stress_MPa")], r["summary"]["peak_stress_MPa"].get<double>());
}

// bless --ensemble as a library call: the four schemes on seeds 1..N over the base, each member the
// summary of its run (run again here alone), the reason and provenance kept; jobs < 1 refused.
TEST(GoldenEnsemble, BlessIsEveryRunSummarised) {
  const std::filesystem::path work =
      std::filesystem::temp_directory_path() / ("rocksph_bless_ensemble." + std::to_string(::getpid()));
  std::filesystem::remove_all(work);
  RunParams base = small_specimen(0);
  base.numerics.steps = 60;
  std::vector<std::string> said;
  const GoldenEnsemble g =
      bless_golden_ensemble(base, 2, work, 2, "a test", [&](const std::string& line) { said.push_back(line); });
  EXPECT_EQ(g.schemes, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(g.seeds, (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(g.reason, "a test");
  EXPECT_FALSE(g.blessed_utc.empty());
  EXPECT_TRUE(g.provenance.is_object() && !g.provenance.empty());
  EXPECT_FALSE(said.empty());
  ASSERT_EQ(g.members.size(), 4u);
  RunParams p = base;
  p.heterogeneity.weibull_m = scheme_shape(4);
  p.heterogeneity.seed = 2;
  const EnsembleMember alone = member_of_result(result_to_json(run_specimen(p, 1), json::object()));
  EXPECT_EQ(g.members[3][1].fingerprint, alone.fingerprint);
  EXPECT_EQ(g.members[3][1].metrics, alone.metrics);
  try {
    bless_golden_ensemble(base, 2, work, 0, "a test", {});
    ADD_FAILURE() << "jobs 0 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "--jobs");
  }
  std::filesystem::remove_all(work);
}

GoldenEnsemble two_by_two() {
  GoldenEnsemble g;
  g.base = small_golden_ensemble(0, 3);
  g.schemes = {1, 4};
  g.seeds = {1, 2};
  g.reason = "test";
  g.blessed_utc = "2026-12-15T00:00:00Z";
  for (double m : {2.5, 5.0}) {
    std::vector<EnsembleMember> list;
    for (std::uint64_t s : g.seeds) list.push_back(member_of_result(result_to_json(run_specimen(small_golden_ensemble(s, m), 1), json::object())));
    g.members.push_back(list);
  }
  return g;
}

TEST(GoldenEnsemble, RoundTrip) {
  const GoldenEnsemble g = two_by_two();
  const json doc = json::parse(golden_ensemble_json(g).dump());
  const GoldenEnsemble back = golden_ensemble_from_json(doc);
  EXPECT_EQ(back.schemes, g.schemes);
  EXPECT_EQ(back.seeds, g.seeds);
  EXPECT_EQ(back.reason, "test");
  ASSERT_EQ(back.members.size(), 2u);
  for (std::size_t s = 0; s < 2; ++s)
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(back.members[s][k].fingerprint, g.members[s][k].fingerprint);
      EXPECT_EQ(back.members[s][k].metrics, g.members[s][k].metrics);  // bitwise, through the JSON text
      EXPECT_EQ(back.members[s][k].elastic_stress_MPa, g.members[s][k].elastic_stress_MPa);
    }
  const std::size_t peak = metric_index("peak_stress_MPa");
  EXPECT_DOUBLE_EQ(golden_mean(back, 1, peak), (g.members[1][0].metrics[peak] + g.members[1][1].metrics[peak]) / 2);
}

void expect_field_golden_ensemble(const json& doc, const std::string& field) {
  try {
    golden_ensemble_from_json(doc);
    ADD_FAILURE() << "accepted; expected an error naming " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, field) << e.what();
  }
}

TEST(GoldenEnsemble, BadDocumentsNameTheirField) {
  const json good = json::parse(golden_ensemble_json(two_by_two()).dump());
  json d = good;
  d["schema"] = "rocksph.golden/1";
  expect_field_golden_ensemble(d, "golden.schema");
  d = good;
  d["runs"]["scheme4"][1]["seed"] = 7;
  expect_field_golden_ensemble(d, "golden.runs.scheme4[1].seed");
  d = good;
  d["runs"]["scheme1"][0]["metrics"].erase("ae_total");
  expect_field_golden_ensemble(d, "golden.runs.scheme1[0].metrics.ae_total");
  d = good;
  d["runs"]["scheme1"].erase(1);
  expect_field_golden_ensemble(d, "golden.runs.scheme1");
  d = good;
  d["runs"].erase("scheme4");
  expect_field_golden_ensemble(d, "golden.runs.scheme4");
  d = good;
  d["seeds"] = {2, 1};
  expect_field_golden_ensemble(d, "golden.seeds[1]");
  d = good;
  d["schemes"] = {4, 1};
  expect_field_golden_ensemble(d, "golden.schemes[1]");
  d = good;
  d["base_parameters"]["geometry"]["dx"] = -1;
  try {
    golden_ensemble_from_json(d);
    ADD_FAILURE() << "accepted a negative dx";
  } catch (const InputError& e) {
    // The field once, then the inner reason.
    EXPECT_EQ(e.field, "golden.base_parameters.geometry.dx");
    EXPECT_EQ(std::string(e.what()), "golden.base_parameters.geometry.dx: " + e.reason);
    EXPECT_EQ(e.reason.find("geometry.dx"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rocksph
