#pragma once
// The golden ensemble ("rocksph.golden_ensemble/1", reference/golden/ensemble.json): per scheme,
// the accepted runs of seeds 1..N0 as the statistical gate needs them, and no more (summaries, not
// whole results): every metric of metric_table() it was blessed with, the final-state fingerprint, the step
// of the first AE event and the sigma_a curve before it (the elastic layer: deterministic and smooth
// in the parameters, so compared tightly), with the provenance and reason of the bless.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/params.hpp"
#include "verification/documents/progress.hpp"
#include "verification/ensemble/metrics.hpp"

namespace rocksph {

inline constexpr const char* golden_ensemble_schema = "rocksph.golden_ensemble/1";

// One (scheme, seed) run as the gate compares it.
struct EnsembleMember {
  std::uint64_t seed = 0;
  std::string fingerprint;
  std::vector<double> metrics;  // in metric_table() order; NaN where the golden lacks the metric
  long first_ae_step = -1;      // -1: the run has no AE event
  std::vector<long> elastic_step;  // the curve samples at steps before the first AE event
  std::vector<double> elastic_stress_MPa;
};

// From a result.json document (as read_result returns it).
EnsembleMember member_of_result(const nlohmann::json& result);

struct GoldenEnsemble {
  RunParams base;                     // every run's parameters but the Weibull shape and the seed
  std::vector<int> schemes;           // the paper's schemes, ascending
  std::vector<std::uint64_t> seeds;   // ascending
  std::vector<std::vector<EnsembleMember>> members;  // [scheme index][seed index]
  std::vector<bool> has_metric;       // per metric_table() entry: the golden holds its values
  std::string reason, blessed_utc;
  nlohmann::json provenance;
};

nlohmann::ordered_json golden_ensemble_json(const GoldenEnsemble& g);

// Checks the document and reads it back; InputError naming the field ("golden.runs.scheme2[3].seed").
// The metrics are those the document lists ("metrics"), each a name of metric_table(): a golden
// blessed before a metric was added reads, and lacks that metric (has_metric).
GoldenEnsemble golden_ensemble_from_json(const nlohmann::json& j);

// Whether the golden holds metric k of metric_table() (a golden made in memory holds them all).
bool golden_has_metric(const GoldenEnsemble& g, std::size_t k);

// bless --ensemble as a library call: the four schemes on seeds 1..seeds over base, run in `work`
// (resumable, `jobs` at a time; say: progress), summarised into the golden ensemble with its
// reason, time and provenance. InputError("--jobs") unless jobs >= 1.
GoldenEnsemble bless_golden_ensemble(const RunParams& base, long seeds, const std::filesystem::path& work, int jobs,
                                     const std::string& reason, const Say& say);

// The mean of metric k over all of the golden's seeds of scheme index s (the scale of a relative
// margin: fixed, whatever subset of seeds a gate uses).
double golden_mean(const GoldenEnsemble& g, std::size_t s, std::size_t k);

}  // namespace rocksph
