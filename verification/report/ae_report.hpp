#pragma once
// The report's section on AE as physical events (issue 21): the energy balance of the reference
// runs, the AE energy and the clustered events of an ensemble with their intervals over seeds, and
// the Gutenberg-Richter b-values of each scheme's catalogue pooled over the seeds (one run has too
// few events above completeness), by stress stage, beside the laboratory's fall of b towards the
// peak. Two gnuplot figures in out_dir:
//   ae_gutenberg_richter.png  log10 N(>= M) against M per scheme, with the fitted Aki-Utsu line
//   ae_b_stages.png           b against σ_a/σ_c (stages before the peak, then after it), ± Shi-Bolt
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "verification/report/report.hpp"

namespace rocksph {

// "falls towards the peak", "rises towards the peak", "no resolvable change before the peak" or
// "cannot be told: ..." from the pre-peak stages of one scheme's b_value document
// (verification/documents/ae_catalogue_json.hpp): the last estimated stage against the first, a
// change beyond twice their combined Shi-Bolt error.
std::string b_trend_before_peak(const nlohmann::json& b_value);
// "falls through the peak (4.25 → 2.48)", "rises ...", "no resolvable change ..." or "cannot be told: ...":
// the b of the events before the peak against that of the events after it, the same 2σ rule.
std::string b_change_through_peak(const nlohmann::json& b_value);

// `ensemble`: an ensemble.json document; `runs`: the reference runs (their energy balance).
// Throws InputError("ensemble") when the ensemble has no AE catalogue, std::runtime_error when
// gnuplot is missing or fails.
ReportSection ae_catalogue_section(const nlohmann::json& ensemble, const std::vector<SchemeResult>& runs,
                                   const std::filesystem::path& out_dir);

}  // namespace rocksph
