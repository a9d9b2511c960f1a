// rocksph ensemble: the paper's schemes over many Weibull seeds.
//   rocksph ensemble --seeds N | --seed-list 1,7,99  [--schemes 1,2,3,4 | --shapes 2.5,3]
//                    [--jobs J] [--out DIR] [--config FILE.json] [--steps N] [--threads T] [--quiet]
//   mpirun -np K rocksph ensemble ...   (a build with ROCKSPH_MPI=ON)
// Each (scheme, seed) run writes DIR/<scheme>/seed<N>/{curve.csv, ae.csv, result.json} (result.json
// last, atomically); then DIR/ensemble.json (deterministic: statistics and verdicts only) and
// DIR/provenance.json (build, hosts, timings). An interrupted ensemble resumes: runs whose
// result.json reads back complete with the planned parameters are kept, the rest redone.
//
// Locally, runs go to --jobs worker threads, each run on --threads OpenMP threads (default 1), so
// the results do not depend on the job count. Under mpirun (OMPI_COMM_WORLD_SIZE set) rank 0 plans,
// broadcasts the to-do list, runs take turns over the ranks (round-robin over the sorted to-do
// list), each rank sends its result files' text to rank 0 with MPI, and rank 0 writes every file:
// the ranks need no shared filesystem. All MPI calls are made by each rank's main thread. An error on
// any rank ends every rank (MPI_Abort) after one line on stderr; the tests inject one with
// ROCKSPH_ENSEMBLE_FAIL_RANK=R (rank R fails its first run). Rank 0 holds DIR's output lock from
// before the first run. The work itself (the plan's sharing, the runner, file writing, statistics)
// lives in verification/ensemble/ (run_ensemble, ensemble_run.hpp); this file reads the options,
// starts MPI (mpi_comm.hpp) and prints.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "solver/params.hpp"
#include "verification/cli/command.hpp"
#include "verification/cli/mpi_comm.hpp"
#include "verification/cli/run_options.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/ensemble/ensemble_plan.hpp"
#include "verification/ensemble/ensemble_run.hpp"
#include "verification/report/ensemble_report.hpp"

namespace rocksph::cli {
namespace {

namespace fs = std::filesystem;

struct EnsembleOpts {
  RunOptions run;  // --config, --steps, --threads (per run)
  std::optional<long> seeds;
  std::string seed_list, schemes, shapes;
  std::optional<int> jobs;
  std::string out = "out/ensemble";
  bool quiet = false;
  bool report = false;
};

// The options as the ensemble's plan (rank 0, inside run_ensemble: their errors are its one line).
EnsemblePlan plan_of(const EnsembleOpts& o) {
  resolve_threads(o.run, 1);
  if (!o.seeds && o.seed_list.empty())
    throw InputError("--seeds", "give --seeds N (seeds 1..N) or --seed-list S1,S2,...");
  std::vector<std::uint64_t> seeds = o.seeds ? seeds_up_to(*o.seeds) : parse_seed_list(o.seed_list);
  std::vector<EnsembleScheme> schemes =
      !o.shapes.empty() ? parse_shape_list(o.shapes) : parse_scheme_list(o.schemes.empty() ? "1,2,3,4" : o.schemes);
  RunParams base = config_params(o.run);
  validate_options(base, o.run);
  return plan_ensemble(base, std::move(schemes), std::move(seeds));
}

// The trends' verdicts, one line each, with every comparison's.
void say_trends(const nlohmann::json& doc) {
  for (const auto& t : doc.at("trends")) {
    std::string pairs;
    for (const auto& c : t.at("comparisons"))
      pairs += (pairs.empty() ? "" : ", ") +
               (c.contains("scheme") ? c.at("scheme").get<std::string>()
                                     : c.at("from").get<std::string>() + "->" + c.at("to").get<std::string>()) +
               " " + c.at("verdict").get<std::string>();
    std::cerr << "  " << t.at("name").get<std::string>() << ": "
              << (t.at("verdict").is_null() ? "-" : t.at("verdict").get<std::string>()) << " (" << pairs << ")\n";
  }
  std::cerr << std::flush;
}

int ensemble_command(const EnsembleOpts& o) {
  const Say say = progress_to_stderr("ensemble");
  EnsembleJob job;
  job.out = o.out;
  job.jobs = o.jobs;
  job.threads = o.run.threads && *o.run.threads > 0 ? *o.run.threads : 1;
  job.provenance = provenance(job.threads, process_command_line());  // before MPI starts (it runs git through popen)
  if (!o.quiet) job.say = say;
  Comm comm;
  const std::optional<EnsembleDone> done = run_ensemble([&] { return plan_of(o); }, job, comm);
  if (!done) return 0;
  if (o.report) write_ensemble_report(done->plan, o.out, done->document, job.provenance);
  if (o.quiet) return 0;
  const EnsembleRecord& rec = done->record;
  char line[512];
  std::snprintf(line, sizeof line, "%zu runs done in %.1f s (%.3g M particle-steps/s), %zu kept; wrote %s",
                rec.done_now, rec.wall_seconds, rec.wall_seconds > 0 ? rec.work_done / rec.wall_seconds * 1e-6 : 0.0,
                rec.runs - rec.done_now, (fs::path(o.out) / "ensemble.json").c_str());
  say(line);
  say_trends(done->document);
  return 0;
}

const bool registered_ensemble = register_command(
    "ensemble",
    "Run the schemes over many Weibull seeds (local jobs or MPI) and judge the paper's trends with confidence",
    [](CLI::App& sub) {
      auto o = std::make_shared<EnsembleOpts>();
      add_reference_option(sub);
      auto* seeds = add_seeds_option(sub, o->seeds, "Seeds 1..N");
      sub.add_option("--seed-list", o->seed_list, "Seeds as a list, e.g. 1,7,99 (instead of --seeds)")
          ->type_name("LIST")
          ->excludes(seeds);
      auto* schemes = sub.add_option("--schemes", o->schemes, "The paper's schemes, e.g. 1,2,3,4 (the default)")
                          ->type_name("LIST");
      sub.add_option("--shapes", o->shapes, "Weibull shapes m, e.g. 2.5,3 (instead of --schemes)")
          ->type_name("LIST")
          ->excludes(schemes);
      add_jobs_option(sub, o->jobs, "Runs at a time (local default: all cores; under mpirun: per rank, default 1)");
      add_config_options(sub, o->run);
      add_threads_option(sub, o->run.threads, "OpenMP threads per run (default 1: runs are spread over --jobs)");
      add_out_option(sub, o->out, "Output folder (default out/ensemble)");
      add_quiet_flag(sub, o->quiet, "No progress lines (errors are still reported)");
      sub.add_flag("--report", o->report,
                   "Also write DIR/report/ (report.md, report.html, figures/) with the ensemble section");
      sub.footer(mpi_built ? "MPI: built in (ROCKSPH_WITH_MPI); launch with mpirun -np K rocksph ensemble ..."
                           : "MPI: not in this build (configure with -DROCKSPH_MPI=ON); runs locally");
      return std::function<int()>([o] { return ensemble_command(*o); });
    });

}  // namespace
}  // namespace rocksph::cli
