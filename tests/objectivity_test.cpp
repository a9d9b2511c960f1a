// The objectivity verdicts from convergence documents (verification/convergence/objectivity.cpp):
// a verdict per rule, path, scheme and named quantity; the negative control passes when the paper's
// AE count per area grows under refinement and fails, saying the study has no power, when it does
// not; verdicts that differ between the rules are listed; bad documents are refused by --study.
#include "verification/convergence/objectivity.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "refused_field.hpp"
#include "solver/failure_rule.hpp"
#include "verification/convergence/convergence.hpp"
#include "verification/documents/config.hpp"

namespace rocksph {
namespace {

using ojson = nlohmann::ordered_json;

// A study of one rule: scheme 4 over dx = 2, 1, 0.5 mm and three seeds; sigma_c converging to 40
// MPa on both paths, the AE count per area growing by `ae_growth` per halving.
ojson study(const char* rule, double ae_growth, std::vector<double> dxs = {2.0, 1.0, 0.5}) {
  FailureScheme s;
  s.scheme = 4;
  s.m = 5;
  for (double dx : dxs) {
    FailureLevel l;
    l.dx = dx * 1e-3;
    for (int k = 0; k < 3; ++k) {
      FailureValues v;
      v.peak_MPa = 40 + 0.2 * dx * dx + 0.1 * k;
      v.ae_total_per_cm2 = 10 * std::pow(ae_growth, std::log2(2 / dx)) + k;
      l.seeds.push_back(static_cast<std::uint64_t>(k + 1));
      l.runs.push_back(v);
    }
    s.levels.push_back(l);
  }
  RunParams base;
  base.material.rule = parse_failure_rule(rule);
  ojson doc = {{"schema", convergence_schema},
               {"settings", {{"base_parameters", params_to_json(base)}}},
               {"failure", failure_study_json({s})},
               {"failure_fixed_h", {{"h_mm", 2.4}, {"schemes", failure_study_json({s}, false)}}}};
  return doc;
}

const ojson& verdict(const ojson& doc, std::size_t rule, const char* path, const char* quantity) {
  for (const auto& p : doc["rules"][rule]["paths"])
    if (p["path"] == path)
      for (const auto& q : p["schemes"][0]["quantities"])
        if (q["quantity"] == quantity) return q;
  throw std::logic_error("no verdict");
}

TEST(Objectivity, AVerdictPerRulePathAndQuantityWithThePaperAsTheControl) {
  const ojson doc = objectivity_document({{"paper.json", study("shu2020", 3.0)}, {"band.json", study("crack_band", 1.0)}});
  EXPECT_EQ(doc["schema"], objectivity_schema);
  ASSERT_EQ(doc["rules"].size(), 2u);
  EXPECT_EQ(doc["rules"][0]["rule"], "shu2020");
  EXPECT_EQ(doc["rules"][1]["rule"], "crack_band");
  EXPECT_EQ(doc["rules"][0]["paths"].size(), 2u);
  EXPECT_EQ(doc["rules"][0]["paths"][0]["schemes"][0]["quantities"].size(), objectivity_quantities().size());
  EXPECT_TRUE(verdict(doc, 0, "fixed h/dx", "peak_stress")["objective"].get<bool>());
  EXPECT_FALSE(verdict(doc, 0, "fixed h/dx", "ae_total_per_cm2")["objective"].get<bool>());
  EXPECT_TRUE(verdict(doc, 1, "fixed h", "ae_total_per_cm2")["objective"].get<bool>());
  EXPECT_EQ(doc["negative_control"]["passed"], true);
  // The AE count is where the rules differ, on both paths.
  ASSERT_EQ(doc["verdicts_that_differ"].size(), 2u);
  EXPECT_EQ(doc["verdicts_that_differ"][0]["quantity"], "ae_total_per_cm2");
  EXPECT_NE(doc["power"].get<std::string>().find("tells them apart"), std::string::npos);
}

TEST(Objectivity, AControlThatFindsThePaperObjectiveSaysTheStudyHasNoPower) {
  const ojson doc = objectivity_document({{"paper.json", study("shu2020", 1.0)}, {"band.json", study("crack_band", 1.0)}});
  EXPECT_EQ(doc["negative_control"]["passed"], false);
  EXPECT_NE(doc["negative_control"]["statement"].get<std::string>().find("FAILED"), std::string::npos);
  EXPECT_TRUE(doc["verdicts_that_differ"].empty());
  EXPECT_NE(doc["power"].get<std::string>().find("cannot tell the rules apart"), std::string::npos);
  // Without the paper's rule there is no control to run.
  const ojson alone = objectivity_document({{"band.json", study("crack_band", 1.0)}});
  EXPECT_TRUE(alone["negative_control"]["passed"].is_null());
}

// A study with a finer level than the other is judged on the levels both have: the paper's 0.25 mm
// is left out, and its verdicts are those of 2, 1 and 0.5 mm.
TEST(Objectivity, TheRulesAreJudgedOnTheLevelsEveryStudyHas) {
  const ojson four = study("shu2020", 3.0, {2.0, 1.0, 0.5, 0.25});
  const ojson doc = objectivity_document({{"paper.json", four}, {"band.json", study("crack_band", 1.0)}});
  const std::vector<double> common = {2.0, 1.0, 0.5};
  EXPECT_EQ(doc["rules"][0]["paths"][0]["dx_mm"].get<std::vector<double>>(), common);
  EXPECT_EQ(verdict(doc, 0, "fixed h/dx", "peak_stress")["levels"].size(), 3u);
  const ojson alone = objectivity_document({{"paper.json", four}});
  EXPECT_EQ(verdict(alone, 0, "fixed h/dx", "peak_stress")["levels"].size(), 4u);
}

TEST(Objectivity, BadStudiesAreRefusedByStudy) {
  EXPECT_EQ(refused_field([] { objectivity_document({{"a.json", study("shu2020", 3)}, {"b.json", study("shu2020", 3)}}); }), "--study");
  EXPECT_EQ(refused_field([] { objectivity_document({{"r.json", ojson{{"schema", "rocksph.result/1"}}}}); }), "--study");
  ojson no_failure = study("shu2020", 3);
  no_failure["failure"] = ojson::array();
  EXPECT_EQ(refused_field([&] { objectivity_document({{"e.json", no_failure}}); }), "--study");
  ojson lacking = study("shu2020", 3);
  lacking["failure"][0]["quantities"].erase(0);
  EXPECT_EQ(refused_field([&] { objectivity_document({{"l.json", lacking}}); }), "--study");
}

}  // namespace
}  // namespace rocksph
