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
// before the first run. The work itself (the runner, file writing, statistics) lives in
// verification/ensemble*.cpp and verification/ensemble/runner.cpp; this file adds the options and MPI.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "solver/params.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/cli/command.hpp"
#include "verification/cli/mpi_comm.hpp"
#include "verification/ensemble/ensemble.hpp"
#include "verification/report/ae_report.hpp"
#include "verification/report/ensemble_report.hpp"
#include "verification/documents/output_set.hpp"
#include "verification/report/report.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/cli/run_options.hpp"

namespace rocksph::cli {
namespace {

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;

struct EnsembleOpts {
  RunOptions run;  // --config, --steps, --threads (per run)
  std::optional<long> seeds;
  std::string seed_list, schemes, shapes;
  std::optional<int> jobs;
  std::string out = "out/ensemble";
  bool quiet = false;
  bool report = false;
};

// ------------------------------------------------------------------------------------ the command
struct Plan {
  std::unique_ptr<OutputLock> lock;  // held from before the first run to the last file
  EnsemblePlan plan;
  std::vector<EnsembleTodo> todo;
  std::vector<std::string> redo_reasons;
};

Plan make_plan(const EnsembleOpts& o) {
  if (o.jobs && *o.jobs < 1) throw InputError("--jobs", "must be >= 1, not " + std::to_string(*o.jobs));
  resolve_threads(o.run, 1);
  if (!o.seeds && o.seed_list.empty())
    throw InputError("--seeds", "give --seeds N (seeds 1..N) or --seed-list S1,S2,...");
  std::vector<std::uint64_t> seeds = o.seeds ? seeds_up_to(*o.seeds) : parse_seed_list(o.seed_list);
  std::vector<EnsembleScheme> schemes =
      !o.shapes.empty() ? parse_shape_list(o.shapes) : parse_scheme_list(o.schemes.empty() ? "1,2,3,4" : o.schemes);
  RunParams base = config_params(o.run);
  validate_options(base, o.run);
  // The output folder must take a file before the first run, not after the last.
  try {
    fs::create_directories(o.out);
    const fs::path probe = fs::path(o.out) / ".rocksph-write-probe";
    write_file_atomic(probe, "");
    fs::remove(probe);
  } catch (const std::exception& e) {
    throw InputError("--out", "cannot write into " + o.out + " (" + e.what() + ")");
  }
  Plan p;
  p.lock = std::make_unique<OutputLock>(o.out, "--out");
  p.plan = plan_ensemble(base, std::move(schemes), std::move(seeds));
  p.todo = ensemble_todo(p.plan, o.out, &p.redo_reasons);
  return p;
}

// DIR/report/: the report of verification/report/report.hpp with the ensemble section; Figs. 2-6 from the
// first seed's run of each scheme when the schemes are the paper's.
void write_ensemble_report(const EnsemblePlan& p, const fs::path& out, const nlohmann::json& doc,
                           const nlohmann::json& prov) {
  ReportInputs in;
  in.title = "rocksph: Weibull-seed ensemble of SHU et al. (2020)";
  in.provenance = prov;
  bool paper_schemes = p.schemes.size() <= 4;
  for (const auto& s : p.schemes) paper_schemes = paper_schemes && s.scheme > 0;
  if (paper_schemes) {
    for (std::size_t k = 0; k < p.schemes.size(); ++k) {
      const fs::path file = out / p.runs[k * p.seeds.size()].dir / "result.json";
      in.results.push_back({p.schemes[k].scheme, read_result(file), file});
    }
  }
  in.extra.push_back(ensemble_report_section(doc, out / "report" / "ensemble"));
  if (!in.results.empty()) in.extra.back().title += " (Figs. 2-6 above: seed " + std::to_string(p.seeds.front()) + ")";
  in.extra.push_back(ae_catalogue_section(doc, in.results, out / "report" / "ae"));
  in.input_files.push_back(out / "ensemble.json");
  write_report(in, out / "report");
}

const Say say_ensemble = progress_to_stderr("ensemble");

void say_plan(const Plan& plan, std::size_t todo, const Comm& comm, int jobs) {
  const auto& p = plan.plan;
  char line[512];
  std::snprintf(line, sizeof line, "%zu schemes x %zu seeds = %zu runs of %ld particles x %d steps; %zu complete, "
                "%zu to do on %s",
                p.schemes.size(), p.seeds.size(), p.runs.size(),
                std::lround(p.base.geometry.width / p.base.geometry.dx) *
                    std::lround(p.base.geometry.height / p.base.geometry.dx),
                p.base.numerics.steps, p.runs.size() - todo, todo,
                comm.active() ? (std::to_string(comm.size()) + " MPI ranks x " + std::to_string(jobs) + " job(s)").c_str()
                              : (std::to_string(jobs) + " job(s)").c_str());
  say_ensemble(line);
  for (const auto& r : plan.redo_reasons) say_ensemble("redo " + r);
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

// Rank 0, after the runs: the statistics from the result.json files on disk, the provenance, the
// report when asked for.
void write_documents(const EnsembleOpts& o, const EnsemblePlan& p, const std::vector<EnsembleTodo>& todo,
                     const nlohmann::json& prov, clock_type::time_point start, EnsembleRecord& rec) {
  const nlohmann::json ensemble = finish_ensemble(p, todo, o.out, prov, start, rec);
  if (o.report) write_ensemble_report(p, o.out, ensemble, prov);
  if (o.quiet) return;
  char line[512];
  std::snprintf(line, sizeof line, "%zu runs done in %.1f s (%.3g M particle-steps/s), %zu kept; wrote %s",
                todo.size(), rec.wall_seconds, rec.wall_seconds > 0 ? rec.work_done / rec.wall_seconds * 1e-6 : 0.0,
                p.runs.size() - todo.size(), (fs::path(o.out) / "ensemble.json").c_str());
  say_ensemble(line);
  say_trends(ensemble);
}

int ensemble_command(const EnsembleOpts& o) {
  const auto start = clock_type::now();
  // Provenance before MPI starts (it runs git through popen).
  const int threads = o.run.threads && *o.run.threads > 0 ? *o.run.threads : 1;
  const nlohmann::json prov = provenance(threads, process_command_line());
  Comm comm;
  const bool root = comm.rank() == 0;

  // --- 1. Rank 0 plans and decides what is left to do; every rank learns the to-do list. --------
  Plan plan;
  const auto shared = share_todo(comm, [&] {
    plan = make_plan(o);
    return plan.todo;
  });
  if (!shared) return 0;
  const std::vector<EnsembleTodo>& todo = *shared;
  const int jobs = o.jobs ? *o.jobs
                          : (comm.active() ? 1 : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  if (root && !o.quiet) say_plan(plan, todo.size(), comm, jobs);

  // --- 2. The runs: this rank's share, round-robin over the sorted to-do list. ------------------
  EnsembleExecution exec;
  exec.jobs = jobs;
  exec.threads = threads;
  exec.provenance = prov;
  exec.host = host_name();
  if (root && !o.quiet) exec.say = say_ensemble;
  EnsembleRecord rec;
  try {
    rec.done = execute_ensemble(todo, o.out, exec, transport_of(comm));
    if (!root) return 0;
    // --- 3. Rank 0: the statistics, from the result.json files on disk. ------------------------
    rec.mode = comm.active() ? "mpi" : "local";
    rec.ranks = comm.size();
    rec.jobs = jobs;
    rec.threads = threads;
    write_documents(o, plan.plan, todo, prov, start, rec);
  } catch (const std::exception& e) {
    if (comm.active()) comm.abort(e.what());
    throw;
  }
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
