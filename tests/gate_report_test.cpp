// The report's gate section from a calibration document made on a synthetic pool: the tables show
// the measured rates with their intervals, the margins and the chaos against the field spread, and
// the operating-characteristic figure is drawn.
#include <gtest/gtest.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <filesystem>
#include <memory>
#include <unistd.h>

#include "verification/ensemble/ensemble.hpp"
#include "verification/gate/gate_calibration.hpp"
#include "verification/report/gate_report.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

TEST(GateReport, SectionFromACalibration) {
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> r(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(r.get(), 11);
  GoldenEnsemble g;
  CalibrationPool pool;
  g.schemes = {1, 2, 3, 4};
  g.members.assign(4, {});
  pool.realisations.assign(4, {});
  pool.change_list = {{"phi1_6", find_parameter("material.phi1_deg"), 6, 5, 8}};
  pool.changes.assign(1, std::vector<std::vector<EnsembleMember>>(4));
  for (std::uint64_t s = 1; s <= 8; ++s) g.seeds.push_back(s);
  for (std::size_t sc = 0; sc < 4; ++sc)
    for (std::uint64_t s = 1; s <= 8; ++s) {
      const double field = 30 + 4.0 * static_cast<double>(sc) + gsl_ran_gaussian(r.get(), 1.0);
      auto make = [&](double extra) {
        EnsembleMember m;
        m.seed = s;
        m.fingerprint = std::to_string(gsl_rng_get(r.get()));
        m.metrics.assign(metric_table().size(), 1.0);
        for (auto& v : m.metrics) v = 10 + gsl_ran_gaussian(r.get(), 0.1);
        m.metrics[metric_index("peak_stress_MPa")] = field + extra + gsl_ran_gaussian(r.get(), 0.05);
        m.metrics[metric_index("band_outside_share")] = 0.3 + gsl_ran_gaussian(r.get(), 0.01);
        return m;
      };
      g.members[sc].push_back(make(0));
      pool.realisations[sc].push_back({g.members[sc].back(), make(0)});
      pool.changes[0][sc].push_back(make(1.2));
    }
  pool.golden = &g;
  const json margins = json::parse(R"({"schema": "rocksph.gate/1", "alpha": 0.05,
    "elastic": {"tolerance": 1e-4, "why": "t"},
    "margins": [{"metric": "peak_stress_MPa", "kind": "relative", "value": 0.015, "why": "t"},
                {"metric": "band_outside_share", "kind": "absolute", "value": 0.07, "why": "t"}]})");
  CalibrationSettings cs;
  cs.sizes = {4, 8};
  cs.trials = 50;
  json doc = json::parse(calibrate_gate(pool, gate_settings_from_json(margins), cs).dump());
  doc["cost"] = {{"measured_gate_16_seeds", {{"wall_seconds", 238.0}, {"jobs", 2}}}};

  const fs::path dir = fs::temp_directory_path() / ("rocksph_gate_report_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const ReportSection sec = gate_calibration_section(doc, margins, dir);
  EXPECT_NE(sec.markdown.find("| peak_stress_MPa |"), std::string::npos) << sec.markdown;
  EXPECT_NE(sec.markdown.find("**False alarms**"), std::string::npos);
  EXPECT_NE(sec.markdown.find("material.phi1_deg = 6 |"), std::string::npos) << sec.markdown;
  EXPECT_NE(sec.markdown.find("100.0% [") , std::string::npos) << "a shift of 24 chaos SDs is always detected";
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
  ASSERT_EQ(sec.figures.size(), 1u);
  EXPECT_TRUE(fs::exists(sec.figures[0]));
  EXPECT_GT(fs::file_size(sec.figures[0]), 1000u);
  fs::remove_all(dir);
}

TEST(GateReport, AnIncompleteDocumentNamesWhatIsMissing) {
  const json margins = json::parse(R"({"schema": "rocksph.gate/1", "alpha": 0.05, "elastic": {"tolerance": 1e-4, "why": "t"},
    "margins": [{"metric": "peak_stress_MPa", "kind": "relative", "value": 0.015, "why": "t"}]})");
  try {
    gate_calibration_section(json{{"schema", "rocksph.gate_calibration/1"}}, margins, fs::temp_directory_path());
    ADD_FAILURE() << "accepted an empty calibration";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "gate_calibration.pool");
  }
}

}  // namespace
}  // namespace rocksph
