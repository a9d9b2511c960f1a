#include "verification/report/reproduce.hpp"

#include <algorithm>

#include "solver/fingerprint.hpp"
#include "solver/run.hpp"
#include "verification/checks/analytic_checks.hpp"
#include "verification/checks/elastic_checks.hpp"
#include "verification/checks/trends.hpp"
#include "verification/documents/output_set.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/documents/reference_dir.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/ensemble/runner.hpp"
#include "verification/golden/golden.hpp"
#include "verification/report/alternatives_section.hpp"
#include "verification/report/reproduce_extras.hpp"

namespace rocksph {

namespace {

namespace fs = std::filesystem;

// The four schemes on the reference seed: an ensemble of one seed, one thread per run.
std::vector<RunResult> run_schemes(int jobs, const RunParams& base, const Say& say) {
  const std::vector<PlannedRun> plan = reference_runs({1, 2, 3, 4}, base);
  RunnerOptions options;
  options.jobs = jobs;
  options.threads = 1;
  options.started = [&](std::size_t k) {
    say("scheme " + std::to_string(k + 1) + " (m = " + std::to_string(plan[k].params.heterogeneity.weibull_m).substr(0, 3) +
        ") started");
  };
  options.finished = [&](std::size_t k, RunResult& r) {
    const auto& s = r.summary;
    say("scheme " + std::to_string(k + 1) + " done in " + std::to_string(static_cast<int>(r.wall_seconds)) + " s: peak " +
        std::to_string(s.peak_stress / 1e6).substr(0, 5) + " MPa, AE " + std::to_string(s.ae_total) + ", fingerprint " +
        fingerprint_hex(s.fingerprint));
  };
  return run_plan(plan, std::move(options));
}

void compare_with_goldens(ReportInputs& in, const fs::path& golden_dir, const Say& say) {
  const fs::path tolerances_path = default_tolerances_path();
  const nlohmann::json tolerances = load_json_file(tolerances_path);
  in.input_files.push_back(tolerances_path);
  for (const auto& r : in.results) {
    const fs::path g = golden_dir / ("scheme" + std::to_string(r.scheme) + ".json");
    if (!fs::exists(g)) {
      say("no golden " + g.string() + ": scheme " + std::to_string(r.scheme) + " not compared");
      continue;
    }
    in.input_files.push_back(g);
    GoldenComparison c = compare_to_golden(r.result, load_json_file(g), tolerances);
    c.label = r.file.string() + " vs " + g.string();
    in.golden.push_back(std::move(c));
  }
}

}  // namespace

ReportInputs reproduce_paper(const ReproduceRequest& o, const Say& say) {
  if (o.jobs < 1) throw InputError("--jobs", "must be >= 1");
  if (o.ensemble_seeds < 0) throw InputError("--ensemble-seeds", "must be >= 0");
  // A second reproduce into the same folder is refused before anything is computed; each run's
  // files are then replaced as one set (write_result).
  try {
    fs::create_directories(o.out);
  } catch (const std::exception& e) {
    throw InputError("--out", "cannot write into " + o.out.string() + " (" + e.what() + ")");
  }
  const OutputLock lock(o.out, "--out");
  const Say tell = say ? say : Say([](const std::string&) {});
  ReportInputs in;
  in.provenance = provenance(1, process_command_line());
  const std::vector<ReportSection> committed = committed_study_sections(o.out, tell);

  tell("step 2/6: analytic and elastic checks");
  in.verify = analytic_checks();
  for (auto& c : elastic_checks(o.jobs)) in.verify.push_back(std::move(c));

  tell("step 3/6: the four schemes, " + std::to_string(std::min(o.jobs, 4)) + " at a time");
  std::vector<RunResult> runs = run_schemes(o.jobs, o.base, tell);
  for (int k = 0; k < 4; ++k) {
    const fs::path dir = o.out / "runs" / ("scheme" + std::to_string(k + 1));
    write_result(dir, runs[k], provenance(runs[k].threads, process_command_line()));
    in.results.push_back({k + 1, read_result(dir / "result.json"), dir / "result.json"});
  }

  tell("step 4/6: trend checks against the paper");
  std::vector<nlohmann::json> docs;
  for (const auto& r : in.results) {
    docs.push_back(r.result);
    for (auto& c : run_sanity_checks(r.result, "scheme" + std::to_string(r.scheme))) in.trends.push_back(std::move(c));
  }
  for (auto& c : trend_checks(docs)) in.trends.push_back(std::move(c));

  tell("step 5/6: golden comparison (" + o.golden_dir.string() + ")");
  compare_with_goldens(in, o.golden_dir, tell);

  // The extra sections: determinism, the ensemble (when asked for), the run performance; then the
  // committed studies read at the start.
  for (auto& s : reproduce_extra_sections(in, runs, o.out, o.ensemble_seeds, o.jobs, o.base, tell))
    in.extra.push_back(std::move(s));
  for (const auto& s : committed) in.extra.push_back(s);
  in.extra.push_back(alternatives_report_section());

  tell("step 6/6: writing the report to " + o.out.string());
  write_report(in, o.out);
  return in;
}

}  // namespace rocksph
