// rocksph gate [--config CHANGE.json] [--seeds N | --max-seeds N [--batch B]] [--schemes 1,4]
//              [--expect unchanged|changed] [--golden FILE] [--margins FILE] [--jobs J] [--out DIR]
// The statistical gate for constitutive changes (verification/gate/gate.hpp): the build, with the change
// if one is given, runs the golden ensemble's seeds through the ensemble runner (local jobs,
// resumable, MPI ranks under mpirun) and is judged per scheme and metric against the golden runs of
// the same seeds. Writes DIR/gate.json, DIR/gate.md and DIR/gate.junit.xml; the runs go to DIR/runs.
// Exit: 0 the verdict matches --expect, 1 it does not, 3 inconclusive at the cap, 2 bad input.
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
  std::optional<long> seeds, max_seeds;
  long batch = 8;
  std::optional<int> jobs;
  bool quiet = false;
};

void say(const std::string& line) { std::cerr << "gate: " << line << "\n" << std::flush; }

// Everything rank 0 needs before the first run: the golden, the margins, the change, the looks.
struct Setup {
  GoldenEnsemble golden;
  GateSettings settings;
  RunParams candidate;
  std::vector<std::string> changed;
  std::vector<std::size_t> scheme_index;  // into golden.schemes
  std::vector<std::size_t> looks;         // seeds per look
  nlohmann::json golden_info;
  fs::path golden_file, margins_file;
};

Setup make_setup(const GateOpts& o) {
  Setup s;
  if (o.expect != "unchanged" && o.expect != "changed")
    throw InputError("--expect", "must be unchanged or changed, not \"" + o.expect + "\"");
  if (o.jobs && *o.jobs < 1) throw InputError("--jobs", "must be >= 1");
  s.golden_file = o.golden.empty() ? reference_dir().path / "golden" / "ensemble.json" : fs::path(o.golden);
  s.margins_file = o.margins.empty() ? reference_dir().path / "gate.json" : fs::path(o.margins);
  s.settings = gate_settings_from_json(read_json_file(s.margins_file, "--margins"));
  s.golden = golden_ensemble_from_json(read_json_file(s.golden_file, "--golden"));
  // The golden must be of the reference parameters (this build's defaults, or --base over them): the
  // change under test is what --config (or the code) adds, never a stale golden.
  const RunParams reference = o.base.empty() ? RunParams{} : params_from_json(read_json_file(o.base, "--base"));
  const std::vector<std::string> stale = parameter_differences(reference, s.golden.base);
  if (!stale.empty())
    throw InputError("golden.base_parameters." + stale.front().substr(0, stale.front().find(':')),
                     "the golden ensemble was blessed with other parameters (" + stale.front() +
                         " against the reference); bless it again (rocksph bless --ensemble) or pass the change "
                         "with --config");
  s.candidate = o.config.empty() ? reference : params_from_json(read_json_file(o.config, "--config"), reference);
  validate(s.candidate);
  s.changed = parameter_differences(s.golden.base, s.candidate);
  for (const auto& d : s.changed)
    if (d.rfind("heterogeneity.weibull_m", 0) == 0 || d.rfind("heterogeneity.seed", 0) == 0 ||
        d.rfind("heterogeneity.uniform_cohesion", 0) == 0)
      throw InputError("--config", d + ": the gate sets the shape and the seed of each run itself");

  const std::vector<EnsembleScheme> wanted = parse_scheme_list(o.schemes.empty() ? "1,2,3,4" : o.schemes);
  for (const auto& w : wanted) {
    auto it = std::find(s.golden.schemes.begin(), s.golden.schemes.end(), w.scheme);
    if (it == s.golden.schemes.end()) {
      if (o.schemes.empty()) continue;
      throw InputError("--schemes", "scheme " + std::to_string(w.scheme) + " is not in the golden ensemble");
    }
    s.scheme_index.push_back(static_cast<std::size_t>(it - s.golden.schemes.begin()));
  }
  std::sort(s.scheme_index.begin(), s.scheme_index.end());

  const long have = static_cast<long>(s.golden.seeds.size());
  const std::string seeds_text = std::to_string(have) + " seeds (" + std::to_string(s.golden.seeds.front()) + ".." +
                                 std::to_string(s.golden.seeds.back()) + ")";
  if (o.max_seeds) {
    if (o.seeds) throw InputError("--seeds", "give --seeds N (fixed) or --max-seeds N (sequential), not both");
    if (o.batch < 2) throw InputError("--batch", "must be >= 2 (a paired test needs two seeds)");
    if (*o.max_seeds < o.batch) throw InputError("--max-seeds", "must be >= --batch (" + std::to_string(o.batch) + ")");
    if (*o.max_seeds > have)
      throw InputError("--max-seeds", "the golden ensemble has " + seeds_text + ", not " + std::to_string(*o.max_seeds));
    for (long n = o.batch; n < *o.max_seeds; n += o.batch) s.looks.push_back(static_cast<std::size_t>(n));
    s.looks.push_back(static_cast<std::size_t>(*o.max_seeds));
  } else {
    const long n = o.seeds.value_or(std::min<long>(16, have));
    if (n < 2) throw InputError("--seeds", "must be >= 2 (a paired test needs two seeds), not " + std::to_string(n));
    if (n > have) throw InputError("--seeds", "the golden ensemble has " + seeds_text + ", not " + std::to_string(n));
    s.looks.push_back(static_cast<std::size_t>(n));
  }
  s.golden_info = {{"file", s.golden_file.string()},
                   {"sha256", sha256_file(s.golden_file)},
                   {"seeds", s.golden.seeds.size()},
                   {"blessed_utc", s.golden.blessed_utc},
                   {"reason", s.golden.reason}};
  return s;
}

