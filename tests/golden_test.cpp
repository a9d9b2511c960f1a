// Golden comparison: identical results pass bit for bit, moved metrics fail by name, curves are
// compared sample by sample on the golden's steps (any other sampling fails first), parameters are compared key by key, and
// each tolerance kind does what reference/tolerances.json says.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <limits>
#include <set>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "solver/params.hpp"
#include "verification/golden/golden.hpp"

namespace rocksph {
namespace {

using nlohmann::json;

// A small result.json ("rocksph.result/1"): the parts the golden comparison reads.
json small_result(double m = 5.0) {
  json r;
  r["schema"] = "rocksph.result/1";
  r["parameters"] = {{"geometry", {{"width", 0.01}, {"height", 0.02}, {"dx", 1e-3}}},
                     {"material", {{"phi0_deg", 30.0}, {"phi1_deg", 5.0}, {"k1", 1.0 / 1.8}, {"k2", 0.5}}},
                     {"heterogeneity", {{"weibull_m", m}, {"weibull_x0", 33e6}, {"seed", 2020}}},
                     {"loading", {{"platen_velocity", 0.2}, {"platen", "frictionless"}}},
                     {"numerics", {{"dt", 1.5e-7}, {"steps", 900}, {"curve_every", 20}, {"ae_bin", 20}}}};
  r["provenance"] = {{"version", "0.1.0"}, {"compiler", "GNU 12.2.0"}, {"cxx_flags", "-O2 -ffp-contract=off"},
                     {"build_type", "Release"}, {"threads", 2}, {"date_utc", "2024-01-01T00:00:00Z"}};
  json curve = {{"step", json::array()}, {"strain", json::array()}, {"stress_MPa", json::array()}};
  json ae = {{"bin_steps", 20}, {"step_end", json::array()}, {"strain", json::array()}, {"events", json::array()},
             {"cumulative", json::array()}};
  double peak = 0;
  int cum = 0;
  for (int k = 20; k <= 900; k += 20) {
    double e = k * 3e-6;
    double s = k <= 600 ? 27470.0 * e * (1 - 0.2 * k / 600.0) : 39.552 * std::exp(-(k - 600) / 200.0);
    peak = std::max(peak, s);
    curve["step"].push_back(k);
    curve["strain"].push_back(e);
    curve["stress_MPa"].push_back(s);
    int ev = k > 400 ? (k % 60 == 0 ? 3 : 1) : 0;
    cum += ev;
    ae["step_end"].push_back(k);
    ae["strain"].push_back(e);
    ae["events"].push_back(ev);
    ae["cumulative"].push_back(cum);
  }
  r["curve"] = curve;
  r["ae"] = ae;
  r["summary"] = {{"peak_stress_MPa", peak}, {"peak_strain", 1.8e-3}, {"peak_step", 600}, {"ae_before_peak", 20},
                  {"ae_total", cum},        {"ae_rate_max", 3},      {"ae_rate_max_strain", 1.26e-3},
                  {"failed_shear", 60},     {"failed_tensile", 2},   {"mode_changes", 1},
                  {"capped_events", 0},     {"capped_particles", 0}, {"final_strain", 2.7e-3},
                  {"fingerprint", "00c0ffee12345678"}};
  r["performance"] = {{"wall_seconds", 0.5}, {"particle_steps_per_second", 1e6}, {"threads", 2}};
  // The rest of a whole result.json (its one validator checks them all): a one-particle lattice.
  r["events"] = json::array({{{"particle", 0}, {"step", 420}, {"strain", 1.26e-3}, {"mode", "shear"}, {"cohesion_MPa", 30.0}}});
  r["lattice"] = {{"nx", 1}, {"ny", 1}, {"dx_mm", 1.0}};
  r["cohesion_MPa"] = {30.0};
  r["final_state"] = json::object();
  for (const char* k : {"x_mm", "y_mm", "ux_mm", "uy_mm", "state", "fail_step", "sxx_MPa", "syy_MPa", "sxy_MPa"})
    r["final_state"][k] = {0};
  return r;
}

json tolerances() {
  return load_json_file(std::filesystem::path(ROCKSPH_SOURCE_DIR) / "reference" / "tolerances.json");
}

const GoldenRow& row(const GoldenComparison& c, const std::string& metric) {
  for (const auto& r : c.rows)
    if (r.metric == metric) return r;
  throw std::runtime_error("no row " + metric);
}

bool moved(const GoldenComparison& c, const std::string& metric) {
  return std::find(c.moved.begin(), c.moved.end(), metric) != c.moved.end();
}

TEST(Golden, ToleranceFileIsValidAndCoversEverySummaryMetric) {
  json t = tolerances();
  ASSERT_NO_THROW(validate_tolerances_json(t));
  std::set<std::string> rules;
  for (const auto& r : t["rules"]) rules.insert(r["metric"].get<std::string>());
  json summary = small_result()["summary"];
  for (auto it = summary.begin(); it != summary.end(); ++it) EXPECT_TRUE(rules.count("summary." + it.key())) << it.key();
  EXPECT_TRUE(rules.count("curve.stress_MPa"));
  EXPECT_TRUE(rules.count("ae.cumulative"));
  for (const auto& r : t["rules"]) {
    if (r["metric"] == "summary.fingerprint") {
      EXPECT_TRUE(r.value("informational", false));
    }
  }
}

TEST(Golden, IdenticalResultPassesBitwiseIdentical) {
  json r = small_result();
  json g = make_golden(r, 4, "first blessing");
  EXPECT_EQ(g["schema"], "rocksph.golden/1");
  EXPECT_EQ(g["scheme"], 4);
  EXPECT_EQ(g["weibull_m"], 5.0);
  EXPECT_EQ(g["fingerprint"], "00c0ffee12345678");
  EXPECT_EQ(g["provenance"]["reason"], "first blessing");
  EXPECT_TRUE(g["provenance"].contains("blessed_utc"));
  GoldenComparison c = compare_to_golden(r, g, tolerances());
  EXPECT_TRUE(c.pass) << format_comparison(c);
  EXPECT_TRUE(c.fingerprints_match);
  EXPECT_TRUE(c.worst.empty());
  std::string text = format_comparison(c);
  EXPECT_NE(text.find("bitwise identical"), std::string::npos) << text;
  EXPECT_NE(text.find("verdict: PASS"), std::string::npos) << text;
  // Another thread count and date change nothing.
  json r2 = r;
  r2["provenance"]["threads"] = 1;
  r2["provenance"]["date_utc"] = "2025-01-01T00:00:00Z";
  r2["performance"]["wall_seconds"] = 9.0;
  EXPECT_TRUE(compare_to_golden(r2, g, tolerances()).pass);
}

TEST(Golden, ChangedPeakStressFailsNamingTheMetric) {
  json r = small_result();
  json g = make_golden(r, 4, "x");
  r["summary"]["peak_stress_MPa"] = r["summary"]["peak_stress_MPa"].get<double>() * (1 + 1e-6);
  r["summary"]["fingerprint"] = "00c0ffee12345679";
  GoldenComparison c = compare_to_golden(r, g, tolerances());
  EXPECT_FALSE(c.pass);
  EXPECT_TRUE(moved(c, "summary.peak_stress_MPa"));
  EXPECT_EQ(c.moved.size(), 1u) << format_comparison(c);  // the fingerprint is informational
  EXPECT_FALSE(c.fingerprints_match);
  std::string text = format_comparison(c);
  EXPECT_NE(text.find("verdict: FAIL: moved beyond tolerance: summary.peak_stress_MPa"), std::string::npos) << text;
  EXPECT_NE(text.find("fingerprint: differs"), std::string::npos) << text;
}

TEST(Golden, FingerprintAloneDiffersButPasses) {
  json r = small_result();
  json g = make_golden(r, 4, "x");
  r["summary"]["fingerprint"] = "ffffffffffffffff";
  GoldenComparison c = compare_to_golden(r, g, tolerances());
  EXPECT_TRUE(c.pass) << format_comparison(c);
  EXPECT_FALSE(c.fingerprints_match);
  EXPECT_TRUE(row(c, "summary.fingerprint").informational);
  EXPECT_NE(format_comparison(c).find("differs"), std::string::npos);
}

TEST(Golden, CurveChangeShowsInWorstPoints) {
  json r = small_result();
  json g = make_golden(r, 4, "x");
  // Post-peak softening changed at three samples; the largest first.
  r["curve"]["stress_MPa"][35] = r["curve"]["stress_MPa"][35].get<double>() - 2.0;
  r["curve"]["stress_MPa"][36] = r["curve"]["stress_MPa"][36].get<double>() - 0.5;
  r["curve"]["stress_MPa"][10] = r["curve"]["stress_MPa"][10].get<double>() + 1e-3;
  GoldenComparison c = compare_to_golden(r, g, tolerances());
  EXPECT_TRUE(moved(c, "curve.stress_MPa"));
  ASSERT_EQ(c.worst.size(), 3u);
  EXPECT_EQ(c.worst[0].step, 720);
  EXPECT_DOUBLE_EQ(c.worst[0].difference, -2.0);
  EXPECT_DOUBLE_EQ(c.worst[0].strain, 720 * 3e-6);
  EXPECT_EQ(c.worst[1].step, 740);
  EXPECT_EQ(c.worst[2].step, 220);
  double peak = g["summary"]["peak_stress_MPa"].get<double>();
  EXPECT_NEAR(row(c, "curve.stress_MPa").difference, 2.0 / peak, 1e-12);
  std::string text = format_comparison(c);
  EXPECT_NE(text.find("worst curve points"), std::string::npos) << text;
  EXPECT_NE(text.find("720"), std::string::npos) << text;
}

// A curve or AE series cut short, with samples missing, added or on other steps fails before any value
// is compared (issue 24: a curve cut to 3 of 11 samples passed on the 3 it had).
TEST(Golden, SeriesNotOnTheGoldensStepsFailBeforeValues) {
  const json g = make_golden(small_result(), 4, "x");
  const auto fails = [&](const json& r, const char* metric, const char* says) {
    const GoldenComparison c = compare_to_golden(r, g, tolerances());
    const GoldenRow& x = row(c, metric);
    EXPECT_FALSE(x.pass) << metric << ": " << says;
    EXPECT_NE(x.note.find("not the golden's samples"), std::string::npos) << x.note;
    EXPECT_NE(x.note.find(says), std::string::npos) << x.note;
  };
  json cut = small_result();
  for (const char* k : {"step", "strain", "stress_MPa"})
    while (cut["curve"][k].size() > 3) cut["curve"][k].erase(cut["curve"][k].size() - 1);
  fails(cut, "curve.stress_MPa", "has 3 samples");
  json extra = small_result();
  extra["curve"]["step"].push_back(extra["curve"]["step"].back().get<int>() + 20);
  extra["curve"]["strain"].push_back(0.01);
  extra["curve"]["stress_MPa"].push_back(1.0);
  fails(extra, "curve.stress_MPa", "samples, the golden");
  json shifted = small_result();
  shifted["curve"]["step"][2] = shifted["curve"]["step"][2].get<int>() + 1;
  fails(shifted, "curve.stress_MPa", "curve.step[2]");
  json ae = small_result();
  for (const char* k : {"step_end", "strain", "events", "cumulative"}) ae["ae"][k].erase(ae["ae"][k].size() - 1);
  fails(ae, "ae.cumulative", "ae.step_end has");
  // The same samples with the same values still pass, bit for bit.
  EXPECT_TRUE(row(compare_to_golden(small_result(), g, tolerances()), "curve.stress_MPa").pass);
}

TEST(Golden, ParameterChangeFailsNamingTheKey) {
  json g = make_golden(small_result(), 4, "x");
  json r = small_result();
  r["parameters"]["material"]["phi1_deg"] = 6.0;
  r["curve"]["stress_MPa"][40] = 20.0;  // and the run moved
  GoldenComparison c = compare_to_golden(r, g, tolerances());
  EXPECT_FALSE(c.pass);
  EXPECT_TRUE(moved(c, "parameters"));
  EXPECT_TRUE(moved(c, "curve.stress_MPa"));
  const GoldenRow& p = row(c, "parameters");
  EXPECT_NE(p.note.find("material.phi1_deg"), std::string::npos) << p.note;
  EXPECT_NE(p.golden.find("material.phi1_deg=5"), std::string::npos) << p.golden;
  EXPECT_NE(p.actual.find("material.phi1_deg=6"), std::string::npos) << p.actual;
  EXPECT_NE(format_comparison(c).find("material.phi1_deg"), std::string::npos);
  // 5 and 5.0 are the same parameter; the seed is a parameter; a key one side leaves out is its
  // default; parameters that are none of the table's are refused naming the field.
  json r2 = small_result();
  r2["parameters"]["material"]["phi1_deg"] = 5;
  EXPECT_TRUE(compare_to_golden(r2, g, tolerances()).pass);
  r2["parameters"]["heterogeneity"]["seed"] = 7;
  EXPECT_TRUE(moved(compare_to_golden(r2, g, tolerances()), "parameters"));
  json r3 = small_result();
  r3["parameters"]["loading"]["contact"] = "bilateral";  // the default, written out
  EXPECT_TRUE(compare_to_golden(r3, g, tolerances()).pass);
  r3["parameters"]["loading"]["contact"] = "unilateral";
  const GoldenComparison u = compare_to_golden(r3, g, tolerances());
  EXPECT_EQ(row(u, "parameters").golden, "loading.contact=bilateral");
  EXPECT_EQ(row(u, "parameters").actual, "loading.contact=unilateral");
  json r4 = small_result();
  r4["parameters"]["numerics"]["steps"] = 900.5;
  try {
    compare_to_golden(r4, g, tolerances());
    ADD_FAILURE() << "a fractional step count was compared";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "result.parameters.numerics.steps");
  }
}

TEST(Golden, ProvenanceDifferenceIsInformational) {
  json g = make_golden(small_result(), 4, "x");
  json r = small_result();
  r["provenance"]["cxx_flags"] = "-O0 -ffp-contract=off";
  GoldenComparison c = compare_to_golden(r, g, tolerances());
  EXPECT_TRUE(c.pass);
  EXPECT_FALSE(row(c, "provenance").pass);
  EXPECT_TRUE(row(c, "provenance").informational);
  EXPECT_NE(row(c, "provenance").note.find("cxx_flags"), std::string::npos);
}

json one_rule(const std::string& metric, const std::string& kind, double value, double floor) {
  return {{"schema", "rocksph.tolerances/1"},
          {"rules", {{{"metric", metric}, {"kind", kind}, {"value", value}, {"floor", floor}, {"why", "test"}}}}};
}

bool passes(const std::string& metric, const std::string& kind, double value, double floor, const json& golden_value,
            const json& actual_value) {
  json r = small_result();
  json g = make_golden(r, 4, "x");
  const auto dot = metric.find('.');
  g[metric.substr(0, dot)][metric.substr(dot + 1)] = golden_value;
  r[metric.substr(0, dot)][metric.substr(dot + 1)] = actual_value;
  return row(compare_to_golden(r, g, one_rule(metric, kind, value, floor)), metric).pass;
}

TEST(Golden, ToleranceKinds) {
  // exact
  EXPECT_TRUE(passes("summary.peak_stress_MPa", "exact", 0, 0, 40.0, 40.0));
  EXPECT_FALSE(passes("summary.peak_stress_MPa", "exact", 0, 0, 40.0, std::nextafter(40.0, 41.0)));
  EXPECT_FALSE(passes("summary.fingerprint", "exact", 0, 0, "00000000000000aa", "00000000000000bb"));
  // absolute
  EXPECT_TRUE(passes("summary.ae_total", "absolute", 2, 0, 100, 102));
  EXPECT_FALSE(passes("summary.ae_total", "absolute", 2, 0, 100, 103));
  EXPECT_TRUE(passes("summary.ae_total", "absolute", 0, 0, 100, 100));
  EXPECT_FALSE(passes("summary.ae_total", "absolute", 0, 0, 100, 101));
  // relative: of |golden|, or of the floor when the golden is smaller
  EXPECT_TRUE(passes("summary.peak_stress_MPa", "relative", 1e-3, 1, 40.0, 40.039));
  EXPECT_FALSE(passes("summary.peak_stress_MPa", "relative", 1e-3, 1, 40.0, 40.041));
  EXPECT_TRUE(passes("summary.peak_stress_MPa", "relative", 1e-3, 1, 0.0, 9e-4));
  EXPECT_FALSE(passes("summary.peak_stress_MPa", "relative", 1e-3, 1, 0.0, 1.1e-3));
  // relative with a zero floor: a golden of 0 admits only 0
  EXPECT_TRUE(passes("summary.capped_events", "relative", 1e-3, 0, 0, 0));
  EXPECT_FALSE(passes("summary.capped_events", "relative", 1e-3, 0, 0, 1));
  EXPECT_TRUE(passes("summary.capped_events", "relative", 1e-3, 0, 10000, 10010));
  EXPECT_FALSE(passes("summary.capped_events", "relative", 1e-3, 0, 10000, 10011));
  // not finite never passes
  EXPECT_FALSE(passes("summary.peak_stress_MPa", "absolute", 1e300, 0, 40.0, std::numeric_limits<double>::quiet_NaN()));
  // curve: max |Δ| relative to the golden peak (AE: to the final AE), with a floor
  {
    json r = small_result();
    json g = make_golden(r, 4, "x");
    double peak = g["summary"]["peak_stress_MPa"].get<double>();
    r["curve"]["stress_MPa"][20] = r["curve"]["stress_MPa"][20].get<double>() + 0.01 * peak;
    EXPECT_TRUE(row(compare_to_golden(r, g, one_rule("curve.stress_MPa", "curve", 0.0101, 1)), "curve.stress_MPa").pass);
    EXPECT_FALSE(row(compare_to_golden(r, g, one_rule("curve.stress_MPa", "curve", 0.0099, 1)), "curve.stress_MPa").pass);
    json r2 = small_result();
    r2["ae"]["cumulative"][30] = r2["ae"]["cumulative"][30].get<int>() + 1;
    double total = g["summary"]["ae_total"].get<double>();
    EXPECT_TRUE(row(compare_to_golden(r2, g, one_rule("ae.cumulative", "curve", 1.0 / total, 1)), "ae.cumulative").pass);
    EXPECT_FALSE(row(compare_to_golden(r2, g, one_rule("ae.cumulative", "curve", 0.99 / total, 1)), "ae.cumulative").pass);
    EXPECT_FALSE(row(compare_to_golden(r2, g, tolerances()), "ae.cumulative").pass);
  }
}

TEST(Golden, SummaryMetricWithoutRuleIsComparedExactly) {
  json r = small_result();
  r["summary"]["new_metric"] = 1.5;
  json g = make_golden(r, 4, "x");
  r["summary"]["new_metric"] = 1.5000001;
  GoldenComparison c = compare_to_golden(r, g, tolerances());
  EXPECT_TRUE(moved(c, "summary.new_metric"));
  EXPECT_NE(row(c, "summary.new_metric").note.find("no rule"), std::string::npos);
}

TEST(Golden, MalformedInputNamesTheField) {
  json r = small_result();
  json g = make_golden(r, 4, "x");
  json bad = r;
  bad["schema"] = "rocksph.result/0";
  try {
    compare_to_golden(bad, g, tolerances());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "result.schema");
  }
  json bad_g = g;
  bad_g["curve"].erase("stress_MPa");
  try {
    compare_to_golden(r, bad_g, tolerances());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "golden.curve.stress_MPa");
  }
  json bad_t = tolerances();
  bad_t["rules"][0]["kind"] = "roughly";
  try {
    compare_to_golden(r, g, bad_t);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "tolerances.rules[0].kind");
  }
  json no_why = one_rule("summary.ae_total", "absolute", 1, 0);
  no_why["rules"][0].erase("why");
  EXPECT_THROW(validate_tolerances_json(no_why), InputError);
  EXPECT_THROW(make_golden(r, 1, "x"), InputError);   // m = 5 is scheme 4, not 1
  EXPECT_THROW(make_golden(r, 4, "  "), InputError);  // no reason
}

