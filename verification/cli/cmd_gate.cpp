// rocksph gate [--config CHANGE.json] [--seeds N | --max-seeds N [--seeds-per-look B]] [--schemes 1,4]
//              [--expect unchanged|changed] [--golden FILE] [--margins FILE] [--jobs J] [--out DIR]
// The statistical gate for constitutive changes (verification/gate/gate_run.hpp): the build, with the change
// if one is given, runs the golden ensemble's seeds through the ensemble runner (local jobs,
// resumable, MPI ranks under mpirun) and is judged per scheme and metric against the golden runs of
// the same seeds. Writes DIR/gate.json, DIR/gate.md and DIR/gate.junit.xml; the runs go to DIR/runs.
// Exit: 0 the verdict matches --expect, 1 it does not, 3 inconclusive at the cap, 2 bad input (the
// verdicts and the policy: verification/gate/gate.hpp, gate_exit_status).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "solver/params.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/cli/command.hpp"
#include "verification/cli/mpi_comm.hpp"
#include "verification/documents/config.hpp"
#include "verification/ensemble/ensemble.hpp"
#include "verification/documents/output_set.hpp"
#include "verification/gate/gate.hpp"
#include "verification/gate/gate_documents.hpp"
#include "verification/gate/gate_run.hpp"
#include "verification/golden/golden.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/cli/run_options.hpp"

namespace rocksph::cli {
namespace {

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;

struct GateOpts {
  std::string base, config, golden, margins, schemes, expect = "unchanged", out = "out/gate";
  std::optional<long> seeds, max_seeds, old_batch;
  long seeds_per_look = 8;
  std::optional<int> jobs;
  bool quiet = false;
};

const Say say_gate = progress_to_stderr("gate");

GateRequest request_of(const GateOpts& o) {
  if (o.old_batch) throw InputError("--batch", "renamed: give --seeds-per-look (seeds added per look with --max-seeds)");
  if (o.expect != "unchanged" && o.expect != "changed")
    throw InputError("--expect", "must be unchanged or changed, not \"" + o.expect + "\"");
  if (o.jobs && *o.jobs < 1) throw InputError("--jobs", "must be >= 1");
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

// Another gate (or ensemble) writing into DIR is refused before any run.
std::unique_ptr<OutputLock> lock_out(const fs::path& out) {
  try {
    fs::create_directories(out);
  } catch (const std::exception& e) {
    throw InputError("--out", "cannot write into " + out.string() + " (" + e.what() + ")");
  }
  return std::make_unique<OutputLock>(out, "--out");
}

int gate_command(const GateOpts& o) {
  const auto start = clock_type::now();
  const nlohmann::json prov = provenance(1, process_command_line());
  Comm comm;
  const bool root = comm.rank() == 0;
  const fs::path out = o.out, runs = out / "runs";
  GateRequest request;
  GateSetup setup;
  std::vector<GateLook> looks;
  std::vector<std::vector<EnsembleMember>> members;
  std::size_t planned_runs = 0;
  long runs_done = 0;
  std::unique_ptr<OutputLock> lock;  // rank 0, from before the first run to gate.json
  const int jobs = o.jobs ? *o.jobs
                          : (comm.active() ? 1 : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  for (std::size_t look = 0;; ++look) {
    EnsemblePlan plan;
    const auto todo = share_todo(comm, [&] {
      if (look == 0) {
        request = request_of(o);
        setup = gate_setup(request);
        lock = lock_out(out);
      }
      plan = gate_look_plan(setup, look);
      return ensemble_todo(plan, runs);
    });
    if (!todo) return 0;
    planned_runs = plan.runs.size();
    if (root && !o.quiet)
      say_gate("look " + std::to_string(look + 1) + " of " + std::to_string(setup.looks.size()) + ": " +
          std::to_string(plan.schemes.size()) + " schemes x " + std::to_string(plan.seeds.size()) + " seeds, " +
          std::to_string(plan.runs.size() - todo->size()) + " runs complete, " + std::to_string(todo->size()) +
          " to do on " + std::to_string(jobs) + " job(s)" +
          (comm.active() ? " x " + std::to_string(comm.size()) + " MPI ranks" : ""));
    EnsembleExecution exec;
    exec.jobs = jobs;
    exec.provenance = prov;
    exec.host = host_name();
    if (root && !o.quiet) exec.say = say_gate;
    int go_on = 0;
    try {
      execute_ensemble(*todo, runs, exec, transport_of(comm));
      if (root) {
        runs_done += static_cast<long>(todo->size());
        looks.push_back(judge_gate_look(setup, look, plan, runs, members));
        const GateLook& l = looks.back();
        if (!o.quiet)
          say_gate("look " + std::to_string(look + 1) + " on " + std::to_string(l.seeds) + " seeds: " +
              cell_verdict_name(l.overall) + " (" + verdict_counts_text(l) + ")");
        go_on = gate_goes_on(setup, look, l);
      }
    } catch (const std::exception& e) {
      if (comm.active()) comm.abort(e.what());
      throw;
    }
    comm.broadcast(go_on);
    if (!go_on) break;
  }
  if (!root) return 0;

  GateRecord rec = gate_record(request, setup, std::move(looks));
  rec.work_dir = runs.string();
  rec.runs_done = runs_done;
  rec.runs_kept = static_cast<long>(planned_runs) - runs_done;
  rec.wall_seconds = std::chrono::duration<double>(clock_type::now() - start).count();
  write_gate_documents(rec, prov, out);
  std::cout << gate_table(rec) << std::flush;
  if (!o.quiet) say_gate("wrote " + (out / "gate.json").string() + ", gate.md, gate.junit.xml");
  return rec.exit_status;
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
