#pragma once
// A calibration document made by calibrate_gate on a synthetic pool whose answer is known, for the
// tests of what reads it (the typed reader, the report's gate section): four schemes, `seeds` fields,
// peak = field + chaos (sd 0.05 MPa) and every other metric 10 + chaos (sd 0.1), `gates` null gates
// dealt round the harmless families, and two realisations of phi1 = 6 deg adding `shift` to the peak.
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "verification/ensemble/ensemble.hpp"
#include "verification/gate/gate_calibration.hpp"

namespace rocksph {

inline const char* synthetic_margins_text = R"({"schema": "rocksph.gate/1", "alpha": 0.05,
    "elastic": {"tolerance": 1e-4, "why": "t"},
    "margins": [{"metric": "peak_stress_MPa", "kind": "relative", "value": 0.015, "why": "t"},
                {"metric": "band_outside_share", "kind": "absolute", "value": 0.07, "why": "t"}]})";

inline nlohmann::json synthetic_calibration(double shift = 1.2, std::size_t gates = 8, std::size_t seeds = 8) {
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> r(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(r.get(), 11);
  GoldenEnsemble g;
  CalibrationPool pool;
  g.schemes = {1, 2, 3, 4};
  g.members.assign(4, {});
  std::vector<std::vector<double>> field(4);
  for (std::uint64_t s = 1; s <= seeds; ++s) g.seeds.push_back(s);
  for (std::size_t sc = 0; sc < 4; ++sc)
    for (std::size_t i = 0; i < seeds; ++i) field[sc].push_back(30 + 4.0 * static_cast<double>(sc) + gsl_ran_gaussian(r.get(), 1.0));
  auto make = [&](std::size_t sc, std::size_t i, double extra) {
    EnsembleMember m;
    m.seed = i + 1;
    m.fingerprint = std::to_string(gsl_rng_get(r.get()));
    m.metrics.assign(metric_table().size(), 1.0);
    for (auto& v : m.metrics) v = 10 + gsl_ran_gaussian(r.get(), 0.1);
    m.metrics[metric_index("peak_stress_MPa")] = field[sc][i] + extra + gsl_ran_gaussian(r.get(), 0.05);
    m.metrics[metric_index("band_outside_share")] = 0.3 + gsl_ran_gaussian(r.get(), 0.01);
    return m;
  };
  auto realisation = [&](const std::string& name, std::size_t index, double extra) {
    Realisation x{name, index, 1e-5, std::vector<std::vector<EnsembleMember>>(4)};
    for (std::size_t sc = 0; sc < 4; ++sc)
      for (std::size_t i = 0; i < seeds; ++i) x.runs[sc].push_back(make(sc, i, extra));
    return x;
  };
  for (std::size_t sc = 0; sc < 4; ++sc)
    for (std::size_t i = 0; i < seeds; ++i) g.members[sc].push_back(make(sc, i, 0));
  pool.golden = &g;
  pool.families = harmless_families();
  pool.changes = {dose_ladder()[2]};
  for (std::size_t k = 0; k < gates; ++k) pool.nulls.push_back(realisation("n" + std::to_string(k), k % pool.families.size(), 0));
  pool.scan.push_back(realisation("scan", 0, 0));
  pool.ladder = {realisation("c1", 0, shift), realisation("c2", 0, shift)};
  CalibrationSettings cs;
  cs.seeds = seeds;
  cs.batch = seeds / 2;
  return nlohmann::json::parse(
      calibrate_gate(pool, gate_settings_from_json(nlohmann::json::parse(synthetic_margins_text)), cs).dump());
}

}  // namespace rocksph