TEST(Golden, ANullMetricIsRefusedOnEitherSideNamingIt) {
  // A NaN metric is written as null. result.json's one validator refuses it on either side, as
  // read_result does (compare once reported it as a moved row while the ensemble refused the run).
  // A NaN held in memory never passes (ToleranceKinds).
  json r = small_result();
  const json g = make_golden(r, 4, "x");
  r["summary"]["peak_strain"] = nullptr;
  json bad_golden = g;
  bad_golden["summary"]["peak_strain"] = nullptr;
  for (const auto& [result, golden, field] : {std::tuple{r, g, "result.summary.peak_strain"},
                                              std::tuple{small_result(), bad_golden, "golden.summary.peak_strain"}}) {
    try {
      compare_to_golden(result, golden, tolerances());
      ADD_FAILURE() << "a null metric was compared";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field, field);
      EXPECT_EQ(e.reason, "must be a number, not null");
    }
  }
}

TEST(Golden, AMetricOnOneSideOnlyNeverPasses) {
  // The later metrics are optional in a document (results from before them still read), so a result
  // may lack one its golden has: that row fails, saying so.
  json r = small_result();
  r["summary"]["ae_clusters"] = 12;
  const json g = make_golden(r, 4, "x");
  json lacking = r;
  lacking["summary"].erase("ae_clusters");
  GoldenComparison c = compare_to_golden(lacking, g, tolerances());
  EXPECT_TRUE(moved(c, "summary.ae_clusters")) << format_comparison(c);
  EXPECT_EQ(row(c, "summary.ae_clusters").note.rfind("missing in the result", 0), 0u) << row(c, "summary.ae_clusters").note;
}

