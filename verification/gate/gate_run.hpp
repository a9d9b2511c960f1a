#pragma once
// One gate run as a library: what the user asks (GateRequest), everything read and checked before
// the first run (GateSetup: the golden, the margins, the change, the looks), each look's plan, its
// judgement from the run folders, whether to go on, and the record the gate's documents are written
// from. run_gate (gate_looks.hpp) strings them together over the ranks; the command
// (verification/cli/cmd_gate.cpp) adds only the options, MPI and the printing.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/parameter_table.hpp"
#include "solver/params.hpp"
#include "verification/ensemble/ensemble_plan.hpp"
#include "verification/ensemble/golden_ensemble.hpp"
#include "verification/gate/gate.hpp"
#include "verification/gate/gate_documents.hpp"

namespace rocksph {

struct GateRequest {
  std::filesystem::path golden_file, margins_file;  // the golden ensemble and the margins it judges by
  // The reviewed margins (gate.json of the reference folder; empty: none): margins_file judges at
  // least each of their metrics.
  std::filesystem::path reviewed_margins_file;
  std::string base_file;    // the reference parameters over the defaults, as the golden was blessed ("" none)
  std::string change_file;  // the change under test over the reference ("" none: the build itself)
  std::string schemes;      // "1,4"; "" all of the golden's
  std::optional<long> seeds;      // one look of seeds 1..N (default min(16, the golden's))
  std::optional<long> max_seeds;  // sequential: looks of seeds_per_look up to N
  long seeds_per_look = 8;
  bool expect_changed = false;
};

// What every gate and its calibration judge against: the reviewed margins, the golden ensemble (each
// margin's metric in it) and the reference parameters the golden must have been blessed with.
struct GateReference {
  std::filesystem::path golden_file, margins_file;
  GateSettings settings;
  GoldenEnsemble golden;
  RunParams reference;  // the defaults, or base_file over them
};
// InputError naming the option or the field; a golden of other parameters than the reference is stale.
// A margins file other than the reviewed one (when given) that lacks a metric the reviewed margins
// judge is refused ("--margins"): it would stop judging that metric without a word.
GateReference read_gate_reference(const std::filesystem::path& golden_file, const std::filesystem::path& margins_file,
                                  const std::string& base_file, const std::filesystem::path& reviewed_margins_file = {});

// The reference read (the margins, the golden, the reference parameters), and what the request adds.
struct GateSetup : GateReference {
  RunParams candidate;
  std::vector<ParamChange> changed;       // the candidate against the golden's parameters
  std::vector<std::size_t> scheme_index;  // into golden.schemes, ascending
  std::vector<std::size_t> looks;         // seeds per look, ascending
  nlohmann::json golden_info;             // {file, sha256, seeds, blessed_utc, reason}
};

// Reads and checks everything: InputError naming the option or the field. A golden blessed with
// other parameters than the reference is refused (stale), and so is a change of the Weibull shape,
// the seed or the uniform cohesion (the gate sets them per run), and a margin on a metric the golden
// lacks.
GateSetup gate_setup(const GateRequest& request);

// The ensemble of look `look` (0-based): the candidate on the schemes and the first looks[look] seeds.
EnsemblePlan gate_look_plan(const GateSetup& setup, std::size_t look);

// The level look `look` (0-based) tests at: its share of alpha by O'Brien-Fleming's spending function
// over the planned looks (obrien_fleming_levels); alpha itself when one look is planned.
double gate_look_alpha(const GateSetup& setup, std::size_t look);

// Judges one look: the candidate's runs read back from runs/<dir>/result.json against the golden's
// members of the same seeds. `members` keeps the candidate's members the samples point into.
GateLook judge_gate_look(const GateSetup& setup, std::size_t look, const EnsemblePlan& plan, const std::filesystem::path& runs,
                         std::vector<std::vector<EnsembleMember>>& members);

// Another look is due: one is planned, and this one's overall verdict is inconclusive (a look that
// detected a change stops the gate there: more seeds could only un-detect it).
bool gate_goes_on(const GateSetup& setup, std::size_t look, const GateLook& judged);

// The record of a finished gate (its looks judged): the verdict, the exit status, what changed.
GateRecord gate_record(const GateRequest& request, const GateSetup& setup, std::vector<GateLook> looks);

// gate.json (with `provenance`), gate.md and gate.junit.xml in `out`, each atomically.
void write_gate_documents(const GateRecord& record, const nlohmann::json& provenance, const std::filesystem::path& out);

}  // namespace rocksph
