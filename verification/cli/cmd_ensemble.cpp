// rocksph ensemble: the paper's schemes over many Weibull seeds (issue 6).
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
// ROCKSPH_ENSEMBLE_FAIL_RANK=R (rank R fails its first run). The work itself (worker threads, file
// writing, statistics) lives in verification/ensemble.cpp; this file adds the options and MPI.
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

#ifdef ROCKSPH_WITH_MPI
#include <mpi.h>
#endif

#include "solver/params.hpp"
#include "verification/cli/command.hpp"
#include "verification/ensemble.hpp"
#include "verification/ensemble_report.hpp"
#include "verification/report.hpp"
#include "verification/result_io.hpp"
#include "verification/provenance.hpp"
#include "verification/run_options.hpp"

namespace rocksph::cli {
namespace {

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;

#ifdef ROCKSPH_WITH_MPI
constexpr bool mpi_built = true;
#else
constexpr bool mpi_built = false;
#endif

struct EnsembleOpts {
  RunOptions run;  // --config, --steps, --threads (per run)
  std::optional<long> seeds;
  std::string seed_list, schemes, shapes;
  std::optional<int> jobs;
  std::string out = "out/ensemble";
  bool quiet = false;
  bool report = false;
};

// ------------------------------------------------------------------------------------ MPI
// Started only when built with MPI and launched by mpirun; otherwise one local "rank".
class Comm {
 public:
  Comm() {
#ifdef ROCKSPH_WITH_MPI
    if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE")) {
      int provided = 0;
      MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
      MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
      MPI_Comm_size(MPI_COMM_WORLD, &size_);
      active_ = true;
    }
#endif
  }
  ~Comm() {
#ifdef ROCKSPH_WITH_MPI
    if (active_) MPI_Finalize();
#endif
  }
  Comm(const Comm&) = delete;
  Comm& operator=(const Comm&) = delete;

  bool active() const { return active_; }
  int rank() const { return rank_; }
  int size() const { return size_; }

  // Rank 0's value of s on every rank.
  void broadcast(std::string& s) {
#ifdef ROCKSPH_WITH_MPI
    if (!active_) return;
    unsigned long long n = s.size();
    MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
    s.resize(n);
    if (n > 0) MPI_Bcast(s.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
#else
    (void)s;
#endif
  }
  void broadcast(int& v) {
#ifdef ROCKSPH_WITH_MPI
    if (active_) MPI_Bcast(&v, 1, MPI_INT, 0, MPI_COMM_WORLD);
#else
    (void)v;
#endif
  }
  void send_to_root(const std::string& s) {
#ifdef ROCKSPH_WITH_MPI
    MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, 0, result_tag, MPI_COMM_WORLD);
#else
    (void)s;
#endif
  }
  // A message from another rank, if one is waiting.
  std::optional<std::string> try_receive() {
#ifdef ROCKSPH_WITH_MPI
    if (!active_) return std::nullopt;
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, result_tag, MPI_COMM_WORLD, &flag, &st);
    if (!flag) return std::nullopt;
    int count = 0;
    MPI_Get_count(&st, MPI_CHAR, &count);
    std::string s(static_cast<std::size_t>(count), '\0');
    MPI_Recv(s.data(), count, MPI_CHAR, st.MPI_SOURCE, result_tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return s;
#else
    return std::nullopt;
#endif
  }
  // One line on stderr, then every rank stops (an error on one rank must not leave the others
  // waiting for it).
  [[noreturn]] void abort(const std::string& what) {
    std::fprintf(stderr, "rocksph: error: rank %d: %s\n", rank_, what.c_str());
    std::fflush(stderr);
#ifdef ROCKSPH_WITH_MPI
    if (active_) MPI_Abort(MPI_COMM_WORLD, 1);
#endif
    std::_Exit(1);
  }

 private:
  static constexpr int result_tag = 6;
  bool active_ = false;
  int rank_ = 0, size_ = 1;
};

// ------------------------------------------------------------------------------------ the command
struct Plan {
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
  Plan p;
  p.plan = plan_ensemble(base, std::move(schemes), std::move(seeds));
  p.todo = ensemble_todo(p.plan, o.out, &p.redo_reasons);
  return p;
}

// DIR/report/: the report of verification/report.hpp with the ensemble section; Figs. 2-6 from the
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
  in.input_files.push_back(out / "ensemble.json");
  write_report(in, out / "report");
}

void say(const std::string& line) { std::cerr << "ensemble: " << line << "\n" << std::flush; }

