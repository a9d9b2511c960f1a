#pragma once
// The report's figures (the paper's Figs. 2-6) from the runs, drawn with gnuplot into
// out_dir/figures/: each figure's .dat data and .gp script beside its PNG, every file hashed.
#include <filesystem>
#include <string>
#include <vector>

#include "verification/report/report_runs.hpp"

namespace rocksph {

// A file the report wrote, with its SHA-256 for provenance.json.
struct HashedOutput {
  std::string path;  // relative to out_dir
  std::string sha256;
};

struct Fig4Stage {
  int step;
  double strain;
  std::string what;
};


// Six steps of a run for Fig. 4: first failure, two pre-peak, the peak, two post-peak.
std::vector<Fig4Stage> fig4_stages(const ReportRun& r);

// The letter of panel k: (a), (b), ...
char panel_letter(std::size_t k);

// Figs. 2, 3, 5 and 6 of every run, Fig. 4 of `sequence` at its stages. Throws InputError when a
// result lacks what a figure needs, std::runtime_error when gnuplot is missing or fails.
std::vector<HashedOutput> draw_report_figures(const std::filesystem::path& out_dir, const std::vector<ReportRun>& runs,
                                              const ReportRun& sequence, const std::vector<Fig4Stage>& stages);

}  // namespace rocksph
