// The report's gate section from a calibration document made on a synthetic pool: the tables show
// the families, the rates over independent gates with their intervals, every outcome of the ladder,
// the margins and the chaos against the field spread, and the operating-characteristic figure is drawn.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <unistd.h>

#include "synthetic_calibration.hpp"
#include "verification/report/gate_report.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

TEST(GateReport, SectionFromACalibration) {
  const json margins = json::parse(synthetic_margins_text);
  json doc = synthetic_calibration();
  doc["cost"] = {{"measured_gate_16_seeds", {{"wall_seconds", 238.0}, {"jobs", 2}}}};

  const fs::path dir = fs::temp_directory_path() / ("rocksph_gate_report_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const ReportSection sec = gate_calibration_section(doc, margins, dir);
  EXPECT_NE(sec.markdown.find("| peak_stress_MPa |"), std::string::npos) << sec.markdown;
  EXPECT_NE(sec.markdown.find("**False alarms**"), std::string::npos);
  EXPECT_NE(sec.markdown.find("**8 independent null gates**"), std::string::npos) << sec.markdown;
  EXPECT_NE(sec.markdown.find("| density | `material.density` | ±2e-05 to ±4e-05 | 2 |"), std::string::npos) << sec.markdown;
  EXPECT_NE(sec.markdown.find("| 4 seeds | 16 |"), std::string::npos) << "the halves: 16 independent 4-seed gates";
  // The change of 24 chaos SDs: beyond its margin in both realisations, every outcome counted.
  EXPECT_NE(sec.markdown.find("| material.phi1_deg = 6 |"), std::string::npos) << sec.markdown;
  EXPECT_NE(sec.markdown.find(" 2 beyond_margin of 2 |"), std::string::npos) << sec.markdown;
  EXPECT_NE(sec.markdown.find("took 4.0 min on 2 jobs"), std::string::npos) << sec.markdown;
  // A margin on a metric the calibration has no numbers for shows as not calibrated, not as an error.
  json more = margins;
  more["margins"].push_back({{"metric", "ae_total"}, {"kind", "relative"}, {"value", 0.08}, {"why", "t"}});
  json thin = doc;
  for (auto& [scheme, metrics] : thin["chaos_vs_heterogeneity"]["per_scheme"].items()) metrics.erase("ae_total");
  for (auto& [size, per_scheme] : thin["minimal_detectable_effect"]["per_size"].items())
    for (auto& [scheme, metrics] : per_scheme.items()) metrics.erase("ae_total");
  const ReportSection partial = gate_calibration_section(thin, more, dir);
  EXPECT_NE(partial.markdown.find("| ae_total | not calibrated | not calibrated | not calibrated | not calibrated |"),
            std::string::npos) << partial.markdown;
  EXPECT_NE(partial.markdown.find("| ae_total | 8% | not calibrated |"), std::string::npos) << partial.markdown;
  // A pool whose dose ladder has not run yet says so instead of an empty table.
  json no_ladder = doc;
  no_ladder["power"]["changes"] = json::array();
  EXPECT_NE(gate_calibration_section(no_ladder, margins, dir).markdown.find("No realisation of a change is complete yet"),
            std::string::npos);
  ASSERT_EQ(sec.figures.size(), 1u);
  EXPECT_TRUE(fs::exists(sec.figures[0]));
  EXPECT_GT(fs::file_size(sec.figures[0]), 1000u);
  fs::remove_all(dir);
}

TEST(GateReport, AnIncompleteDocumentNamesWhatIsMissing) {
  const json margins = json::parse(R"({"schema": "rocksph.gate/1", "alpha": 0.05, "elastic": {"tolerance": 1e-4, "why": "t"},
    "margins": [{"metric": "peak_stress_MPa", "kind": "relative", "value": 0.015, "why": "t"}]})");
  try {
    gate_calibration_section(json{{"schema", "rocksph.gate_calibration/2"}}, margins, fs::temp_directory_path());
    ADD_FAILURE() << "accepted an empty calibration";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "gate_calibration.settings");
  }
}

}  // namespace
}  // namespace rocksph
