#pragma once
// The README's main job as one library call (the command, verification/cli/cmd_reproduce.cpp, parses
// its options, calls it and prints the verdict):
//   first, the committed studies of the reference folder read into their sections (a bad document
//      is refused before anything runs)
//   2. verify: the analytic and elastic checks
//   3. the four schemes on the reference seed through the runner, `jobs` at a time (one thread each:
//      results that cannot depend on the thread count), each written to OUT/runs/scheme<N>
//   4. the trend and sanity checks on the four results
//   5. the golden comparison of each scheme (GOLDEN_DIR/scheme<N>.json; a missing golden is said)
//   6. the extra sections (determinism, the ensemble, performance; the committed studies') and the
//      report (Markdown, HTML, figures, provenance.json) written into OUT
#include <filesystem>
#include <functional>
#include <string>

#include "solver/params.hpp"
#include "verification/documents/progress.hpp"
#include "verification/report/report.hpp"

namespace rocksph {

struct ReproduceRequest {
  std::filesystem::path out = "out/report";  // made, and locked while the call runs
  int jobs = 1;
  std::filesystem::path golden_dir;          // the goldens compared with
  int ensemble_seeds = 8;                    // seeds of the ensemble section (0: none)
  RunParams base;                            // every run's parameters (reproduce --config)
};

// Everything the report holds, after it is written; report_verdict(inputs) says what failed.
// InputError naming the option on a bad request (jobs < 1, ensemble_seeds < 0, an --out that cannot
// be made or is locked by another command), before anything is run or written.
ReportInputs reproduce_paper(const ReproduceRequest& request, const Say& say);

}  // namespace rocksph
