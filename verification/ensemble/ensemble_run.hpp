#pragma once
// rocksph ensemble's work from its plan to its documents, over the ranks (one local process, or
// MPI's under mpirun): the command (verification/cli/cmd_ensemble.cpp) reads the options into a plan,
// calls run_ensemble and prints.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>

#include <nlohmann/json.hpp>

#include "verification/documents/progress.hpp"
#include "verification/ensemble/ensemble.hpp"
#include "verification/ensemble/ensemble_plan.hpp"
#include "verification/ensemble/ranks.hpp"

namespace rocksph {

struct EnsembleJob {
  std::filesystem::path out;  // DIR/<scheme>/seed<N>/, ensemble.json, provenance.json
  std::optional<int> jobs;    // runs at a time per rank (default: default_jobs)
  int threads = 1;            // OpenMP threads per run (the results do not depend on it)
  nlohmann::json provenance;  // of this process
  Say say;                    // progress lines, rank 0 (empty: none)
};

// Rank 0's account of a finished ensemble.
struct EnsembleDone {
  EnsemblePlan plan;
  nlohmann::json document;     // ensemble.json's
  EnsembleRecord record;       // runs, done now, wall time, particle-steps
};

// Rank 0 makes the plan (`plan`: the options read, so that their errors are its one line), checks
// that `out` takes a file, locks it (OutputLock) and lists what is left to do (runs whose
// result.json reads back complete with the planned parameters are kept); every rank receives the
// list and runs its share (round-robin over it); rank 0 then writes ensemble.json and provenance.json
// from the result.json files on disk. Returns rank 0's account; nullopt on the other ranks. An error
// on any rank under MPI ends every rank (Ranks::abort); locally it is thrown.
std::optional<EnsembleDone> run_ensemble(const std::function<EnsemblePlan()>& plan, const EnsembleJob& job,
                                         Ranks& ranks);

}  // namespace rocksph
