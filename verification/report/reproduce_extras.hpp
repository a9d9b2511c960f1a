#pragma once
// The report sections `rocksph reproduce` adds beside the figures: determinism (fingerprints
// against the goldens, which were blessed on another thread count), the run performance, and the
// Weibull-seed ensemble; and the sections of the committed studies of the reference folder.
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

// The committed studies of the reference folder (the gate's calibration, the solution-verification
// study, the mesh-objectivity verdicts; long studies, not re-run here), each read and turned into
// its section, figures into out_dir. reproduce reads them before it runs anything, so a document
// that is not as this build writes it is refused in a second, not after the runs.
std::vector<ReportSection> committed_study_sections(const std::filesystem::path& out_dir, const Say& say);

}  // namespace rocksph
