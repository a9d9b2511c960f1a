#pragma once
// The committed calibration (reference/gate_calibration.json, rocksph.gate_calibration/1) read back
// into types: what the report's gate section shows, each number checked once, here. A part the
// document lacks is an InputError naming its field ("gate_calibration.null.per_size"); a margin whose
// metric the calibration has no numbers for reads as not calibrated (an empty optional), not as an
// error, so a newly gated metric shows as such until scripts/calibrate_gate.sh runs again.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rocksph {

// A rate with its Clopper-Pearson 95% interval, as counted.
struct CalibratedRate {
  long count = 0, trials = 0;
  double rate = 0, lo = 0, hi = 0;
};

// One kind of trial at one size: "8", "16" or "sequential".
struct CalibratedTrials {
  std::string size;
  CalibratedRate changed, equivalent, inconclusive;
  double mean_seeds_used = 0;
};

// One real change of the study and its detection rate per size.
struct CalibratedChange {
  std::string name, parameter;
  double value = 0, relative_change = 0;
  std::map<std::string, double> peak_effect_percent;  // per scheme ("scheme1"): the peak stress's shift, %
  std::vector<std::pair<std::string, CalibratedRate>> detected;  // per size, in the document's order
};

// A metric's spread in one scheme, in % of its mean (NaN where the document has null).
struct CalibratedSpread {
  double field_sd_percent = 0, chaos_sd_percent = 0;
};

struct Calibration {
  long golden_seeds = 0, perturbed_seeds = 0, perturbed_runs = 0;
  std::vector<int> schemes;
  double decorrelated_share = 0;
  double alpha = 0.05;
  std::map<std::string, std::map<std::string, CalibratedSpread>> spread;  // [scheme][metric]
  std::vector<CalibratedTrials> null;
  std::vector<CalibratedChange> power;
  // [size][scheme][metric]: the minimal detectable effect, % of the golden mean.
  std::vector<std::pair<std::string, std::map<std::string, std::map<std::string, double>>>> detectable;
  std::optional<double> gate_seconds;  // a measured default gate (cost.measured_gate_16_seeds)
  long gate_jobs = 0;

  // The spread of `metric` in `scheme`, or none when the calibration has no numbers for it.
  std::optional<CalibratedSpread> spread_of(const std::string& scheme, const std::string& metric) const;
  // The largest detectable effect of `metric` over the schemes at one size, or none.
  std::optional<double> worst_detectable(std::size_t size_index, const std::string& metric) const;
};

Calibration calibration_from_json(const nlohmann::json& document);

}  // namespace rocksph
