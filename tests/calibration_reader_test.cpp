// The committed calibration read into types (verification/gate/calibration_reader.hpp): a small
// document read back number for number, a metric without numbers read as not calibrated, and each
// malformed part refused naming its field.
#include "verification/gate/calibration_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "refused_field.hpp"

namespace rocksph {
namespace {

using json = nlohmann::json;

json small_calibration() {
  return json::parse(R"({
    "schema": "rocksph.gate_calibration/1",
    "pool": {"golden_seeds": 24, "perturbed_seeds": 16, "perturbed_runs": 256, "schemes": [1, 4],
             "decorrelated": {"share": 0.9}},
    "chaos_vs_heterogeneity": {"per_scheme": {
      "scheme1": {"peak_stress_MPa": {"field_sd_percent": 2.8, "chaos_sd_percent": 0.97}},
      "scheme4": {"peak_stress_MPa": {"field_sd_percent": 3.0, "chaos_sd_percent": null}}}},
    "minimal_detectable_effect": {"per_size": {"8": {
      "scheme1": {"peak_stress_MPa": {"percent": 1.4}}, "scheme4": {"peak_stress_MPa": {"percent": 0.4}}}}},
    "null": {"per_size": {"8": {
      "changed": {"count": 2, "trials": 40, "rate": 0.05, "ci95": [0.006, 0.17]},
      "equivalent": {"count": 30, "trials": 40, "rate": 0.75, "ci95": [0.59, 0.87]},
      "inconclusive": {"count": 8, "trials": 40, "rate": 0.2, "ci95": [0.09, 0.36]},
      "mean_seeds_used": 8}}},
    "power": {"changes": [{"name": "phi1_6", "parameter": "material.phi1_deg", "value": 6.0, "relative_change": 0.2,
                           "effect": {"scheme1": {"peak_stress_MPa": {"percent": 1.5}}},
                           "per_size": {"8": {"changed": {"count": 40, "trials": 40, "rate": 1.0, "ci95": [0.91, 1.0]}}}}]},
    "settings": {"alpha": 0.05}
  })");
}

std::string field_of(const json& doc) { return refused_field([&] { calibration_from_json(doc); }); }

TEST(CalibrationReader, ReadsEveryPartBack) {
  const Calibration c = calibration_from_json(small_calibration());
  EXPECT_EQ(c.golden_seeds, 24);
  EXPECT_EQ(c.schemes, (std::vector<int>{1, 4}));
  EXPECT_DOUBLE_EQ(c.decorrelated_share, 0.9);
  ASSERT_EQ(c.null.size(), 1u);
  EXPECT_EQ(c.null[0].changed.count, 2);
  EXPECT_DOUBLE_EQ(c.null[0].changed.rate, 0.05);
  ASSERT_EQ(c.power.size(), 1u);
  EXPECT_EQ(c.power[0].parameter, "material.phi1_deg");
  EXPECT_DOUBLE_EQ(c.power[0].peak_effect_percent.at("scheme1"), 1.5);
  EXPECT_EQ(c.power[0].detected.at(0).second.count, 40);
  EXPECT_DOUBLE_EQ(c.spread_of("scheme1", "peak_stress_MPa")->chaos_sd_percent, 0.97);
  EXPECT_TRUE(std::isnan(c.spread_of("scheme4", "peak_stress_MPa")->chaos_sd_percent));  // null: not measured
  EXPECT_DOUBLE_EQ(*c.worst_detectable(0, "peak_stress_MPa"), 1.4);
  EXPECT_FALSE(c.gate_seconds.has_value());
}

TEST(CalibrationReader, AMetricWithoutNumbersIsNotCalibrated) {
  const Calibration c = calibration_from_json(small_calibration());
  EXPECT_FALSE(c.spread_of("scheme1", "residual_ratio").has_value());
  EXPECT_FALSE(c.spread_of("scheme2", "peak_stress_MPa").has_value());
  EXPECT_FALSE(c.worst_detectable(0, "residual_ratio").has_value());
}

TEST(CalibrationReader, EachMalformedPartIsRefusedByField) {
  json d = small_calibration();
  d["schema"] = "rocksph.gate/1";
  EXPECT_EQ(field_of(d), "gate_calibration.schema");
  d = small_calibration();
  d.erase("pool");
  EXPECT_EQ(field_of(d), "gate_calibration.pool");
  d = small_calibration();
  d["null"]["per_size"] = json::object();
  EXPECT_EQ(field_of(d), "gate_calibration.null.per_size");
  d = small_calibration();
  d["null"]["per_size"]["8"]["changed"]["count"] = 41;  // more than its trials
  EXPECT_EQ(field_of(d), "gate_calibration.null.per_size.8.changed");
  d = small_calibration();
  d["null"]["per_size"]["8"]["changed"]["ci95"] = {0.2, 0.3};  // the rate outside its interval
  EXPECT_EQ(field_of(d), "gate_calibration.null.per_size.8.changed");
  d = small_calibration();
  d["power"]["changes"][0]["value"] = "six";
  EXPECT_EQ(field_of(d), "gate_calibration.power.changes[0].value");
  d = small_calibration();
  d["chaos_vs_heterogeneity"]["per_scheme"]["scheme1"]["peak_stress_MPa"]["field_sd_percent"] = "x";
  EXPECT_EQ(field_of(d), "gate_calibration.chaos_vs_heterogeneity.per_scheme.scheme1.peak_stress_MPa.field_sd_percent");
  d = small_calibration();
  d["cost"] = {{"measured_gate_16_seeds", {{"jobs", 2}}}};
  EXPECT_EQ(field_of(d), "gate_calibration.cost.measured_gate_16_seeds.wall_seconds");
}

}  // namespace
}  // namespace rocksph
