// rocksph bless --reason "..." [--schemes 1,2,3,4] [--threads N] [--out-dir DIR]
// rocksph bless --ensemble --reason "..." [--seeds N0] [--jobs J] [--work DIR] [--out-dir DIR]
// Re-runs the paper's schemes in-process and writes DIR/scheme<N>.json (schema rocksph.golden/1);
// with --ensemble, runs seeds 1..N0 of every scheme through the ensemble runner (resumable in
// --work) and writes DIR/ensemble.json (rocksph.golden_ensemble/1), the statistical gate's golden.
// A person blesses, with a reason: refused under CI (CI=true) and without a reason. Every run
// finishes before any file is written, so a failed run leaves the old goldens in place. The
// tolerance rules (reference/tolerances.json) are never touched here.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "solver/params.hpp"
#include "solver/run.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/documents/config.hpp"
#include "verification/cli/command.hpp"
#include "verification/cli/run_options.hpp"
#include "verification/ensemble/ensemble.hpp"
#include "verification/golden/golden.hpp"
#include "verification/golden/golden_bless.hpp"
#include "verification/ensemble/golden_ensemble.hpp"
#include "verification/checks/paper.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/ensemble/runner.hpp"

namespace rocksph::cli {
namespace {

namespace fs = std::filesystem;

struct BlessOpts {
  std::string reason;
  std::vector<int> schemes{1, 2, 3, 4};
  int threads = 0;
  std::string out_dir;
  bool ensemble = false;
  long seeds = 24;
  int jobs = 2;
  std::string work = "out/bless-ensemble";
  std::string config;
};

int bless_ensemble(const BlessOpts& o, const fs::path& dir) {
  const RunParams base = o.config.empty() ? RunParams{} : params_from_json(read_json_file(o.config, "--config"));
  const GoldenEnsemble g = bless_golden_ensemble(base, o.seeds, o.work, o.jobs, o.reason, progress_to_stderr("bless"));
  const fs::path file = dir / "ensemble.json";
  write_file_atomic(file, ensemble_json_text(golden_ensemble_json(g)));
  std::cout << "blessed into " << file.string() << " (" << g.schemes.size() << " schemes x " << g.seeds.size()
            << " seeds; runs in " << o.work << ")\n";
  return 0;
}

int bless(const BlessOpts& o) {
  check_bless_allowed(o.reason);
  if (o.schemes.empty()) throw InputError("--schemes", "no scheme given");
  for (int n : o.schemes) {
    try {
      scheme_shape(n);
    } catch (const InputError&) {
      throw InputError("--schemes", std::to_string(n) + " is not a scheme (1-4)");
    }
  }
  // The goldens go into the reference folder this command resolved (or the --out-dir named), and
  // nowhere else; each line written says where.
  const ReferenceDir ref = reference_dir();
  const fs::path dir = o.out_dir.empty() ? ref.path / "golden" : fs::absolute(o.out_dir);
  std::cerr << "bless: reference folder " << ref.path.string() << " (" << ref.chosen_by << ")"
            << (o.out_dir.empty() ? "" : "; goldens into --out-dir " + dir.string()) << "\n";
  if (o.ensemble) return bless_ensemble(o, dir);

  // All runs first: the schemes on the reference seed, one at a time; then the goldens, what
  // changed against the old ones, and only then every write.
  const std::vector<PlannedRun> plan = reference_runs(o.schemes);
  std::vector<nlohmann::json> results(plan.size());
  RunnerOptions runs;
  runs.threads = o.threads;
  runs.started = [&](std::size_t k) {
    std::cerr << "bless: running scheme " << o.schemes[k] << " (m = " << plan[k].params.heterogeneity.weibull_m << ")\n";
  };
  runs.finished = [&](std::size_t k, RunResult& r) {
    results[k] = result_to_json(r, provenance(r.threads, process_command_line()));
  };
  run_plan(plan, std::move(runs));
  const std::vector<SchemeGolden> goldens = scheme_goldens(results, o.schemes, o.reason, dir, default_tolerances_path());
  for (const SchemeGolden& g : goldens)
    if (!g.against_old.empty()) std::cerr << "bless: scheme " << g.scheme << " against the old golden: " << g.against_old << "\n";
  write_scheme_goldens(goldens);
  for (const SchemeGolden& g : goldens) std::cout << "blessed into " << g.file.string() << "\n";
  return 0;
}

const bool registered_bless = register_command(
    "bless", "Re-run the paper's schemes and write their goldens (a person, with a reason; refused under CI)",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<BlessOpts>();
      add_reference_option(sub);
      sub.add_option("--reason", o->reason, "why the goldens change (recorded in each golden)")->required();
      sub.add_option("--schemes", o->schemes, "schemes to bless, comma-separated (default 1,2,3,4)")->delimiter(',');
      add_threads_option(sub, o->threads, "OpenMP threads (0: default; results are identical for any count)");
      sub.add_option("--out-dir", o->out_dir, "where scheme<N>.json go (default: golden/ of the reference folder, see --reference)");
      CLI::Option* ensemble =
          sub.add_flag("--ensemble", o->ensemble, "bless the golden ensemble (ensemble.json) for rocksph gate instead");
      // Without --ensemble these were ignored: `bless --config FILE` blessed the default schemes (issue 24).
      add_seeds_option(sub, o->seeds, "with --ensemble: seeds 1..N0 (default 24)")->needs(ensemble);
      add_config_file_option(sub, o->config, "with --ensemble: reference parameters over the defaults (gate --base)")
          ->needs(ensemble);
      add_jobs_option(sub, o->jobs, "with --ensemble: runs at a time (default 2)")->needs(ensemble);
      sub.add_option("--work", o->work, "with --ensemble: where the runs go, resumable (default out/bless-ensemble)")
          ->needs(ensemble);
      return [o]() { return bless(*o); };
    });

}  // namespace
}  // namespace rocksph::cli
