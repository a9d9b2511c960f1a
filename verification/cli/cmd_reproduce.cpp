// rocksph reproduce [--out DIR]: the README's main job. Re-runs the paper, checks it, writes the report.
//   1. parse options
//   2. verify: the analytic and elastic checks
//   3. run the four schemes on the reference seed through the runner, --jobs at a time (one thread
//      each: results that cannot depend on the thread count)
//   4. the trend and sanity checks on the four results
//   5. the golden comparison of each scheme (reference/golden/scheme<N>.json)
//   6. write the report (Markdown, HTML, figures, provenance.json)
// Exit 0 when every check and comparison passes, 1 otherwise, with the failures listed at the end.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "solver/fingerprint.hpp"
#include "solver/params.hpp"
#include "solver/run.hpp"
#include "verification/report/alternatives_section.hpp"
#include "verification/checks/analytic_checks.hpp"
#include "verification/cli/command.hpp"
#include "verification/documents/config.hpp"
#include "verification/cli/run_options.hpp"
#include "verification/checks/elastic_checks.hpp"
#include "verification/golden/golden.hpp"
#include "verification/documents/output_set.hpp"
#include "verification/checks/paper.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/report/report.hpp"
#include "verification/report/report_sections.hpp"
#include "verification/cli/reproduce_extras.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/ensemble/runner.hpp"
#include "verification/checks/trends.hpp"

namespace rocksph::cli {
namespace {

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;

struct ReproduceOpts {
  std::string out = "out/report";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string golden_dir;  // default: golden/ of the reference folder
  int ensemble_seeds = 8;
  bool quiet = false;
  std::string config;  // parameters over the defaults: the report of another rule or reading
};

class Stage {
 public:
  explicit Stage(bool quiet) : quiet_(quiet), start_(clock_type::now()) {}
  void say(const std::string& what) {
    if (quiet_) return;
    const double t = std::chrono::duration<double>(clock_type::now() - start_).count();
    std::lock_guard<std::mutex> lock(mutex_);
    std::cerr << "reproduce [" << static_cast<int>(t) << " s] " << what << "\n";
  }

