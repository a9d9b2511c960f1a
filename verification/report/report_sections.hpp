#pragma once
// The report's Markdown, one section per function, in the order write_report puts them; the
// figures' files and provenance.json are written elsewhere (report_figures, report).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "verification/report/report.hpp"
#include "verification/report/report_figures.hpp"
#include "verification/report/report_runs.hpp"

namespace rocksph {

// Whether the report passes, and why not: the failed verification checks, per-run sanity checks and
// golden comparisons (failures), and the paper trends this cohesion field does not show (findings,
// which do not fail it). The one place that sorts checks into the two; the report and `reproduce`
// word them each their own way.
struct ReportVerdict {
  bool pass = true;
  std::vector<const Check*> failed_verify, failed_sanity, findings;
  std::vector<const GoldenComparison*> failed_golden;
  // The report's wording, one line per failure (the summary and provenance.json).
  std::vector<std::string> failure_lines() const;
  std::vector<std::string> finding_lines() const;
};
ReportVerdict report_verdict(const ReportInputs& in);

// Title, the paper, the build, the reference data, the overall verdict.
std::string report_header(const ReportInputs& in, bool pass);
// Table 1 beside the paper's numbers (or a line saying no result was given).
std::string table1_section(const std::vector<ReportRun>& runs);
// The five figures with their captions; Fig. 4 of `sequence` at `stages`.
std::string figures_section(const ReportRun& sequence, const std::vector<Fig4Stage>& stages);
// The verification checks, the trend checks and the golden comparisons.
std::string check_sections(const ReportInputs& in);
// The provenance table.
std::string provenance_section(const nlohmann::json& provenance);
// The failures and findings of `verdict`.
std::string summary_section(const ReportInputs& in, const ReportVerdict& verdict);

}  // namespace rocksph
