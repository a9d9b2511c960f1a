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
// ROCKSPH_ENSEMBLE_FAIL_RANK=R (rank R fails its first run).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#ifdef ROCKSPH_WITH_MPI
#include <mpi.h>
#endif

#include "solver/params.hpp"
#include "solver/run.hpp"
#include "verification/atomic_file.hpp"
#include "verification/cli/command.hpp"
#include "verification/config.hpp"
#include "verification/ensemble.hpp"
#include "verification/provenance.hpp"
#include "verification/result_io.hpp"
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

// ------------------------------------------------------------------------------------ runs
struct Todo {
  std::size_t run = 0;  // index into plan.runs
  std::string dir;      // relative to DIR
  RunParams params;
  long work = 0;        // particle-steps
};

long particles_of(const RunParams& p) {
  return std::lround(p.geometry.width / p.geometry.dx) * std::lround(p.geometry.height / p.geometry.dx);
}

// The files of one finished run, as text, with what the progress line shows.
struct Finished {
  std::size_t todo = 0;  // index into the to-do list
  int rank = 0;
  std::string host;
  double wall = 0, peak_MPa = 0;
  long ae = 0;
  std::string result, curve, ae_csv;
};

// Packed for MPI: a JSON header line, then the three texts back to back.
std::string pack(const Finished& f) {
  nlohmann::json h = {{"todo", f.todo}, {"rank", f.rank}, {"host", f.host}, {"wall", f.wall},
                      {"peak_MPa", f.peak_MPa}, {"ae", f.ae},
                      {"sizes", {f.result.size(), f.curve.size(), f.ae_csv.size()}}};
  return h.dump() + "\n" + f.result + f.curve + f.ae_csv;
}

Finished unpack(const std::string& s) {
  const auto nl = s.find('\n');
  if (nl == std::string::npos) throw std::runtime_error("malformed result message from a rank");
  const auto h = nlohmann::json::parse(s.substr(0, nl));
  Finished f;
  f.todo = h.at("todo").get<std::size_t>();
  f.rank = h.at("rank").get<int>();
  f.host = h.at("host").get<std::string>();
  f.wall = h.at("wall").get<double>();
  f.peak_MPa = h.at("peak_MPa").get<double>();
  f.ae = h.at("ae").get<long>();
  const auto sizes = h.at("sizes").get<std::vector<std::size_t>>();
  std::size_t pos = nl + 1;
  if (sizes.size() != 3 || pos + sizes[0] + sizes[1] + sizes[2] != s.size())
    throw std::runtime_error("truncated result message from rank " + std::to_string(f.rank));
  f.result = s.substr(pos, sizes[0]);
  f.curve = s.substr(pos + sizes[0], sizes[1]);
  f.ae_csv = s.substr(pos + sizes[0] + sizes[1], sizes[2]);
  return f;
}

struct Cancelled {};

// This rank's runs on `jobs` worker threads. Workers make no MPI calls: finished runs queue up for
// the main thread.
class Pool {
 public:
  Pool(std::vector<std::size_t> mine, const std::vector<Todo>& todo, int jobs, int threads, int rank,
       std::string host, nlohmann::json prov)
      : mine_(std::move(mine)), todo_(todo), threads_(threads), rank_(rank), host_(std::move(host)),
        prov_(std::move(prov)), progress_(static_cast<std::size_t>(std::max(1, jobs))) {
    const int n = std::min<int>(std::max(1, jobs), static_cast<int>(mine_.size()));
    for (int w = 0; w < n; ++w) workers_.emplace_back([this, w] { work(w); });
  }
  ~Pool() {
    stop_ = true;
    for (auto& t : workers_)
      if (t.joinable()) t.join();
  }

  // Waits up to `wait` for a finished run.
  std::optional<Finished> next(std::chrono::milliseconds wait) {
    std::unique_lock lock(mutex_);
    cv_.wait_for(lock, wait, [&] { return !done_.empty() || error_; });
    if (error_) std::rethrow_exception(error_);
    if (done_.empty()) return std::nullopt;
    Finished f = std::move(done_.front());
    done_.pop_front();
    return f;
  }
  // Particle-steps of the runs in progress.
  long partial_work() const {
    long s = 0;
    for (const auto& p : progress_) s += p.load();
    return s;
  }
  std::size_t count() const { return mine_.size(); }

