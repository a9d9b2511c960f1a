#pragma once
// The calibration pool's archive (issue 23): per part of the pool, what the calibration reads of its
// runs, as a golden-ensemble document (ARCHIVE/<part>.json: every metric, the final-state
// fingerprint, the first AE step and the elastic layer of each run; about 3 kB a run against the
// 1.1 MB of its result.json). reference/gate_pool/ is committed, so a pool of 3,200 runs (hours on a
// 2-core machine) carries across machines and sessions: a part the archive holds is neither run
// again nor read from the pool's folders.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "verification/ensemble/ensemble_plan.hpp"
#include "verification/ensemble/golden_ensemble.hpp"

namespace rocksph {

// [scheme index][seed index], in the plan's order.
using PartMembers = std::vector<std::vector<EnsembleMember>>;

// The part's runs as they went into the archive: the members, the sum of the single-threaded runs'
// wall seconds and their number (the calibration's cost record), and the runs' provenance.
struct ArchivedPart {
  PartMembers members;
  double wall_seconds = 0;
  std::size_t timed_runs = 0;
  nlohmann::json provenance;
};

std::filesystem::path archived_part_file(const std::filesystem::path& archive, const std::string& part);

// The part when the archive holds it for this plan; nothing when the archive has no file for it.
// InputError("--archive") naming the file when it does not read, or holds the part of another plan
// (other parameters, schemes or seeds) or lacks a metric of this build: never mixed into a pool.
std::optional<ArchivedPart> read_archived_part(const std::filesystem::path& archive, const std::string& part,
                                               const EnsemblePlan& plan);

// Writes ARCHIVE/<part>.json (atomically; the folder is made).
void archive_part(const std::filesystem::path& archive, const std::string& part, const EnsemblePlan& plan,
                  const ArchivedPart& runs);

}  // namespace rocksph
