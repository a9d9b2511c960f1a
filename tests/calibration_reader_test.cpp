// The committed calibration read into types (verification/gate/calibration_reader.hpp): a document
// calibrate_gate wrote on a synthetic pool read back number for number, a metric without numbers read
// as not calibrated, and each malformed part refused naming its field.
#include "verification/gate/calibration_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "refused_field.hpp"
#include "synthetic_calibration.hpp"

namespace rocksph {
namespace {

using json = nlohmann::json;

const json& small_calibration() {
  static const json doc = synthetic_calibration();
  return doc;
}

std::string field_of(const json& doc) { return refused_field([&] { calibration_from_json(doc); }); }

TEST(CalibrationReader, ReadsEveryPartBack) {
  const json& d = small_calibration();
  const Calibration c = calibration_from_json(d);
  EXPECT_EQ(c.seeds, 8);
  EXPECT_EQ(c.independent_gates, 8);
  ASSERT_EQ(c.families.size(), 4u);
  EXPECT_EQ(c.families[0].name, "density");
  EXPECT_EQ(c.families[0].gates, 2);
  EXPECT_DOUBLE_EQ(c.families[0].decorrelated_share, d["null"]["families"][0]["decorrelated"]["share"].get<double>());
  ASSERT_EQ(c.null.size(), 3u);  // 8 seeds, their halves, sequential
  auto null_of = [&](const std::string& size) {
    for (const auto& o : c.null)
      if (o.size == size) return o;
    ADD_FAILURE() << "no null outcomes at " << size;
    return CalibratedOutcomes{};
  };
  EXPECT_EQ(null_of("8").realisations, 8);
  EXPECT_EQ(null_of("4").realisations, 16);  // the halves
  EXPECT_EQ(null_of("8").equivalent.count, d["null"]["per_size"]["8"]["equivalent"]["count"].get<long>());
  EXPECT_EQ(c.p_values, 8 * 4 * 2);
  ASSERT_EQ(c.power.size(), 1u);
  EXPECT_EQ(c.power[0].parameter, "material.phi1_deg");
  EXPECT_EQ(c.power[0].realisations, 2);
  for (const auto& o : c.power[0].outcomes)  // 1.2 MPa against 0.5: beyond in both (and in all four halves)
    EXPECT_EQ(o.beyond_margin.count, o.size == "4" ? 4 : 2) << o.size;
  EXPECT_FALSE(c.power[0].blind);
  // 24 chaos SDs: the model predicts a failing gate, and both realisations failed.
  EXPECT_GT(c.power[0].predicted_fail_null, 0.99);
  EXPECT_GT(c.power[0].predicted_fail_own, 0.99);
  EXPECT_EQ(c.power[0].observed_fail, 2);
  EXPECT_NEAR(c.power[0].peak_effect_percent.at("scheme1"), 100 * 1.2 / 30, 0.4);
  ASSERT_EQ(c.scan.size(), 1u);
  EXPECT_NEAR(c.spread_of("scheme1", "peak_stress_MPa")->chaos_sd_percent, 100 * 0.05 / 30, 0.05);
  EXPECT_DOUBLE_EQ(*c.worst_detectable(0, "peak_stress_MPa"),
                   std::max({d["minimal_detectable_effect"]["per_size"]["4"]["scheme1"]["peak_stress_MPa"]["percent"].get<double>(),
                             d["minimal_detectable_effect"]["per_size"]["4"]["scheme2"]["peak_stress_MPa"]["percent"].get<double>(),
                             d["minimal_detectable_effect"]["per_size"]["4"]["scheme3"]["peak_stress_MPa"]["percent"].get<double>(),
                             d["minimal_detectable_effect"]["per_size"]["4"]["scheme4"]["peak_stress_MPa"]["percent"].get<double>()}));
  ASSERT_EQ(c.oc.size(), 2u);
  EXPECT_EQ(c.oc_shift.size(), 21u);
  const CalibratedCurve& curve = c.oc[1].second.at("scheme1.peak_stress_MPa");
  EXPECT_GT(curve.equivalent.front(), 0.9);       // no shift: equivalent
  EXPECT_GT(curve.detected_failing.back(), 0.9);  // twice the margin: detected, failing
  ASSERT_EQ(c.reference_spread.size(), 3u);
  EXPECT_EQ(c.reference_spread[2].reference_runs, 4);
  // A mean of more references has less chaos: a harmless change passes more often.
  EXPECT_GE(c.reference_spread[2].p_harmless_passes, c.reference_spread[0].p_harmless_passes);
  EXPECT_FALSE(c.gate_seconds.has_value());
}

TEST(CalibrationReader, AMetricWithoutNumbersIsNotCalibrated) {
  const Calibration c = calibration_from_json(small_calibration());
  EXPECT_FALSE(c.spread_of("scheme1", "residual_ratio").has_value());
  EXPECT_FALSE(c.spread_of("scheme5", "peak_stress_MPa").has_value());
  EXPECT_FALSE(c.worst_detectable(0, "ae_total").has_value());
}

TEST(CalibrationReader, EachMalformedPartIsRefusedByField) {
  auto refused_with = [](const std::function<void(json&)>& edit) {
    json d = small_calibration();
    edit(d);
    return field_of(d);
  };
  EXPECT_EQ(refused_with([](json& d) { d["schema"] = "rocksph.gate_calibration/1"; }), "gate_calibration.schema");
  EXPECT_EQ(refused_with([](json& d) { d.erase("null"); }), "gate_calibration.null");
  EXPECT_EQ(refused_with([](json& d) { d["null"]["per_size"] = json::object(); }), "gate_calibration.null.per_size");
  EXPECT_EQ(refused_with([](json& d) { d["null"]["per_size"]["8"]["changed"]["count"] = 9; }),  // more than its gates
            "gate_calibration.null.per_size.8.changed");
  EXPECT_EQ(refused_with([](json& d) { d["null"]["per_size"]["8"]["equivalent"]["ci95"] = {1.5, 2.0}; }),
            "gate_calibration.null.per_size.8.equivalent");  // the rate outside its interval
  EXPECT_EQ(refused_with([](json& d) { d["null"]["families"][1]["gates"] = -1; }), "gate_calibration.null.families[1].gates");
  EXPECT_EQ(refused_with([](json& d) { d["power"]["changes"][0]["value"] = "six"; }), "gate_calibration.power.changes[0].value");
  EXPECT_EQ(refused_with([](json& d) { d["power"]["changes"][0]["predicted_fail"]["observed"] = 3; }),
            "gate_calibration.power.changes[0].predicted_fail.observed");
  EXPECT_EQ(refused_with([](json& d) { d["power"]["changes"][0].erase("blind_at_8_seeds"); }),
            "gate_calibration.power.changes[0].blind_at_8_seeds");
  EXPECT_EQ(refused_with([](json& d) {
              d["chaos_vs_heterogeneity"]["per_scheme"]["scheme1"]["peak_stress_MPa"]["field_sd_percent"] = "x";
            }),
            "gate_calibration.chaos_vs_heterogeneity.per_scheme.scheme1.peak_stress_MPa.field_sd_percent");
  EXPECT_EQ(refused_with([](json& d) { d["operating_characteristic"]["per_size"]["8"]["scheme1.peak_stress_MPa"]["equivalent"] = {0.5}; }),
            "gate_calibration.operating_characteristic.per_size.8.scheme1.peak_stress_MPa.equivalent");
  EXPECT_EQ(refused_with([](json& d) { d["reference_spread"]["per_R"][1]["p_harmless_passes"] = nullptr; }),
            "gate_calibration.reference_spread.per_R[1].p_harmless_passes");
  EXPECT_EQ(refused_with([](json& d) { d["cost"] = {{"measured_gate_16_seeds", {{"jobs", 2}}}}; }),
            "gate_calibration.cost.measured_gate_16_seeds.wall_seconds");
}

}  // namespace
}  // namespace rocksph