TEST(Golden, AnEmptyRuleSetIsRefused) {
  json r = small_result();
  json g = make_golden(r, 4, "x");
  json t = tolerances();
  t["rules"] = json::array();
  EXPECT_THROW(validate_tolerances_json(t), InputError);
  try {
    compare_to_golden(r, g, t);
    ADD_FAILURE() << "an empty rule set passed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "tolerances.rules");
  }
}

TEST(Golden, AStepBeyondTheIntsIsRefusedNamingTheSample) {
  // Found by fuzzing (tests/fuzz/corpus/result/steps_beyond_int.seq): a result and a golden sampled at
  // steps up to 6e302 that differ made the worst-point report convert the step to int (undefined).
  json r = small_result();
  json g = make_golden(r, 4, "x");
  for (json* doc : {&r, &g})
    for (auto& s : (*doc)["curve"]["step"]) s = s.get<double>() * 1e300;
  for (auto& s : g["curve"]["stress_MPa"]) s = s.get<double>() + 1;
  try {
    compare_to_golden(r, g, tolerances());
    ADD_FAILURE() << "steps of 1e300 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "result.curve.step[0]");
    EXPECT_NE(std::string(e.what()).find("[0, 2147483647]"), std::string::npos) << e.what();
  }
  json a = small_result();
  a["ae"]["step_end"][3] = -1;
  EXPECT_THROW(validate_result_json(a), InputError);
  a["ae"]["step_end"][3] = 2147483648.0;
  EXPECT_THROW(validate_result_json(a), InputError);
  json ok = small_result();
  ok["curve"]["step"].back() = 2147483647;  // the largest int step is still a step
  EXPECT_NO_THROW(validate_result_json(ok));
}

}  // namespace
}  // namespace rocksph
