// rocksph gate [--config CHANGE.json] [--seeds N | --max-seeds N [--seeds-per-look B]] [--schemes 1,4]
//              [--expect unchanged|changed] [--golden FILE] [--margins FILE] [--jobs J] [--out DIR]
// The statistical gate for constitutive changes (verification/gate/gate_looks.hpp): the build, with the change
// if one is given, runs the golden ensemble's seeds through the ensemble runner (local jobs,
// resumable, MPI ranks under mpirun) and is judged per scheme and metric against the golden runs of
// the same seeds. Writes DIR/gate.json, DIR/gate.md and DIR/gate.junit.xml; the runs go to DIR/runs.
// Exit: 0 the verdict matches --expect, 1 it does not, 3 inconclusive at the cap, 2 bad input (the
// verdicts and the policy: verification/gate/gate.hpp, gate_exit_status).
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "verification/cli/command.hpp"
#include "verification/cli/mpi_comm.hpp"
#include "verification/cli/run_options.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/gate/gate_documents.hpp"
#include "verification/gate/gate_looks.hpp"
#include "verification/gate/gate_run.hpp"

namespace rocksph::cli {
namespace {

namespace fs = std::filesystem;

struct GateOpts {
  std::string base, config, golden, margins, schemes, expect = "unchanged", out = "out/gate";
  std::optional<long> seeds, max_seeds, old_batch;
  long seeds_per_look = 8;
  std::optional<int> jobs;
  bool quiet = false;
};

GateRequest request_of(const GateOpts& o) {
  if (o.old_batch) throw InputError("--batch", "renamed: give --seeds-per-look (seeds added per look with --max-seeds)");
  if (o.expect != "unchanged" && o.expect != "changed")
    throw InputError("--expect", "must be unchanged or changed, not \"" + o.expect + "\"");
  GateRequest r;
  r.golden_file = o.golden.empty() ? reference_dir().path / "golden" / "ensemble.json" : fs::path(o.golden);
  r.reviewed_margins_file = reference_dir().path / "gate.json";
  r.margins_file = o.margins.empty() ? r.reviewed_margins_file : fs::path(o.margins);
  r.base_file = o.base;
  r.change_file = o.config;
  r.schemes = o.schemes;
  r.seeds = o.seeds;
  r.max_seeds = o.max_seeds;
  r.seeds_per_look = o.seeds_per_look;
  r.expect_changed = o.expect == "changed";
  return r;
}

int gate_command(const GateOpts& o) {
  GateExecution exec;
  exec.provenance = provenance(1, process_command_line());  // before MPI starts (it runs git through popen)
  exec.out = o.out;
  exec.jobs = o.jobs;
  if (!o.quiet) exec.say = progress_to_stderr("gate");
  Comm comm;
  const std::optional<GateRecord> record = run_gate([&] { return request_of(o); }, exec, comm);
  if (!record) return 0;
  std::cout << gate_table(*record) << std::flush;
  return record->exit_status;
}

const bool registered_gate = register_command(
    "gate",
    "Judge the build (and a --config change) against the golden ensemble, per scheme and metric, with "
    "measured error rates",
    [](CLI::App& sub) {
      auto o = std::make_shared<GateOpts>();
      add_reference_option(sub);
      add_config_file_option(sub, o->config, "The change: a JSON parameters file over the reference parameters");
      sub.add_option("--base", o->base, "The reference parameters over the defaults, as the golden was blessed (default none)");
      auto* seeds = add_seeds_option(sub, o->seeds, "Seeds 1..N of the golden ensemble, one look (default 16)");
      sub.add_option("--max-seeds", o->max_seeds, "Sequential: add --seeds-per-look seeds per look up to N")->excludes(seeds);
      // Without --max-seeds it was ignored (issue 24).
      sub.add_option("--seeds-per-look", o->seeds_per_look, "Seeds added per look with --max-seeds (default 8)")
          ->needs("--max-seeds");
      sub.add_option("--batch", o->old_batch, "")->group("");  // the old name, refused with a pointer
      sub.add_option("--schemes", o->schemes, "The schemes to judge, e.g. 1,4 (default: all of the golden's)")
          ->type_name("LIST");
      sub.add_option("--expect", o->expect,
                     "unchanged (default: identical, equivalent and shifted_within_margin pass; beyond_margin and "
                     "changed fail) or changed (a detected shift passes): what exit status 0 means");
      add_golden_margins_options(sub, o->golden, o->margins,
                                 "The reviewed margins (default gate.json of the reference folder)");
      add_jobs_option(sub, o->jobs, "Runs at a time (local default: all cores; under mpirun: per rank, 1)");
      add_out_option(sub, o->out, "Output folder: gate.json, gate.md, gate.junit.xml, runs/ (default out/gate)");
      add_quiet_flag(sub, o->quiet, "No progress lines");
      sub.footer(mpi_built ? "MPI: built in; mpirun -np K rocksph gate ... spreads the runs over the ranks"
                           : "MPI: not in this build; runs locally");
      return std::function<int()>([o] { return gate_command(*o); });
    });

}  // namespace
}  // namespace rocksph::cli
