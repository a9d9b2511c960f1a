#pragma once
// The committed calibration (reference/gate_calibration.json, rocksph.gate_calibration/2) read back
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

// An outcome counted over independent realisations, with its exact 95% interval.
struct CalibratedRate {
  long count = 0, of = 0;
  double rate = 0, lo = 0, hi = 0;
};

// One kind of gate ("8", "16" or "sequential") over independent realisations: each outcome's rate.
struct CalibratedOutcomes {
  std::string size;
  long realisations = 0;
  CalibratedRate identical, equivalent, shifted_within_margin, beyond_margin, changed, inconclusive;
  double mean_seeds_used = 0;
};

struct CalibratedFamily {
  std::string name, parameter;
  double size = 0;  // |eps| in [size, 2 size]
  long gates = 0;
  double decorrelated_share = 0, elastic_max = 0;
};

struct CalibratedScanPoint {
  std::string family;
  double eps = 0, decorrelated_share = 0;
  long seeds = 0;
};

// One real change of the dose ladder over its realisations.
struct CalibratedChange {
  std::string name, parameter;
  double value = 0, relative_change = 0;
  long realisations = 0;
  std::vector<CalibratedOutcomes> outcomes;           // per size, in the document's order
  std::map<std::string, double> peak_effect_percent;  // per scheme ("scheme1"): the peak stress's shift, %
  long fewest_seeds = 0;                              // for 80% power in its most sensitive cell; 0: > 1000
  std::string fewest_cell;
  bool blind = true;                                  // at the calibrated size
  // The normal model against the ladder: P(fail) at the calibrated size predicted with the null's SD
  // and with the change's own, and the realisations that failed.
  double predicted_fail_null = 0, predicted_fail_own = 0;
  long observed_fail = 0;
};

// A metric's spread in one scheme, in % of its mean (NaN where the document has null).
struct CalibratedSpread {
  double field_sd_percent = 0, chaos_sd_percent = 0, golden_rank_z = 0;
};

// One cell's operating characteristic at one size: P(outcome) at each shift / margin.
struct CalibratedCurve {
  std::vector<double> detected_failing, shifted_within_margin, equivalent, inconclusive;
};

// The prediction for R reference runs per seed (reference_spread).
struct CalibratedReferenceSpread {
  long reference_runs = 1;
  double p_harmless_passes = 0, min_power_at_margin = 0;
};

struct Calibration {
  long seeds = 0, independent_gates = 0;
  double alpha = 0.05;
  std::vector<CalibratedFamily> families;
  std::vector<CalibratedScanPoint> scan;
  std::map<std::string, std::map<std::string, CalibratedSpread>> spread;  // [scheme][metric]
  std::vector<CalibratedOutcomes> null;
  long p_values = 0, p_below_005 = 0;
  std::vector<CalibratedChange> power;
  // [size][scheme][metric]: the minimal detectable effect, % of the golden mean.
  std::vector<std::pair<std::string, std::map<std::string, std::map<std::string, double>>>> detectable;
  std::vector<double> oc_shift;  // shift / margin
  std::vector<std::pair<std::string, std::map<std::string, CalibratedCurve>>> oc;  // [size]["scheme1.peak_stress_MPa"]
  std::vector<CalibratedReferenceSpread> reference_spread;
  std::optional<double> gate_seconds;  // a measured default gate (cost.measured_gate_16_seeds)
  long gate_jobs = 0;

  // The spread of `metric` in `scheme`, or none when the calibration has no numbers for it.
  std::optional<CalibratedSpread> spread_of(const std::string& scheme, const std::string& metric) const;
  // The largest detectable effect of `metric` over the schemes at one size, or none.
  std::optional<double> worst_detectable(std::size_t size_index, const std::string& metric) const;
};

Calibration calibration_from_json(const nlohmann::json& document);

}  // namespace rocksph
