#include "verification/ensemble/ensemble_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "solver/errors.hpp"
#include "verification/documents/output_set.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;


std::string plan_line(const EnsemblePlan& p, std::size_t todo, const Ranks& ranks, int jobs) {
  char line[512];
  const std::string where = ranks.active() ? std::to_string(ranks.size()) + " MPI ranks x " + std::to_string(jobs) + " job(s)"
                                           : std::to_string(jobs) + " job(s)";
  std::snprintf(line, sizeof line, "%zu schemes x %zu seeds = %zu runs of %ld particles x %d steps; %zu complete, "
                "%zu to do on %s",
                p.schemes.size(), p.seeds.size(), p.runs.size(),
                std::lround(p.base.geometry.width / p.base.geometry.dx) *
                    std::lround(p.base.geometry.height / p.base.geometry.dx),
                p.base.numerics.steps, p.runs.size() - todo, todo, where.c_str());
  return line;
}

}  // namespace

std::optional<EnsembleDone> run_ensemble(const std::function<EnsemblePlan()>& make_plan, const EnsembleJob& job,
                                         Ranks& ranks) {
  const auto start = clock_type::now();
  const bool root = ranks.rank() == 0;
  const auto say = [&](const std::string& line) {
    if (root && job.say) job.say(line);
  };

  // 1. Rank 0 plans and decides what is left to do; every rank learns the to-do list.
  EnsembleDone done;
  std::unique_ptr<OutputLock> lock;  // held from before the first run to the last file
  std::vector<std::string> redo_reasons;
  const auto shared = share_todo(ranks, [&] {
    if (job.jobs && *job.jobs < 1) throw InputError("--jobs", "must be >= 1, not " + std::to_string(*job.jobs));
    done.plan = make_plan();
    lock = lock_output_folder(job.out, "--out", true);
    return ensemble_todo(done.plan, job.out, &redo_reasons);
  });
  if (!shared) return std::nullopt;
  const std::vector<EnsembleTodo>& todo = *shared;
  const int jobs = job.jobs ? *job.jobs : default_jobs(ranks);
  say(plan_line(done.plan, todo.size(), ranks, jobs));
  for (const auto& r : redo_reasons) say("redo " + r);

  // 2. The runs: this rank's share, round-robin over the sorted to-do list.
  EnsembleExecution exec;
  exec.jobs = jobs;
  exec.threads = job.threads;
  exec.provenance = job.provenance;
  exec.host = host_name();
  if (root) exec.say = job.say;
  try {
    done.record.done = execute_ensemble(todo, job.out, exec, transport_of(ranks));
    if (!root) return std::nullopt;
    // 3. Rank 0: the statistics, from the result.json files on disk.
    done.record.mode = ranks.active() ? "mpi" : "local";
    done.record.ranks = ranks.size();
    done.record.jobs = jobs;
    done.record.threads = job.threads;
    done.document = finish_ensemble(done.plan, todo, job.out, job.provenance, start, done.record);
  } catch (const std::exception& e) {
    if (ranks.active()) ranks.abort(e.what());
    throw;
  }
  return done;
}

}  // namespace rocksph
