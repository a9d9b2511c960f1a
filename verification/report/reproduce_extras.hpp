#pragma once
// The report sections `rocksph reproduce` adds beside the figures: determinism (fingerprints
// against the goldens, which were blessed on another thread count), the run performance, and the
// Weibull-seed ensemble.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "solver/run.hpp"
#include "verification/documents/progress.hpp"
#include "verification/report/report.hpp"

namespace rocksph {

// The ensemble runs the schemes over `base` (the defaults, or reproduce --config).
std::vector<ReportSection> reproduce_extra_sections(const ReportInputs& in, const std::vector<RunResult>& runs,
                                                    const std::filesystem::path& out_dir, int ensemble_seeds,
                                                    int jobs, const RunParams& base,
                                                    const Say& say);

}  // namespace rocksph
