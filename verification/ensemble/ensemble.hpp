#pragma once
// Weibull-seed ensembles: the paper ran one cohesion field; AE counts move by about +-30% between
// fields, so its trends (SPEC.md §9) are judged here over many seeds, with confidence.
//
// An ensemble is every (scheme, seed) pair of a list of Weibull shapes and a list of seeds
// (verification/ensemble/ensemble_plan.hpp). Each run writes its ordinary run files (result.json last,
// atomically) under DIR/<scheme>/seed<N>/, so that one can be re-made alone with `rocksph run
// --config` of its parameters block; the runs go through the one runner (verification/ensemble/runner.hpp).
// DIR/ensemble.json (verification/ensemble/ensemble_document.hpp) is a function of the result.json files
// only, so it has the same bytes whatever the job count, MPI or local, fresh or resumed.
#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "verification/documents/progress.hpp"
#include "verification/ensemble/ensemble_document.hpp"
#include "verification/ensemble/ensemble_plan.hpp"
#include "verification/ensemble/ensemble_stats.hpp"

namespace rocksph {

// ------------------------------------------------------------------------------------ running
// How the runs of one process are spread and where their files go. Locally: rank 0 of 1. Under MPI
// (verification/ensemble/ranks.hpp, run_ensemble) each rank takes the to-do entries k with k % size == rank;
// ranks > 0 hand each finished run's files, packed as one string, to `send` (to rank 0); rank 0
// polls `receive` for them and writes every file. Both are called from the calling thread only.
struct EnsembleTransport {
  int rank = 0, size = 1;
  std::function<void(const std::string&)> send;
  std::function<std::optional<std::string>()> receive;
};

struct EnsembleExecution {
  int jobs = 1;                     // worker threads on this rank
  int threads = 1;                  // OpenMP threads per run
  nlohmann::json provenance;        // of this process (provenance()); "threads" is set per run
  std::string host;                 // recorded in each result.json's provenance.ensemble_run
  Say say;  // progress lines (rank 0; may be empty)
  int progress_every_s = 5;         // between progress lines while no run finishes
};

// Runs this rank's share of `todo`, each with run_specimen(params, threads) on one of `jobs` worker
// threads, and (rank 0) writes DIR/<run>/{curve.csv, ae.csv, result.json} as results arrive, each
// atomically, result.json last. Returns, on rank 0, one entry per run done
// {dir, rank, host, wall_seconds}. The first error stops the workers and is rethrown.
// A test hook: ROCKSPH_ENSEMBLE_FAIL_RANK=R makes rank R's first run fail.
nlohmann::json execute_ensemble(const std::vector<EnsembleTodo>& todo, const std::filesystem::path& out,
                                const EnsembleExecution& exec, const EnsembleTransport& transport = {});


// gethostname(), "unknown" when it fails.
std::string host_name();

// DIR/provenance.json: `provenance` with an "ensemble" block: mode ("local" or "mpi"), ranks,
// jobs_per_rank, threads_per_run, hosts, runs, kept, done_now, wall_seconds, particle_steps_done_now,
// particle_steps_per_second, done (from execute_ensemble), ensemble_json_sha256, result_json_sha256,
// and history: the timings of the earlier invocations on DIR, from the provenance.json it replaces.
struct EnsembleRecord {
  std::string mode = "local";
  int ranks = 1, jobs = 1, threads = 1;
  std::size_t runs = 0, done_now = 0;
  long work_done = 0;       // particle-steps of the runs done now
  double wall_seconds = 0;
  nlohmann::json done = nlohmann::json::array();
};
void write_ensemble_provenance(const std::filesystem::path& out, const nlohmann::json& provenance,
                               const EnsembleRecord& record, const std::string& ensemble_text,
                               const nlohmann::json& hashes);

// After the runs (rank 0): ensemble.json from the result.json files on disk, then provenance.json with
// the record completed (runs, done_now, work_done and wall_seconds since `start`). Returns
// ensemble.json's document. The one ending of every ensemble, local (run_local_ensemble) or MPI.
nlohmann::json finish_ensemble(const EnsemblePlan& plan, const std::vector<EnsembleTodo>& todo,
                               const std::filesystem::path& out, const nlohmann::json& provenance,
                               std::chrono::steady_clock::time_point start, EnsembleRecord& record);

// The local ensemble in one call (reproduce, bless --ensemble, converge, gate-calibrate): lock
// `out` (OutputLock; `option` names it in errors), resume, run the rest on `jobs` threads, write
// ensemble.json and provenance.json (the provenance plus an "ensemble" block of timings). Returns
// ensemble.json's document.
nlohmann::json run_local_ensemble(const EnsemblePlan& plan, const std::filesystem::path& out, int jobs,
                                  const nlohmann::json& provenance, const Say& say = {},
                                  const char* option = "--out");

}  // namespace rocksph
