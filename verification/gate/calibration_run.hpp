#pragma once
// The gate's calibration as a library call (verification/gate/gate_calibration.hpp holds the
// statistics): what the user asks (CalibrationRequest), the golden, margins and reference read and
// the options checked (CalibrationInputs), the pool's plan (K harmless realisations of the first
// seeds, then the study's real changes, each an ensemble folder under the pool, resumable), the runs,
// the pool read back into memory, and the calibration document. The command
// (verification/cli/cmd_gate_calibrate.cpp) adds the options and writes the document.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "verification/ensemble/ensemble_plan.hpp"
#include "verification/gate/gate_calibration.hpp"
#include "verification/gate/gate_run.hpp"

namespace rocksph {

struct CalibrationRequest {
  std::filesystem::path golden_file, margins_file;
  std::filesystem::path reviewed_margins_file;  // as GateRequest's
  std::string base_file;              // the reference parameters over the defaults ("" none)
  std::filesystem::path pool = "out/calibration";
  std::string sizes = "8,16";         // gate sizes (seeds) to calibrate
  long perturbations = 2, null_seeds = 16, trials = 400;
  std::optional<long> change_seeds;   // seeds 1..N under every real change (default: each change's own)
  std::uint64_t perturbation_seed = 20201010, trial_seed = 20201215;
  int jobs = 2;
  bool no_run = false;                // use the complete runs of the pool as it is
};

using Say = std::function<void(const std::string&)>;

// The reference read (verification/gate/gate_run.hpp), and the trials' settings.
struct CalibrationInputs : GateReference {
  CalibrationSettings cs;
  std::string scheme_list;  // the golden's schemes, "1,2,3,4"
};
// InputError naming the option (--perturbations outside 1..64, a size beyond the golden's seeds, ...).
CalibrationInputs calibration_inputs(const CalibrationRequest& request);

struct PoolPart {
  std::string name;  // the folder under the pool: null1.., then each change's name
  EnsemblePlan plan;
};
struct PoolPlan {
  std::vector<double> eps;               // the harmless perturbations of E
  nlohmann::json perturbations;          // their record in the document
  std::vector<CalibrationChange> changes;
  std::vector<PoolPart> parts;           // eps.size() null parts, then one per change
};
PoolPlan plan_pool(const CalibrationRequest& request, const CalibrationInputs& inputs);

// The pool in memory: the golden runs, every complete harmless realisation, and each change on the
// seeds complete in every scheme (a change with fewer than two is left out). Without --no-run every
// planned run must be complete. wall / walls: the single-threaded runs' wall times, summed.
CalibrationPool read_pool(const CalibrationRequest& request, const CalibrationInputs& inputs, PoolPlan& plan,
                          double& wall, std::size_t& walls, const Say& say);

// Everything in one call: inputs, plan, runs (unless no_run), pool, trials; the document.
nlohmann::ordered_json run_calibration(const CalibrationRequest& request, const Say& say);

}  // namespace rocksph
