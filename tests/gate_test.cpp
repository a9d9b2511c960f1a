// The gate's judgement on synthetic paired samples: identical runs (and what identical needs), shifts
// of the peak beyond, across and within the margin, chaos inside the margins, a moved elastic layer;
// the margins file's validation; the exit statuses.
#include <gtest/gtest.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <memory>
#include <string>
#include <vector>

#include "verification/ensemble/ensemble.hpp"
#include "verification/gate/gate.hpp"

namespace rocksph {
namespace {

using json = nlohmann::json;

json margins_doc() {
  return json::parse(R"({"schema": "rocksph.gate/1", "alpha": 0.05,
    "elastic": {"tolerance": 1e-4, "why": "test"},
    "margins": [
      {"metric": "peak_stress_MPa", "kind": "relative", "value": 0.01, "why": "test"},
      {"metric": "ae_total", "kind": "relative", "value": 0.05, "why": "test"},
      {"metric": "band_outside_share", "kind": "absolute", "value": 0.05, "why": "test"}]})");
}

// A member with every metric of metric_table() at `base` (peak 40 MPa) plus noise, and an
// elastic curve of 10 samples rising to 20 MPa.
EnsembleMember member(std::uint64_t seed, double peak, double ae, double share, double elastic_scale = 1.0) {
  EnsembleMember m;
  m.seed = seed;
  m.fingerprint = "fp" + std::to_string(seed) + "-" + std::to_string(peak) + "-" + std::to_string(ae);
  m.metrics.assign(metric_table().size(), 1.0);
  m.metrics[metric_index("peak_stress_MPa")] = peak;
  m.metrics[metric_index("ae_total")] = ae;
  m.metrics[metric_index("band_outside_share")] = share;
  m.first_ae_step = 200;
  for (int k = 0; k < 10; ++k) {
    m.elastic_step.push_back(20 * k);
    m.elastic_stress_MPa.push_back(2.0 * k * elastic_scale);
  }
  return m;
}

class GateJudge : public ::testing::Test {
 protected:
  // 16 fields: the golden side; chaos is a seeded normal noise of sd 0.1 MPa, 10 events, 0.01.
  void SetUp() override {
    std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> r(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
    gsl_rng_set(r.get(), 20201215);
    for (std::uint64_t s = 1; s <= 16; ++s) {
      field_peak.push_back(40 + gsl_ran_gaussian(r.get(), 2.0));  // field-to-field spread
      golden.push_back(member(s, field_peak.back(), 700, 0.3));
    }
    for (std::uint64_t s = 1; s <= 16; ++s)
      chaos.push_back({gsl_ran_gaussian(r.get(), 0.1), gsl_ran_gaussian(r.get(), 10), gsl_ran_gaussian(r.get(), 0.01)});
    settings = gate_settings_from_json(margins_doc());
  }
  std::vector<SchemeSample> sample(const std::vector<EnsembleMember>& candidate) const {
    SchemeSample s;
    s.scheme = 4;
    for (std::size_t i = 0; i < golden.size(); ++i) {
      s.reference.push_back(&golden[i]);
      s.candidate.push_back(&candidate[i]);
    }
    s.scale.assign(metric_table().size(), 1.0);
    s.scale[metric_index("peak_stress_MPa")] = 40, s.scale[metric_index("ae_total")] = 700;
    s.scale[metric_index("band_outside_share")] = 0.3;
    return {s};
  }
  std::vector<double> field_peak;
  std::vector<EnsembleMember> golden;
  std::vector<std::vector<double>> chaos;
  GateSettings settings;
};

TEST_F(GateJudge, TheSameRunsAreIdentical) {
  const GateLook l = judge_gate(sample(golden), settings, 0.05);
  EXPECT_TRUE(l.runs_identical);
  EXPECT_EQ(l.overall, CellVerdict::identical);
  EXPECT_EQ(l.elastic.at(0).verdict, CellVerdict::identical);
  EXPECT_EQ(gate_exit_status(l.overall, false), 0);
  EXPECT_EQ(gate_exit_status(l.overall, true), 1);
}

TEST_F(GateJudge, ChaosInsideTheMarginsIsEquivalent) {
  std::vector<EnsembleMember> c;
  for (std::size_t i = 0; i < golden.size(); ++i)
    c.push_back(member(i + 1, field_peak[i] + chaos[i][0], 700 + chaos[i][1], 0.3 + chaos[i][2], 1 + 1e-6));
  const GateLook l = judge_gate(sample(c), settings, 0.05);
  EXPECT_FALSE(l.runs_identical);
  EXPECT_EQ(l.elastic.at(0).verdict, CellVerdict::equivalent);
  EXPECT_LT(l.elastic.at(0).max_difference, 1e-5);
  for (const auto& cell : l.cells) EXPECT_EQ(cell.verdict, CellVerdict::equivalent) << cell.metric;
  EXPECT_EQ(l.overall, CellVerdict::equivalent);
  EXPECT_EQ(gate_exit_status(l.overall, false), 0);
}

TEST_F(GateJudge, TheSameFinalStateWithAnotherRecordIsNotIdentical) {
  // A change to what is recorded (here the AE count) that leaves the final state alone: the
  // fingerprints agree, the runs do not (issue 23).
  std::vector<EnsembleMember> c = golden;
  c[3].metrics[metric_index("ae_total")] += 1;
  const GateLook l = judge_gate(sample(c), settings, 0.05);
  EXPECT_FALSE(l.runs_identical);
  EXPECT_NE(l.overall, CellVerdict::identical);
  c = golden;
  c[5].elastic_stress_MPa[4] += 1e-9;
  EXPECT_FALSE(judge_gate(sample(c), settings, 0.05).runs_identical);
}

// The peak shifted by `relative` of itself, the rest chaos only.
std::vector<EnsembleMember> shifted(const std::vector<double>& field, const std::vector<std::vector<double>>& chaos,
                                    double relative) {
  std::vector<EnsembleMember> c;
  for (std::size_t i = 0; i < field.size(); ++i)
    c.push_back(member(i + 1, field[i] * (1 + relative) + chaos[i][0], 700 + chaos[i][1], 0.3 + chaos[i][2]));
  return c;
}

TEST_F(GateJudge, AShiftOfThePeakBeyondItsMarginIsNamed) {
  // +4% of the peak against a 1% margin (phi1 = 6 deg on scheme 4 moved it by about that).
  const GateLook l = judge_gate(sample(shifted(field_peak, chaos, 0.04)), settings, 0.05);
  EXPECT_EQ(l.overall, CellVerdict::beyond_margin);
  ASSERT_EQ(l.cells.size(), 3u);
  EXPECT_EQ(l.cells[0].metric, "peak_stress_MPa");
  EXPECT_EQ(l.cells[0].verdict, CellVerdict::beyond_margin);
  EXPECT_GT(l.cells[0].test.ci_lo, l.cells[0].test.margin);
  EXPECT_NEAR(l.cells[0].test.mean, 0.04 * (l.cells[0].reference_mean), 0.1);
  EXPECT_EQ(l.cells[1].verdict, CellVerdict::equivalent);
  EXPECT_EQ(gate_exit_status(l.overall, false), 1);
  EXPECT_EQ(gate_exit_status(l.overall, true), 0);
}

TEST_F(GateJudge, AShiftAtTheMarginIsChangedWithItsSizeUnresolved) {
  // +1% of the peak, the margin itself: detected, its interval across the margin.
  const GateLook l = judge_gate(sample(shifted(field_peak, chaos, 0.01)), settings, 0.05);
  EXPECT_EQ(l.cells[0].verdict, CellVerdict::changed);
  EXPECT_LT(l.cells[0].test.ci_lo, l.cells[0].test.margin);
  EXPECT_GT(l.cells[0].test.ci_hi, l.cells[0].test.margin);
  EXPECT_EQ(l.overall, CellVerdict::changed);
  EXPECT_EQ(gate_exit_status(l.overall, false), 1);
}

TEST_F(GateJudge, ADetectedShiftInsideTheMarginIsShiftedWithinIt) {
  // +0.4% of the peak: 0.16 MPa against a paired SD of about 0.14 over 16 seeds, detected, and inside
  // the 1% margin. It is listed, not hidden under "equivalent" (issue 23), and it passes a gate that
  // expects nothing to matter.
  const GateLook l = judge_gate(sample(shifted(field_peak, chaos, 0.004)), settings, 0.05);
  EXPECT_EQ(l.cells[0].verdict, CellVerdict::shifted_within_margin);
  EXPECT_EQ(l.overall, CellVerdict::shifted_within_margin);
  EXPECT_EQ(gate_exit_status(l.overall, false), 0);
  EXPECT_EQ(gate_exit_status(l.overall, true), 0);
}

TEST_F(GateJudge, AMovedElasticLayerIsBeyondItsTolerance) {
  // Young's modulus 0.1% higher: the curve before the first AE event 0.1% higher, past 1e-4 of the peak.
  std::vector<EnsembleMember> c;
  for (std::size_t i = 0; i < golden.size(); ++i)
    c.push_back(member(i + 1, field_peak[i] + chaos[i][0], 700 + chaos[i][1], 0.3 + chaos[i][2], 1.001));
  const GateLook l = judge_gate(sample(c), settings, 0.05);
  EXPECT_EQ(l.elastic.at(0).verdict, CellVerdict::beyond_margin);
  EXPECT_EQ(l.overall, CellVerdict::beyond_margin);
}

TEST_F(GateJudge, TooFewSeedsAreInconclusive) {
  std::vector<EnsembleMember> c;
  for (std::size_t i = 0; i < golden.size(); ++i)
    c.push_back(member(i + 1, field_peak[i] + 20 * chaos[i][0], 700 + 20 * chaos[i][1], 0.3 + chaos[i][2]));
  auto s = sample(c);
  s[0].reference.resize(3);
  s[0].candidate.resize(3);
  const GateLook l = judge_gate(s, settings, 0.05);
  EXPECT_EQ(l.seeds, 3u);
  EXPECT_EQ(l.overall, CellVerdict::inconclusive);
  EXPECT_EQ(gate_exit_status(l.overall, false), 3);
}

TEST(GateSettings, ReadsTheCommittedMargins) {
  const GateSettings s = gate_settings_from_json(margins_doc());
  ASSERT_EQ(s.margins.size(), 3u);
  EXPECT_EQ(s.margins[1].metric, "ae_total");
  EXPECT_EQ(s.margins[1].index, 3u);
  EXPECT_TRUE(s.margins[1].relative);
  EXPECT_FALSE(s.margins[2].relative);
  EXPECT_EQ(s.elastic_tolerance, 1e-4);
}

void expect_field(json doc, const std::string& field) {
  try {
    gate_settings_from_json(doc);
    ADD_FAILURE() << "accepted; expected an error naming " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, field) << e.what();
  }
}

TEST(GateSettings, BadMarginsNameTheirField) {
  json d = margins_doc();
  d["margins"][0]["metric"] = "peak_stres_MPa";
  expect_field(d, "margins[0].metric");
  d = margins_doc();
  d["margins"][2]["value"] = 0;
  expect_field(d, "margins[2].value");
  d = margins_doc();
  d["margins"][1]["value"] = -0.05;
  expect_field(d, "margins[1].value");
  d = margins_doc();
  d["margins"][1]["metric"] = "peak_stress_MPa";
  expect_field(d, "margins[1].metric");
  d = margins_doc();
  d["margins"][0]["kind"] = "percent";
  expect_field(d, "margins[0].kind");
  d = margins_doc();
  d["margins"][0].erase("why");
  expect_field(d, "margins[0].why");
  d = margins_doc();
  d["elastic"]["tolerance"] = -1;
  expect_field(d, "elastic.tolerance");
  d = margins_doc();
  d["margins"] = json::array();
  expect_field(d, "margins");
  d = margins_doc();
  d["schema"] = "rocksph.tolerances/1";
  expect_field(d, "schema");
  d = margins_doc();
  d["alpha"] = 0.5;  // a test at 0.5 would fail half of the unchanged builds
  expect_field(d, "gate.alpha");
}


}  // namespace
}  // namespace rocksph
