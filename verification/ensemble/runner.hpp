#pragma once
// The one runner of the schemes: every command that runs more than one specimen (reproduce, bless,
// ensemble, gate, the gate's calibration) hands it a plan of runs. Each run is run_specimen(params,
// threads) on one of `jobs` worker threads; a run's result depends on its parameters only, never on
// the job count or the order in which the runs finish.
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "solver/params.hpp"
#include "solver/run.hpp"

namespace rocksph {

// One run of a plan: a scheme (or Weibull shape) on one seed.
struct PlannedRun {
  std::string label;  // for progress lines and errors: "scheme2", "scheme2/seed7"
  RunParams params;   // validated
};

// The paper's schemes (1..4, in the order given) on the reference cohesion field: the default
// parameters (or `base`: reproduce --config), whose seed is the one the goldens were blessed with.
std::vector<PlannedRun> reference_runs(const std::vector<int>& schemes, const RunParams& base = {});

// Particles of the specimen (the lattice of width x height at dx).
long particle_count(const RunParams& p);

struct RunnerOptions {
  int jobs = 1;     // worker threads, at most one per run
  int threads = 1;  // OpenMP threads per run (0: the solver's default)
  // Called on the worker thread before run k starts; may throw (the run fails).
  std::function<void(std::size_t k)> started;
  // Called on the worker thread when run k has finished: the caller keeps (or formats) what it
  // needs of the result, in parallel with the other runs. May throw.
  std::function<void(std::size_t k, RunResult& result)> finished;
};

// Throws InputError("--jobs") when the largest options.jobs runs of the plan, at kBytesPerParticle
// each particle, exceed memory_limit() together: validate() judges each run alone.
void check_memory_of_jobs(const std::vector<PlannedRun>& plan, const std::vector<std::size_t>& order, int jobs);

// Runs the entries `order` of `plan` (indices into it), each on the first free worker, in that order.
// The calling thread collects them with next(). The first error stops the workers: runs not started
// are not started, runs in progress are cancelled at their next progress step.
class Runner {
 public:
  // check_memory_of_jobs first: nothing starts when the jobs do not fit.
  Runner(const std::vector<PlannedRun>& plan, std::vector<std::size_t> order, RunnerOptions options);
  ~Runner();
  Runner(const Runner&) = delete;
  Runner& operator=(const Runner&) = delete;

  // Waits up to `wait` for a run to finish; its index into the plan, or nullopt. Rethrows the
  // first error of any run.
  std::optional<std::size_t> next(std::chrono::milliseconds wait);
  // Particle-steps of the runs in progress (for the progress lines' rate and ETA).
  long partial_work() const;
  // Runs this runner was given.
  std::size_t count() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Every run of `plan` on options.jobs workers; the results in plan order. options.finished, if set,
// is called before a result is kept.
std::vector<RunResult> run_plan(const std::vector<PlannedRun>& plan, RunnerOptions options);

}  // namespace rocksph
