#pragma once
// The reproduction report: Figs. 2-6 and Table 1 of SHU et al. (2020) from up to four result.json
// files (schemes 1-4), beside the verification checks, the trend checks, the golden comparisons and
// any extra sections (the ensemble section comes in through `extra`).
//
// Writes, each atomically, into out_dir:
//   report.md        Markdown readable on a code host, figures linked as figures/*.png
//   report.html      self-contained: the same content, PNGs embedded as base64 data URIs
//   provenance.json  the run provenance, the SHA-256 of every input file and of every output file
//                    (figures, their .dat/.gp sources, report.md), except itself and report.html
//   figures/         fig2_cohesion.png, fig3_stress_strain.png, fig4_failure_sequence.png,
//                    fig5_failure_maps.png, fig6_acoustic_emission.png, fig6 is one 2x2 multiplot;
//                    with the .dat and .gp files that made them (re-runnable: cd figures; gnuplot X.gp)
// Figures are drawn by gnuplot ($ROCKSPH_GNUPLOT, else `gnuplot` on PATH; the pngcairo terminal when
// it has one, else png). Without gnuplot write_report throws std::runtime_error saying so.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "verification/checks/check.hpp"
#include "verification/golden/golden.hpp"

namespace rocksph {

// A free-form section (Markdown: headings, paragraphs, "- " lists, pipe tables, fenced code,
// `code`, **bold**, [links](url)). Each figure (a PNG anywhere) is copied into out_dir/figures/ and
// shown after the text, in order.
struct ReportSection {
  std::string title;
  std::string markdown;
  std::vector<std::filesystem::path> figures;
};

// One run's result.json. scheme 0: inferred from parameters.heterogeneity.weibull_m (2.5, 3, 4, 5).
// file: where it was read from (hashed into provenance.json); empty for a result held in memory.
struct SchemeResult {
  int scheme = 0;
  nlohmann::json result;
  std::filesystem::path file;
};

struct ReportInputs {
  std::string title = "rocksph: heterogeneous rock under plane-strain uniaxial compression (SHU et al. 2020)";
  std::vector<SchemeResult> results;       // up to four, at most one per scheme
  std::vector<Check> verify;               // `rocksph verify` rows
  std::vector<Check> trends;               // trend checks against the paper (may be empty)
  std::vector<GoldenComparison> golden;    // one per compared scheme (may be empty)
  nlohmann::json provenance;               // of the report's own process (provenance())
  std::vector<ReportSection> extra;        // after the golden comparisons, before provenance
  std::vector<std::filesystem::path> input_files;  // other inputs to hash (goldens, tolerances, ...)
};

// True when every verify and trend check and every golden comparison passes.
bool report_passes(const ReportInputs& in);

// Throws InputError naming the result and field when a result lacks what a figure needs,
// std::runtime_error when gnuplot is missing or fails (with its message).
void write_report(const ReportInputs& in, const std::filesystem::path& out_dir);

}  // namespace rocksph
