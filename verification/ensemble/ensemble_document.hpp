#pragma once
// The ensemble document, DIR/ensemble.json (schema rocksph.ensemble/1): per scheme and summary metric
// n, mean, sd, min, max, the 95% t-interval of the mean and the per-seed values; the mean/sd/min/max
// sigma_a-eps_a curve; the AE catalogue pooled over the seeds (b-values, the Gutenberg-Richter
// counts: one run has too few events above completeness for a b-value); and per trend the paired comparison of consecutive schemes over the same
// seeds with a verdict. A function of the result.json files' summaries, curves and final states
// only (no timings, dates or hosts).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "verification/ensemble/ensemble_plan.hpp"
#include "verification/ensemble/ensemble_stats.hpp"
#include "verification/ensemble/metrics.hpp"
#include "verification/checks/paper.hpp"
#include "solver/ae_statistics.hpp"

namespace rocksph {

inline constexpr const char* ensemble_schema = "rocksph.ensemble/1";

struct RunMetrics {
  std::vector<double> values;  // in metric_table() order (verification/ensemble/metrics.hpp)
  std::vector<double> strain;  // the sigma_a-eps_a curve
  std::vector<double> stress_MPa;
  std::string fingerprint;
  std::vector<CatalogueEntry> catalogue;  // the run's clustered AE events (empty for a result before them)
};
// From a result.json document (as read_result returns it).
RunMetrics run_metrics(const nlohmann::json& result);

// The paper's trends (SPEC.md §9). across_schemes: a paired comparison of consecutive schemes on
// `metric`; otherwise per scheme, one-sample on metric (the max AE rate comes after the peak).
using TrendInfo = PaperTrend;
const std::vector<TrendInfo>& ensemble_trends();

// The ensemble document. per_run[i] belongs to plan.runs[i]. Throws std::runtime_error when the
// curves of one scheme are not sampled on the same strain grid.
nlohmann::ordered_json ensemble_json(const EnsemblePlan& plan, const std::vector<RunMetrics>& per_run);
// The parameters every run of an ensemble document shares (its base_parameters, whose Weibull shape
// and seed say "per scheme" and "per run": read as the defaults). InputError naming the field under
// "ensemble.base_parameters".
RunParams ensemble_base_parameters(const nlohmann::json& ensemble);

// Small objects and every array of numbers on one line; ends with a newline.
std::string ensemble_json_text(const nlohmann::ordered_json& ensemble);

// Reads back every run's result.json (each must be complete with the planned parameters), writes
// DIR/ensemble.json and returns its text. hashes (optional): {dir: sha256 of result.json}.
std::string write_ensemble_json(const EnsemblePlan& plan, const std::filesystem::path& out,
                                nlohmann::json* hashes = nullptr);

}  // namespace rocksph