int ensemble_command(const EnsembleOpts& o) {
  const auto start = clock_type::now();
  // Provenance before MPI starts (it runs git through popen).
  const int threads = o.run.threads && *o.run.threads > 0 ? *o.run.threads : 1;
  const nlohmann::json prov = provenance(threads, process_command_line());
  Comm comm;
  const bool root = comm.rank() == 0;

  // --- 1. Rank 0 plans and decides what is left to do; every rank learns the to-do list. --------
  Plan plan;
  int status = 0;
  std::string message;
  std::exception_ptr planning_error;
  if (root) {
    try {
      plan = make_plan(o);
      if (comm.active()) message = todo_to_text(plan.todo);
    } catch (const InputError& e) {
      status = 2, message = e.what(), planning_error = std::current_exception();
    } catch (const std::exception& e) {
      status = 1, message = e.what(), planning_error = std::current_exception();
    }
  }
  comm.broadcast(status);
  if (status != 0) {
    if (root) std::rethrow_exception(planning_error);
    // Rank 0 reports the error and sets mpirun's exit status. The other ranks end cleanly: a
    // non-zero exit here would let mpirun kill rank 0 before its error line reaches stderr.
    return 0;
  }
  comm.broadcast(message);
  std::vector<EnsembleTodo> todo;
  try {
    todo = root ? plan.todo : todo_from_text(message);
  } catch (const std::exception& e) {
    comm.abort(std::string("cannot read the to-do list: ") + e.what());
  }
  const int jobs = o.jobs ? *o.jobs
                          : (comm.active() ? 1 : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  if (root && !o.quiet) {
    const auto& p = plan.plan;
    char line[512];
    std::snprintf(line, sizeof line, "%zu schemes x %zu seeds = %zu runs of %ld particles x %d steps; %zu complete, "
                  "%zu to do on %s",
                  p.schemes.size(), p.seeds.size(), p.runs.size(),
                  std::lround(p.base.geometry.width / p.base.geometry.dx) *
                      std::lround(p.base.geometry.height / p.base.geometry.dx),
                  p.base.numerics.steps, p.runs.size() - todo.size(), todo.size(),
                  comm.active() ? (std::to_string(comm.size()) + " MPI ranks x " + std::to_string(jobs) + " job(s)").c_str()
                                : (std::to_string(jobs) + " job(s)").c_str());
    say(line);
    for (const auto& r : plan.redo_reasons) say("redo " + r);
  }

  // --- 2. The runs: this rank's share, round-robin over the sorted to-do list. ------------------
  EnsembleExecution exec;
  exec.jobs = jobs;
  exec.threads = threads;
  exec.provenance = prov;
  exec.host = host_name();
  if (root && !o.quiet) exec.say = say;
  EnsembleTransport transport;
  transport.rank = comm.rank();
  transport.size = comm.size();
  transport.send = [&](const std::string& s) { comm.send_to_root(s); };
  transport.receive = [&] { return comm.try_receive(); };
  EnsembleRecord rec;
  try {
    rec.done = execute_ensemble(todo, o.out, exec, transport);
  } catch (const std::exception& e) {
    if (comm.active()) comm.abort(e.what());
    throw;
  }
  if (!root) return 0;

  // --- 3. Rank 0: the statistics, from the result.json files on disk. --------------------------
  try {
    const auto& p = plan.plan;
    nlohmann::json hashes = nlohmann::json::object();
    const std::string text = write_ensemble_json(p, o.out, &hashes);
    rec.mode = comm.active() ? "mpi" : "local";
    rec.ranks = comm.size();
    rec.jobs = jobs;
    rec.threads = threads;
    rec.runs = p.runs.size();
    rec.done_now = todo.size();
    for (const auto& t : todo) rec.work_done += t.work;
    rec.wall_seconds = std::chrono::duration<double>(clock_type::now() - start).count();
    write_ensemble_provenance(o.out, prov, rec, text, hashes);
    if (o.report) write_ensemble_report(p, o.out, nlohmann::json::parse(text), prov);

    if (!o.quiet) {
      char line[512];
      std::snprintf(line, sizeof line, "%zu runs done in %.1f s (%.3g M particle-steps/s), %zu kept; wrote %s",
                    todo.size(), rec.wall_seconds, rec.wall_seconds > 0 ? rec.work_done / rec.wall_seconds * 1e-6 : 0.0,
                    p.runs.size() - todo.size(), (fs::path(o.out) / "ensemble.json").c_str());
      say(line);
      const auto doc = nlohmann::json::parse(text);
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
  } catch (const std::exception& e) {
    if (comm.active()) comm.abort(e.what());
    throw;
  }
  return 0;
}

const bool registered = register_command(
    "ensemble",
    "Run the schemes over many Weibull seeds (local jobs or MPI) and judge the paper's trends with confidence",
    [](CLI::App& sub) {
      auto o = std::make_shared<EnsembleOpts>();
      auto* seeds = sub.add_option("--seeds", o->seeds, "Seeds 1..N");
      sub.add_option("--seed-list", o->seed_list, "Seeds as a list, e.g. 1,7,99 (instead of --seeds)")
          ->type_name("LIST")
          ->excludes(seeds);
      auto* schemes = sub.add_option("--schemes", o->schemes, "The paper's schemes, e.g. 1,2,3,4 (the default)")
                          ->type_name("LIST");
      sub.add_option("--shapes", o->shapes, "Weibull shapes m, e.g. 2.5,3 (instead of --schemes)")
          ->type_name("LIST")
          ->excludes(schemes);
      sub.add_option("--jobs", o->jobs,
                     "Runs at a time (local default: all cores; under mpirun: per rank, default 1)");
      add_config_options(sub, o->run);
      add_threads_option(sub, o->run, "OpenMP threads per run (default 1: runs are spread over --jobs)");
      sub.add_option("--out", o->out, "Output folder (default out/ensemble)");
      sub.add_flag("--quiet", o->quiet, "No progress lines (errors are still reported)");
      sub.add_flag("--report", o->report,
                   "Also write DIR/report/ (report.md, report.html, figures/) with the ensemble section");
      sub.footer(mpi_built ? "MPI: built in (ROCKSPH_WITH_MPI); launch with mpirun -np K rocksph ensemble ..."
                           : "MPI: not in this build (configure with -DROCKSPH_MPI=ON); runs locally");
      return std::function<int()>([o] { return ensemble_command(*o); });
    });

}  // namespace
}  // namespace rocksph::cli
