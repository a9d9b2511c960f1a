// rocksph reproduce [--out DIR]: the README's main job. Parses its options, calls reproduce_paper
// (verification/report/reproduce.hpp: the checks, the four schemes, the trends, the golden
// comparison, the report) and prints the verdict: exit 0 when every check and comparison passes, 1
// otherwise, with the failures listed at the end.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "solver/params.hpp"
#include "verification/cli/command.hpp"
#include "verification/cli/run_options.hpp"
#include "verification/documents/config.hpp"
#include "verification/report/report.hpp"
#include "verification/report/report_sections.hpp"
#include "verification/report/reproduce.hpp"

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
  ReproduceRequest r;
  r.out = o.out;
  r.jobs = o.jobs;
  r.ensemble_seeds = o.ensemble_seeds;
  r.base = o.config.empty() ? RunParams{} : load_config(o.config);
  r.golden_dir = o.golden_dir.empty() ? reference_dir().path / "golden" : fs::path(o.golden_dir);
  Stage stage(o.quiet);
  const ReportInputs in = reproduce_paper(r, [&](const std::string& line) { stage.say(line); });
  return verdict(in, r.out);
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
