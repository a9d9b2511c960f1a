#pragma once
// The ensemble's section of the reproduction report (verification/report/report.hpp's ReportSection):
// Markdown tables of the per-scheme statistics and of the trend verdicts beside the paper's
// single-field numbers, and two gnuplot figures written into out_dir:
//   ensemble_stress_strain.png   the mean sigma_a-eps_a curve of each scheme, shaded +-1 sd and min-max
//   ensemble_distributions.png   peak stress, AE before the peak and final AE per scheme: one point per
//                                seed, the mean with its 95% interval, the paper's single field
// each with the .dat and .gp files that made it (re-runnable: cd out_dir; gnuplot NAME.gp).
// gnuplot is $ROCKSPH_GNUPLOT, else `gnuplot` on PATH (pngcairo when it has it, else png).
#include <filesystem>

#include <nlohmann/json.hpp>

#include "verification/ensemble/ensemble_plan.hpp"
#include "verification/report/report.hpp"

namespace rocksph {

// `ensemble` is an ensemble.json document (schema rocksph.ensemble/1). Throws InputError("ensemble")
// when it is not one, std::runtime_error when gnuplot is missing or fails (with its message).
ReportSection ensemble_report_section(const nlohmann::json& ensemble, const std::filesystem::path& out_dir);

// rocksph ensemble --report: DIR/report/ (report.md, report.html, figures/) with the ensemble's
// section and its AE catalogue; Figs. 2-6 from the first seed's run of each scheme when the schemes
// are the paper's. `ensemble` is the plan's ensemble.json document, `provenance` this process's.
void write_ensemble_report(const EnsemblePlan& plan, const std::filesystem::path& out, const nlohmann::json& ensemble,
                           const nlohmann::json& provenance);

}  // namespace rocksph
