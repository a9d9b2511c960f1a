#pragma once
// The gate's calibration as a library call (verification/gate/gate_calibration.hpp holds the
// statistics, verification/gate/calibration_design.hpp what is run): what the user asks
// (CalibrationRequest), the golden, margins and reference read and the options checked
// (CalibrationInputs), the pool's plan (the independent null gates, the bifurcation scan, the dose
// ladder's realisations, each an ensemble folder under the pool, resumable), the runs, the pool read
// back into memory, and the calibration document. The command
// (verification/cli/cmd_gate_calibrate.cpp) adds the options and writes the document.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "verification/documents/progress.hpp"
#include "verification/ensemble/ensemble_plan.hpp"
#include "verification/gate/gate_calibration.hpp"
#include "verification/gate/gate_run.hpp"

namespace rocksph {

struct CalibrationRequest {
  std::filesystem::path golden_file, margins_file;
  std::filesystem::path reviewed_margins_file;  // as GateRequest's
  std::string base_file;              // the reference parameters over the defaults ("" none)
  std::filesystem::path pool = "out/calibration";
  std::filesystem::path archive;      // "" none; the parts' summaries, committed (calibration_archive.hpp)
  long gates_per_family = 8;          // independent null gates per harmless family
  long realisations = 2;              // independent realisations per real change
  long null_seeds = 16, change_seeds = 16, scan_seeds = 4;  // seeds 1..N of the golden
  long seeds_per_look = 8;            // the sequential gate's looks
  std::uint64_t perturbation_seed = 20201010;
  int jobs = 2;
  bool no_run = false;                // use the complete runs of the pool as it is
};

// The reference read (verification/gate/gate_run.hpp) and the options checked.
struct CalibrationInputs : GateReference {
  CalibrationSettings cs;
  std::string scheme_list;  // the golden's schemes, "1,2,3,4"
};
// InputError naming the option (--gates-per-family outside 1..64, seeds beyond the golden's, ...).
CalibrationInputs calibration_inputs(const CalibrationRequest& request);

enum class PartKind { null_gate, scan, ladder };
struct PoolPart {
  PartKind kind = PartKind::null_gate;
  std::string name;       // the folder under the pool: "null-density-g01", "scan-density-0.01", "ladder-phi1_6-r1"
  std::size_t index = 0;  // into the families (null gates, scan) or the changes (ladder)
  double eps = 0;         // the family's relative change, or the ladder's harmless eps of E
  EnsemblePlan plan;
};
struct PoolPlan {
  std::vector<HarmlessFamily> families;
  std::vector<CalibrationChange> changes;
  std::vector<PoolPart> parts;  // in run order: the first gate of each family, the scan, the other gates, the ladder
};
PoolPlan plan_pool(const CalibrationRequest& request, const CalibrationInputs& inputs);

// The pool in memory: every part whose runs are all complete (a null gate or realisation is used
// whole or not at all), from the archive where it holds the part, else from the pool's folders
// (archiving each whole part, when an archive is named). Without --no-run every planned run must be
// complete. wall / walls: the single-threaded runs' wall times, summed.
CalibrationPool read_pool(const CalibrationRequest& request, const CalibrationInputs& inputs, const PoolPlan& plan,
                          double& wall, std::size_t& walls, const Say& say);

// Everything in one call: inputs, plan, runs (unless no_run), pool, statistics; the document.
nlohmann::ordered_json run_calibration(const CalibrationRequest& request, const Say& say);

}  // namespace rocksph
