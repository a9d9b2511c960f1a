#pragma once
// The statistical gate for constitutive changes: a candidate build or parameter change, run on the
// golden ensemble's seeds, judged per scheme and metric against the golden runs of the same seeds.
//   - every run bitwise the golden's (final-state fingerprint, every recorded metric, the elastic
//     curve) -> "identical", no statistics needed;
//   - the elastic layer: the sigma_a curve before the first AE event of both runs is deterministic
//     and smooth in the parameters, so it is compared tightly (max |difference| / golden peak);
//   - the failure history is chaotic past a threshold: each metric is judged on the paired
//     differences (verification/gate/gate_stats.hpp) against its reviewed margin (reference/gate.json)
//     and labelled by what was found (CellVerdict).
// Sequential use (seeds added in batches) spends alpha over the planned looks by O'Brien-Fleming's
// spending function (obrien_fleming_levels), so the chance of a false "changed" (or a false
// "equivalent") anywhere in the sequence stays below alpha, whatever the stopping rule; the gate
// stops at the first look whose overall verdict is not inconclusive.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "verification/gate/gate_stats.hpp"
#include "verification/ensemble/golden_ensemble.hpp"

namespace rocksph {

inline constexpr const char* gate_settings_schema = "rocksph.gate/1";

struct GateMargin {
  std::string metric;     // a name of metric_table() (verification/ensemble/metrics.hpp)
  std::size_t index = 0;  // into metric_table()
  bool relative = true;   // value x |golden mean of the scheme|, else value in the metric's unit
  double value = 0;
  double floor = 0;       // relative: the smallest margin, in the metric's unit (a golden mean near 0)
  std::string why;
  // The margin in the metric's unit for a scheme whose golden mean is `scale`.
  double in_unit(double scale) const { return relative ? std::max(value * std::abs(scale), floor) : value; }
};

struct GateSettings {
  double alpha = 0.05;               // family-wise, over schemes x metrics and over looks
  std::vector<GateMargin> margins;   // the gated metrics
  double elastic_tolerance = 1e-4;   // max |sigma_a difference| / golden peak before the first AE event
  std::string elastic_why;
};

// reference/gate.json; InputError naming the field ("margins[2].value: must be > 0").
GateSettings gate_settings_from_json(const nlohmann::json& j);

// A margin on a metric the golden ensemble lacks (blessed before the metric was added) is refused:
// InputError naming the margin ("margins[7].metric").
void check_margins_against_golden(const GateSettings& settings, const GoldenEnsemble& golden);

// The elastic layer of one pair of runs: the samples before the first AE event of both (the runs
// sample the same steps), the largest |difference| / golden peak stress, bitwise equal or not.
struct ElasticDifference {
  std::size_t samples = 0;
  double max_of_peak = 0;
  bool bitwise = true;
};
ElasticDifference elastic_difference(const EnsembleMember& golden, const EnsembleMember& candidate);

// One scheme's paired runs: reference[i] and candidate[i] share the seed (the cohesion field).
struct SchemeSample {
  int scheme = 0;
  std::vector<const EnsembleMember*> reference, candidate;
  std::vector<double> scale;  // per ensemble metric: the golden mean over all its seeds
};

struct GateCell {
  int scheme = 0;
  std::string metric;
  double reference_mean = 0, candidate_mean = 0;
  double scale = 0;           // the golden mean (the % base)
  PairedTest test;            // margin in the metric's unit
  double p_adjusted = 1;      // Holm over the family
  CellVerdict verdict = CellVerdict::inconclusive;
};

struct ElasticCell {
  int scheme = 0;
  std::size_t samples = 0;         // compared curve samples, all seeds
  double max_difference = 0;       // max |candidate - golden| / golden peak
  long max_first_ae_shift = 0;     // max |difference of the first AE step| (reported, not judged)
  CellVerdict verdict = CellVerdict::identical;
};

struct GateLook {
  std::size_t seeds = 0;
  double alpha = 0.05;              // this look's level (its share of alpha)
  bool runs_identical = false;      // every run bitwise its golden: fingerprint, metrics, elastic curve
  std::vector<ElasticCell> elastic;
  std::vector<GateCell> cells;      // scheme-major, margins order
  CellVerdict overall = CellVerdict::inconclusive;
  std::size_t count(CellVerdict v) const;
};

// Judges one look. Throws std::invalid_argument when a sample's two sides differ in length.
GateLook judge_gate(const std::vector<SchemeSample>& samples, const GateSettings& settings, double alpha);

// The overall verdict of a look: identical when every run is; otherwise the first of beyond_margin,
// changed, inconclusive, shifted_within_margin, equivalent that some cell (or elastic layer) has.
// The exit status against what the user expects: 0 matches, 1 does not, 3 inconclusive.
// Expecting nothing to matter (the default): identical, equivalent and shifted_within_margin pass
// (every cell shown inside its margin), beyond_margin and changed fail. Expecting a change: a
// detected shift passes (shifted_within_margin, beyond_margin, changed), identical and equivalent fail.
int gate_exit_status(CellVerdict overall, bool expect_changed);

}  // namespace rocksph