 private:
  bool quiet_;
  clock_type::time_point start_;
  std::mutex mutex_;
};

// The four schemes on the reference seed: an ensemble of one seed, one thread per run.
std::vector<RunResult> run_schemes(int jobs, const RunParams& base, Stage& stage) {
  const std::vector<PlannedRun> plan = reference_runs({1, 2, 3, 4}, base);
  RunnerOptions options;
  options.jobs = jobs;
  options.threads = 1;
  options.started = [&](std::size_t k) {
    stage.say("scheme " + std::to_string(k + 1) + " (m = " +
              std::to_string(plan[k].params.heterogeneity.weibull_m).substr(0, 3) + ") started");
  };
  options.finished = [&](std::size_t k, RunResult& r) {
    const auto& s = r.summary;
    stage.say("scheme " + std::to_string(k + 1) + " done in " + std::to_string(static_cast<int>(r.wall_seconds)) +
              " s: peak " + std::to_string(s.peak_stress / 1e6).substr(0, 5) + " MPa, AE " + std::to_string(s.ae_total) +
              ", fingerprint " + fingerprint_hex(s.fingerprint));
  };
  return run_plan(plan, std::move(options));
}

// A paper trend this field does not reproduce is a finding, reported in the report and here; the
// exit status counts what must hold for the software to be right: the checks, each run's sanity
// and the golden comparison.
int verdict(const ReportInputs& in, const fs::path& out) {
  const ReportVerdict v = report_verdict(in);
  std::vector<std::string> failures, not_reproduced;
  for (const Check* c : v.failed_verify) failures.push_back("verify " + c->name);
  for (const Check* c : v.failed_sanity) failures.push_back("sanity " + c->name);
  for (const GoldenComparison* g : v.failed_golden)
    for (const auto& m : g->moved) failures.push_back("golden scheme " + std::to_string(g->scheme) + ": " + m);
  for (const Check* c : v.findings) not_reproduced.push_back(c->name + ": " + c->note);
  std::cout << "report: " << (out / "report.md").string() << " and " << (out / "report.html").string() << "\n";
  for (const auto& t : not_reproduced) std::cout << "not reproduced with this cohesion field: " << t << "\n";
  if (failures.empty()) {
    std::cout << "reproduce: every check and comparison passed\n";
    return 0;
  }
  std::cout << "reproduce: " << failures.size() << " failed:\n";
  for (const auto& f : failures) std::cout << "  " << f << "\n";
  return 1;
}

int reproduce(const ReproduceOpts& o) {
  if (o.jobs < 1) throw InputError("--jobs", "must be >= 1");
  if (o.ensemble_seeds < 0) throw InputError("--ensemble-seeds", "must be >= 0");
  const RunParams base = o.config.empty() ? RunParams{} : load_config(o.config);
  Stage stage(o.quiet);
  const fs::path out(o.out);
  // A second reproduce into the same folder is refused before anything is computed; each run's
  // files are then replaced as one set (write_result).
  try {
    fs::create_directories(out);
  } catch (const std::exception& e) {
    throw InputError("--out", "cannot write into " + out.string() + " (" + e.what() + ")");
  }
  const OutputLock lock(out, "--out");
  const fs::path golden_dir = o.golden_dir.empty() ? reference_dir().path / "golden" : fs::path(o.golden_dir);
  ReportInputs in;
  in.provenance = provenance(1, process_command_line());

  // 2. verify
  stage.say("step 2/6: analytic and elastic checks");
  in.verify = analytic_checks();
  for (auto& c : elastic_checks(o.jobs)) in.verify.push_back(std::move(c));

  // 3. the four schemes
  stage.say("step 3/6: the four schemes, " + std::to_string(std::min(o.jobs, 4)) + " at a time");
  std::vector<RunResult> runs = run_schemes(o.jobs, base, stage);
  for (int k = 0; k < 4; ++k) {
    const fs::path dir = out / "runs" / ("scheme" + std::to_string(k + 1));
    write_result(dir, runs[k], provenance(runs[k].threads, process_command_line()));
    in.results.push_back({k + 1, read_result(dir / "result.json"), dir / "result.json"});
  }

  // 4. trends and per-run sanity
  stage.say("step 4/6: trend checks against the paper");
  std::vector<nlohmann::json> docs;
  for (const auto& r : in.results) {
    docs.push_back(r.result);
    for (auto& c : run_sanity_checks(r.result, "scheme" + std::to_string(r.scheme))) in.trends.push_back(std::move(c));
  }
  for (auto& c : trend_checks(docs)) in.trends.push_back(std::move(c));

  // 5. goldens
  stage.say("step 5/6: golden comparison (" + golden_dir.string() + ")");
  const fs::path tolerances_path = default_tolerances_path();
  const nlohmann::json tolerances = load_json_file(tolerances_path);
  in.input_files.push_back(tolerances_path);
  for (const auto& r : in.results) {
    const fs::path g = golden_dir / ("scheme" + std::to_string(r.scheme) + ".json");
    if (!fs::exists(g)) {
      stage.say("no golden " + g.string() + ": scheme " + std::to_string(r.scheme) + " not compared");
      continue;
    }
    in.input_files.push_back(g);
    GoldenComparison c = compare_to_golden(r.result, load_json_file(g), tolerances);
    c.label = r.file.string() + " vs " + g.string();
    in.golden.push_back(std::move(c));
  }

  // Extra sections: determinism, the ensemble (when asked for), the run performance.
  for (auto& s : reproduce_extra_sections(in, runs, out, o.ensemble_seeds, o.jobs, base,
                                          [&](const std::string& m) { stage.say(m); }))
    in.extra.push_back(std::move(s));
  in.extra.push_back(alternatives_report_section());  // the committed alternatives study (reference/alternatives)

  // 6. the report
  stage.say("step 6/6: writing the report to " + out.string());
  write_report(in, out);

  return verdict(in, out);
}

const bool registered_reproduce = register_command(
    "reproduce", "Re-run the paper's four schemes, check them, and write the reproducibility report",
    [](CLI::App& sub) {
      auto o = std::make_shared<ReproduceOpts>();
      add_reference_option(sub);
      add_out_option(sub, o->out, "Report folder")->capture_default_str();
      add_jobs_option(sub, o->jobs, "Runs at once (each single-threaded)")->capture_default_str();
      sub.add_option("--golden-dir", o->golden_dir, "Goldens to compare with (default golden/ of the reference folder)");
      sub.add_option("--ensemble-seeds", o->ensemble_seeds, "Seeds of the ensemble section (0: none)")
          ->capture_default_str();
      add_quiet_flag(sub, o->quiet, "No progress lines");
      // The paper's schemes under another configuration, e.g. {"material": {"rule": "hold_sigma3"}}:
      // the golden comparison then shows what moved (exit 1 when anything did).
      add_config_file_option(sub, o->config, "JSON parameters over the defaults for every run (default: none)");
      return std::function<int()>([o] { return reproduce(*o); });
    });

}  // namespace
}  // namespace rocksph::cli