 private:
  void work(int w) {
    try {
      while (!stop_) {
        const std::size_t k = next_.fetch_add(1);
        if (k >= mine_.size()) return;
        const Todo& t = todo_[mine_[k]];
        if (const char* f = std::getenv("ROCKSPH_ENSEMBLE_FAIL_RANK"); f && *f && std::atoi(f) == rank_)
          throw std::runtime_error("injected failure (ROCKSPH_ENSEMBLE_FAIL_RANK=" + std::string(f) + ")");
        const long np = particles_of(t.params);
        RunObserver obs;
        obs.progress_every = 20;
        obs.progress = [&](const Progress& p) {
          if (stop_) throw Cancelled{};
          progress_[static_cast<std::size_t>(w)] = static_cast<long>(p.step) * np;
        };
        RunResult r = run_specimen(t.params, threads_, obs);
        nlohmann::json prov = prov_;
        prov["threads"] = r.threads;
        prov["ensemble_run"] = {{"dir", t.dir}, {"rank", rank_}, {"host", host_}};
        Finished f;
        f.todo = mine_[k];
        f.rank = rank_;
        f.host = host_;
        f.wall = r.wall_seconds;
        f.peak_MPa = r.summary.peak_stress / 1e6;
        f.ae = r.summary.ae_total;
        f.result = result_json_text(result_to_json(r, prov));
        f.curve = curve_csv(r);
        f.ae_csv = ae_csv(r);
        progress_[static_cast<std::size_t>(w)] = 0;
        std::lock_guard lock(mutex_);
        done_.push_back(std::move(f));
        cv_.notify_all();
      }
    } catch (const Cancelled&) {
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      stop_ = true;
      cv_.notify_all();
    }
  }

  std::vector<std::size_t> mine_;
  const std::vector<Todo>& todo_;
  int threads_, rank_;
  std::string host_;
  nlohmann::json prov_;
  std::vector<std::atomic<long>> progress_;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Finished> done_;
  std::exception_ptr error_;
  std::vector<std::thread> workers_;
};

std::string hostname() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string duration(double s) {
  char b[64];
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  if (t >= 3600) std::snprintf(b, sizeof b, "%ldh%02ldm%02lds", t / 3600, t / 60 % 60, t % 60);
  else if (t >= 60) std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(b, sizeof b, "%.1fs", s);
  return b;
}

void write_run_files(const fs::path& dir, const Finished& f) {
  write_file_atomic(dir / "curve.csv", f.curve);
  write_file_atomic(dir / "ae.csv", f.ae_csv);
  write_file_atomic(dir / "result.json", f.result);  // last: its presence means a complete set
}

// Temporary files an interrupted writer left in a run folder that is about to be redone.
void remove_stale_temporaries(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) fs::remove(e.path(), ec);
}

// ------------------------------------------------------------------------------------ the command
struct Plan {
  EnsemblePlan plan;
  std::vector<Todo> todo;
  std::vector<std::string> redo_reasons;
};

Plan make_plan(const EnsembleOpts& o) {
  if (o.jobs && *o.jobs < 1) throw InputError("--jobs", "must be >= 1, not " + std::to_string(*o.jobs));
  resolve_threads(o.run, 1);
  if (!o.seeds && o.seed_list.empty()) throw InputError("--seeds", "give --seeds N (seeds 1..N) or --seed-list S1,S2,...");
  std::vector<std::uint64_t> seeds = o.seeds ? seeds_up_to(*o.seeds) : parse_seed_list(o.seed_list);
  std::vector<EnsembleScheme> schemes =
      !o.shapes.empty() ? parse_shape_list(o.shapes) : parse_scheme_list(o.schemes.empty() ? "1,2,3,4" : o.schemes);
  RunParams base = config_params(o.run);
  validate_options(base, o.run);
  Plan p;
  p.plan = plan_ensemble(base, std::move(schemes), std::move(seeds));
  for (std::size_t i : runs_to_do(p.plan, o.out, &p.redo_reasons)) {
    const auto& r = p.plan.runs[i];
    p.todo.push_back({i, r.dir, r.params, particles_of(r.params) * r.params.numerics.steps});
  }
  return p;
}

std::string todo_text(const std::vector<Todo>& todo) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& t : todo) a.push_back({{"run", t.run}, {"dir", t.dir}, {"params", params_to_json(t.params)}});
  return a.dump();
}

