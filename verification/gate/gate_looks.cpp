#include "verification/gate/gate_looks.hpp"

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "solver/errors.hpp"
#include "verification/documents/output_set.hpp"
#include "verification/ensemble/ensemble.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;


std::string look_plan_line(std::size_t look, const GateSetup& setup, const EnsemblePlan& plan, std::size_t todo,
                           int jobs, const Ranks& ranks) {
  return "look " + std::to_string(look + 1) + " of " + std::to_string(setup.looks.size()) + ": " +
         std::to_string(plan.schemes.size()) + " schemes x " + std::to_string(plan.seeds.size()) + " seeds, " +
         std::to_string(plan.runs.size() - todo) + " runs complete, " + std::to_string(todo) + " to do on " +
         std::to_string(jobs) + " job(s)" + (ranks.active() ? " x " + std::to_string(ranks.size()) + " MPI ranks" : "");
}

}  // namespace

std::optional<GateRecord> run_gate(const std::function<GateRequest()>& make_request, const GateExecution& exec,
                                   Ranks& ranks) {
  const auto start = clock_type::now();
  const bool root = ranks.rank() == 0;
  const fs::path runs = exec.out / "runs";
  const int jobs = exec.jobs ? *exec.jobs : default_jobs(ranks);
  GateRequest request;
  GateSetup setup;
  std::vector<GateLook> looks;
  std::vector<std::vector<EnsembleMember>> members;
  std::size_t planned_runs = 0;
  long runs_done = 0;
  std::unique_ptr<OutputLock> lock;  // rank 0, from before the first run to gate.json
  const auto say = [&](const std::string& line) {
    if (root && exec.say) exec.say(line);
  };
  for (std::size_t look = 0;; ++look) {
    EnsemblePlan plan;
    const auto todo = share_todo(ranks, [&] {
      if (look == 0) {
        request = make_request();
        if (exec.jobs && *exec.jobs < 1) throw InputError("--jobs", "must be >= 1");
        setup = gate_setup(request);
        lock = lock_output_folder(exec.out, "--out");
      }
      plan = gate_look_plan(setup, look);
      return ensemble_todo(plan, runs);
    });
    if (!todo) return std::nullopt;
    planned_runs = plan.runs.size();
    say(look_plan_line(look, setup, plan, todo->size(), jobs, ranks));
    EnsembleExecution run_exec;
    run_exec.jobs = jobs;
    run_exec.provenance = exec.provenance;
    run_exec.host = host_name();
    if (root) run_exec.say = exec.say;
    int go_on = 0;
    try {
      execute_ensemble(*todo, runs, run_exec, transport_of(ranks));
      if (root) {
        runs_done += static_cast<long>(todo->size());
        looks.push_back(judge_gate_look(setup, look, plan, runs, members));
        const GateLook& l = looks.back();
        say("look " + std::to_string(look + 1) + " on " + std::to_string(l.seeds) + " seeds: " +
            cell_verdict_name(l.overall) + " (" + verdict_counts_text(l) + ")");
        go_on = gate_goes_on(setup, look, l);
      }
    } catch (const std::exception& e) {
      if (ranks.active()) ranks.abort(e.what());
      throw;
    }
    ranks.broadcast(go_on);
    if (!go_on) break;
  }
  if (!root) return std::nullopt;

  GateRecord record = gate_record(request, setup, std::move(looks));
  record.work_dir = runs.string();
  record.runs_done = runs_done;
  record.runs_kept = static_cast<long>(planned_runs) - runs_done;
  record.wall_seconds = std::chrono::duration<double>(clock_type::now() - start).count();
  write_gate_documents(record, exec.provenance, exec.out);
  say("wrote " + (exec.out / "gate.json").string() + ", gate.md, gate.junit.xml");
  return record;
}

}  // namespace rocksph