EnsemblePlan look_plan(const Setup& s, std::size_t n) {
  std::vector<EnsembleScheme> schemes;
  for (std::size_t si : s.scheme_index) schemes.push_back(parse_scheme_list(std::to_string(s.golden.schemes[si])).front());
  return plan_ensemble(s.candidate, schemes,
                       std::vector<std::uint64_t>(s.golden.seeds.begin(), s.golden.seeds.begin() + static_cast<long>(n)));
}

// The candidate's members of a look, read back from the run folders, and the paired samples.
GateLook judge_look(const Setup& s, const EnsemblePlan& plan, const fs::path& runs,
                    std::vector<std::vector<EnsembleMember>>& members, double alpha) {
  const std::size_t n = plan.seeds.size();
  members.assign(s.scheme_index.size(), {});
  std::vector<SchemeSample> samples;
  for (std::size_t k = 0; k < s.scheme_index.size(); ++k) {
    for (std::size_t i = 0; i < n; ++i)
      members[k].push_back(member_of_result(read_result(runs / plan.runs[k * n + i].dir / "result.json")));
    const std::size_t si = s.scheme_index[k];
    SchemeSample sample;
    sample.scheme = s.golden.schemes[si];
    for (std::size_t i = 0; i < n; ++i) {
      sample.reference.push_back(&s.golden.members[si][i]);
      sample.candidate.push_back(&members[k][i]);
    }
    for (std::size_t m = 0; m < ensemble_metrics().size(); ++m) sample.scale.push_back(golden_mean(s.golden, si, m));
    samples.push_back(std::move(sample));
  }
  return judge_gate(samples, s.settings, alpha);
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
  Setup setup;
  GateRecord rec;
  std::vector<std::vector<EnsembleMember>> members;
  std::size_t planned_runs = 0;
  std::unique_ptr<OutputLock> lock;  // rank 0, from before the first run to gate.json
  const int jobs = o.jobs ? *o.jobs
                          : (comm.active() ? 1 : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  for (std::size_t look = 0;; ++look) {
    EnsemblePlan plan;
    const auto todo = share_todo(comm, [&] {
      if (look == 0) {
        setup = make_setup(o);
        lock = lock_out(out);
      }
      plan = look_plan(setup, setup.looks[look]);
      return ensemble_todo(plan, runs);
    });
    if (!todo) return 0;
    planned_runs = plan.runs.size();
    if (root && !o.quiet)
      say("look " + std::to_string(look + 1) + " of " + std::to_string(setup.looks.size()) + ": " +
          std::to_string(plan.schemes.size()) + " schemes x " + std::to_string(plan.seeds.size()) + " seeds, " +
          std::to_string(plan.runs.size() - todo->size()) + " runs complete, " + std::to_string(todo->size()) +
          " to do on " + std::to_string(jobs) + " job(s)" +
          (comm.active() ? " x " + std::to_string(comm.size()) + " MPI ranks" : ""));
    EnsembleExecution exec;
    exec.jobs = jobs;
    exec.provenance = prov;
    exec.host = host_name();
    if (root && !o.quiet) exec.say = say;
    int go_on = 0;
    try {
      execute_ensemble(*todo, runs, exec, transport_of(comm));
      if (root) {
        rec.runs_done += static_cast<long>(todo->size());
        const double alpha = setup.settings.alpha / static_cast<double>(setup.looks.size());
        rec.looks.push_back(judge_look(setup, plan, runs, members, alpha));
        const GateLook& l = rec.looks.back();
        if (!o.quiet)
          say("look " + std::to_string(look + 1) + " on " + std::to_string(l.seeds) + " seeds: " +
              cell_verdict_name(l.overall) + " (" + std::to_string(l.count(CellVerdict::changed)) + " changed, " +
              std::to_string(l.count(CellVerdict::inconclusive)) + " inconclusive)");
        go_on = look + 1 < setup.looks.size() && l.count(CellVerdict::inconclusive) > 0 && !l.fingerprints_identical;
      }
    } catch (const std::exception& e) {
      if (comm.active()) comm.abort(e.what());
      throw;
    }
    comm.broadcast(go_on);
    if (!go_on) break;
  }
  if (!root) return 0;

  rec.final_look = rec.looks.back();
  rec.looks_planned = setup.looks.size();
  rec.settings = setup.settings;
  rec.expect_changed = o.expect == "changed";
  rec.exit_status = gate_exit_status(rec.final_look.overall, rec.expect_changed);
  rec.change = o.config;
  rec.changed_parameters = setup.changed;
  rec.golden = setup.golden_info;
  rec.margins_file = setup.margins_file.string();
  rec.work_dir = runs.string();
  rec.runs_kept = static_cast<long>(planned_runs) - rec.runs_done;
  rec.wall_seconds = std::chrono::duration<double>(clock_type::now() - start).count();
  nlohmann::ordered_json doc = gate_json(rec);
  doc["provenance"] = nlohmann::ordered_json::parse(prov.dump());
  write_file_atomic(out / "gate.json", doc.dump(2) + "\n");
  write_file_atomic(out / "gate.md", gate_markdown(rec));
  write_file_atomic(out / "gate.junit.xml", gate_junit(rec));
  std::cout << gate_table(rec) << std::flush;
  if (!o.quiet) say("wrote " + (out / "gate.json").string() + ", gate.md, gate.junit.xml");
  return rec.exit_status;
}

const bool registered = register_command(
    "gate",
    "Judge the build (and a --config change) against the golden ensemble, per scheme and metric, with "
    "measured error rates",
    [](CLI::App& sub) {
      auto o = std::make_shared<GateOpts>();
      add_reference_option(sub);
      add_config_file_option(sub, o->config, "The change: a JSON parameters file over the reference parameters");
      sub.add_option("--base", o->base, "The reference parameters over the defaults, as the golden was blessed (default none)");
      auto* seeds = add_seeds_option(sub, o->seeds, "Seeds 1..N of the golden ensemble, one look (default 16)");
      sub.add_option("--max-seeds", o->max_seeds, "Sequential: add --batch seeds per look up to N")->excludes(seeds);
      sub.add_option("--batch", o->batch, "Seeds added per look with --max-seeds (default 8)");
      sub.add_option("--schemes", o->schemes, "The schemes to judge, e.g. 1,4 (default: all of the golden's)")
          ->type_name("LIST");
      sub.add_option("--expect", o->expect, "unchanged (default) or changed: what exit status 0 means");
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