std::vector<Todo> todo_from_text(const std::string& s) {
  std::vector<Todo> out;
  for (const auto& e : nlohmann::json::parse(s)) {
    Todo t;
    t.run = e.at("run").get<std::size_t>();
    t.dir = e.at("dir").get<std::string>();
    t.params = params_from_json(e.at("params"));
    t.work = particles_of(t.params) * t.params.numerics.steps;
    out.push_back(std::move(t));
  }
  return out;
}

int ensemble_command(const EnsembleOpts& o) {
  const auto start = clock_type::now();
  // Provenance before MPI starts (it runs git through popen).
  const int threads = std::max(1, o.run.threads && *o.run.threads > 0 ? *o.run.threads : 1);
  const nlohmann::json run_prov = provenance(threads, process_command_line());
  const std::string host = hostname();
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
      message = todo_text(plan.todo);
    } catch (const InputError& e) {
      status = 2, message = e.what(), planning_error = std::current_exception();
    } catch (const std::exception& e) {
      status = 1, message = e.what(), planning_error = std::current_exception();
    }
  }
  comm.broadcast(status);
  comm.broadcast(message);
  if (status != 0) {
    if (root) std::rethrow_exception(planning_error);
    return status;
  }
  std::vector<Todo> todo;
  try {
    todo = root ? plan.todo : todo_from_text(message);
  } catch (const std::exception& e) {
    comm.abort(std::string("cannot read the to-do list: ") + e.what());
  }
  const int jobs = o.jobs ? *o.jobs
                          : (comm.active() ? 1 : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));

  long total_work = 0;
  for (const auto& t : todo) total_work += t.work;
  if (root && !o.quiet) {
    const auto& p = plan.plan;
    const auto& b = p.base;
    char line[512];
    std::snprintf(line, sizeof line,
                  "ensemble: %zu schemes x %zu seeds = %zu runs of %ld particles x %d steps; %zu complete, %zu to do "
                  "on %s\n",
                  p.schemes.size(), p.seeds.size(), p.runs.size(), particles_of(b), b.numerics.steps,
                  p.runs.size() - todo.size(), todo.size(),
                  comm.active() ? (std::to_string(comm.size()) + " MPI ranks x " + std::to_string(jobs) + " job(s)").c_str()
                                : (std::to_string(jobs) + " job(s)").c_str());
    std::cerr << line;
    for (const auto& r : plan.redo_reasons) std::cerr << "ensemble: redo " << r << "\n";
    std::cerr << std::flush;
  }

  // --- 2. This rank's share: round-robin over the sorted to-do list. ----------------------------
  std::vector<std::size_t> mine;
  for (std::size_t k = 0; k < todo.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(comm.size())) == comm.rank()) mine.push_back(k);
  for (std::size_t k : mine)
    if (root) remove_stale_temporaries(fs::path(o.out) / todo[k].dir);

  nlohmann::json done_runs = nlohmann::json::array();
  std::vector<std::string> hosts = {host};
  try {
    Pool pool(mine, todo, jobs, threads, comm.rank(), host, run_prov);
    if (!root) {
      for (std::size_t sent = 0; sent < pool.count();) {
        if (auto f = pool.next(std::chrono::milliseconds(200))) {
          comm.send_to_root(pack(*f));
          ++sent;
        }
      }
      return 0;
    }
    std::size_t received = 0;
    long done_work = 0;
    auto last_line = clock_type::now();
    while (received < todo.size()) {
      std::optional<Finished> f = pool.next(std::chrono::milliseconds(comm.active() ? 50 : 200));
      if (!f) {
        if (auto msg = comm.try_receive()) f = unpack(*msg);
      }
      const auto now = clock_type::now();
      const double elapsed = std::chrono::duration<double>(now - start).count();
      if (f) {
        if (f->todo >= todo.size()) throw std::runtime_error("result message for an unknown run");
        const Todo& t = todo[f->todo];
        write_run_files(fs::path(o.out) / t.dir, *f);
        ++received;
        done_work += t.work;
        done_runs.push_back({{"dir", t.dir}, {"rank", f->rank}, {"host", f->host}, {"wall_seconds", f->wall}});
        if (std::find(hosts.begin(), hosts.end(), f->host) == hosts.end()) hosts.push_back(f->host);
        if (!o.quiet) {
          const double rate = elapsed > 0 ? (done_work + pool.partial_work()) / elapsed : 0;
          const double eta = rate > 0 ? (total_work - done_work - pool.partial_work()) / rate : NAN;
          char line[512];
          std::snprintf(line, sizeof line,
                        "ensemble: run %zu of %zu done: %s (%s%.1f s; peak %.3f MPa, AE %ld); elapsed %s, ETA %s\n",
                        received, todo.size(), t.dir.c_str(),
                        comm.active() ? ("rank " + std::to_string(f->rank) + ", ").c_str() : "", f->wall,
                        f->peak_MPa, f->ae,
                        duration(elapsed).c_str(), received == todo.size() ? "0s" : duration(eta).c_str());
          std::cerr << line << std::flush;
        }
        last_line = now;
      } else if (!o.quiet && now - last_line >= std::chrono::seconds(5)) {
        last_line = now;
        const long partial = pool.partial_work();
        const double rate = elapsed > 0 ? (done_work + partial) / elapsed : 0;
        const double eta = rate > 0 ? (total_work - done_work - partial) / rate : NAN;
        char line[256];
        std::snprintf(line, sizeof line,
                      "ensemble: %zu of %zu runs done, %.0f%% of the work; %.3g M particle-steps/s; elapsed %s, ETA %s\n",
                      received, todo.size(), total_work > 0 ? 100.0 * (done_work + partial) / total_work : 100.0,
                      rate * 1e-6, duration(elapsed).c_str(), duration(eta).c_str());
        std::cerr << line << std::flush;
      }
    }
  } catch (const std::exception& e) {
    if (comm.active()) comm.abort(e.what());
    throw;
  }

  // --- 3. Rank 0: the statistics, from the result.json files on disk. --------------------------
  try {
    const double wall = std::chrono::duration<double>(clock_type::now() - start).count();
    const auto& p = plan.plan;
    std::vector<RunMetrics> per_run;
    nlohmann::json hashes = nlohmann::json::object();
    for (const auto& r : p.runs) {
      const fs::path file = fs::path(o.out) / r.dir / "result.json";
      const ExistingRun e = check_existing_run(file, r.params);
      if (!e.keep) throw std::runtime_error(file.string() + ": " + e.reason);
      per_run.push_back(run_metrics(read_result(file)));
      hashes[r.dir] = sha256_file(file);
    }
    const std::string text = ensemble_json_text(ensemble_json(p, per_run));
    write_file_atomic(fs::path(o.out) / "ensemble.json", text);

    nlohmann::json prov = run_prov;
    prov["threads"] = threads;
    prov["ensemble"] = {{"mode", comm.active() ? "mpi" : "local"},
                        {"ranks", comm.size()},
                        {"jobs_per_rank", jobs},
                        {"threads_per_run", threads},
                        {"hosts", hosts},
                        {"runs", p.runs.size()},
                        {"kept", p.runs.size() - todo.size()},
                        {"done_now", todo.size()},
                        {"wall_seconds", wall},
                        {"particle_steps_done_now", total_work},
                        {"particle_steps_per_second", wall > 0 ? total_work / wall : 0.0},
                        {"done", done_runs},
                        {"ensemble_json_sha256", sha256_hex(text)},
                        {"result_json_sha256", hashes}};
    write_file_atomic(fs::path(o.out) / "provenance.json", prov.dump(2) + "\n");

    if (!o.quiet) {
      char line[512];
      std::snprintf(line, sizeof line,
                    "ensemble: %zu runs done in %s (%.3g M particle-steps/s), %zu kept; wrote %s\n", todo.size(),
                    duration(wall).c_str(), wall > 0 ? total_work / wall * 1e-6 : 0.0, p.runs.size() - todo.size(),
                    (fs::path(o.out) / "ensemble.json").c_str());
      std::cerr << line;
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
      sub.footer(mpi_built ? "MPI: built in (ROCKSPH_WITH_MPI); launch with mpirun -np K rocksph ensemble ..."
                           : "MPI: not in this build (configure with -DROCKSPH_MPI=ON); runs locally");
      return std::function<int()>([o] { return ensemble_command(*o); });
    });

}  // namespace
}  // namespace rocksph::cli
