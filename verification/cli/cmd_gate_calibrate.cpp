// rocksph gate-calibrate [--pool DIR] [--perturbations K] [--change-seeds N] [--sizes 8,16]
//                        [--trials T] [--jobs J] [--no-run] [--out FILE] [--golden F] [--margins F]
// Measures the statistical gate's error rates (verification/gate/gate_calibration.hpp): runs the pool
// (K harmless realisations of every golden seed and the study's real changes, each an ensemble
// folder under DIR, resumable), then resamples gate trials from it and writes the calibration
// document (default DIR/gate_calibration.json; scripts/calibrate_gate.sh copies it to reference/).
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "solver/params.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/cli/command.hpp"
#include "verification/documents/config.hpp"
#include "verification/ensemble/ensemble.hpp"
#include "verification/gate/gate.hpp"
#include "verification/gate/gate_calibration.hpp"
#include "verification/gate/gate_run.hpp"
#include "verification/golden/golden.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/documents/result_io.hpp"

namespace rocksph::cli {
namespace {

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;

struct CalibrateOpts {
  std::string golden, margins, base, pool = "out/calibration", out, sizes = "8,16";
  long perturbations = 2, null_seeds = 16, trials = 400;
  std::optional<long> change_seeds;
  std::uint64_t perturbation_seed = 20201010, trial_seed = 20201215;
  int jobs = 2;
  bool no_run = false;
};

void say(const std::string& line) { std::cerr << "gate-calibrate: " << line << "\n" << std::flush; }

struct PoolPart {
  std::string name;
  EnsemblePlan plan;
};

// Per scheme, per seed of the plan: the complete run's member, or nothing (a pool still being run:
// with --no-run the calibration uses what is complete, and says how much that is). Each result is
// read once; the single-threaded runs' wall times are summed into wall / walls on the way.
using Found = std::vector<std::vector<std::optional<EnsembleMember>>>;
Found read_complete(const EnsemblePlan& plan, const fs::path& dir, bool require_all, double& wall, std::size_t& walls) {
  Found out(plan.schemes.size());
  for (const auto& r : plan.runs) {
    const fs::path file = dir / r.dir / "result.json";
    const ExistingRun e = check_existing_run(file, r.params);
    if (!e.keep && require_all) throw InputError("--pool", file.string() + ": " + e.reason);
    if (e.keep && e.result.at("performance").value("threads", 0) == 1) {
      wall += e.result.at("performance").at("wall_seconds").get<double>();
      ++walls;
    }
    out[r.scheme_index].push_back(e.keep ? std::optional(member_of_result(e.result)) : std::nullopt);
  }
  return out;
}

// --- 1. The golden, the margins, the reference parameters, the trial settings.
struct Inputs {
  fs::path golden_file, margins_file;
  GateSettings settings;
  GoldenEnsemble golden;
  RunParams reference;
  CalibrationSettings cs;
  std::string scheme_list;  // the golden's schemes, "1,2,3,4"
};

Inputs read_inputs(const CalibrateOpts& o) {
  Inputs in;
  in.golden_file = o.golden.empty() ? reference_dir().path / "golden" / "ensemble.json" : fs::path(o.golden);
  in.margins_file = o.margins.empty() ? reference_dir().path / "gate.json" : fs::path(o.margins);
  GateReference g = read_gate_reference(in.golden_file, in.margins_file, o.base);
  in.settings = std::move(g.settings);
  in.golden = std::move(g.golden);
  in.reference = g.reference;
  const GoldenEnsemble& golden = in.golden;
  if (o.perturbations < 1 || o.perturbations > 64) throw InputError("--perturbations", "must lie in 1..64");
  const long have = static_cast<long>(golden.seeds.size());
  if (o.change_seeds && (*o.change_seeds < 2 || *o.change_seeds > have))
    throw InputError("--change-seeds", "must lie in 2.." + std::to_string(have));
  if (o.null_seeds < 2 || o.null_seeds > have) throw InputError("--null-seeds", "must lie in 2.." + std::to_string(have));
  if (o.trials < 40) throw InputError("--trials", "must be >= 40");
  in.cs.trials = static_cast<std::size_t>(o.trials);
  in.cs.trial_seed = o.trial_seed;
  in.cs.sizes.clear();
  for (auto s : parse_seed_list(o.sizes)) {
    if (s < 2 || s > golden.seeds.size()) throw InputError("--sizes", "each size must lie in 2.." + std::to_string(golden.seeds.size()));
    in.cs.sizes.push_back(static_cast<std::size_t>(s));
  }
  for (int s : golden.schemes) in.scheme_list += (in.scheme_list.empty() ? "" : ",") + std::to_string(s);
  return in;
}

// --- 2. The pool's plans: harmless realisations of every seed, then the changes on the first seeds.
struct PoolPlan {
  std::vector<double> eps;               // the harmless perturbations of E
  nlohmann::json perturbations;          // their record in the document
  std::vector<CalibrationChange> changes;
  std::vector<PoolPart> parts;           // eps.size() null parts, then one per change
};

PoolPlan plan_pool(const CalibrateOpts& o, const Inputs& in) {
  PoolPlan p;
  const GoldenEnsemble& golden = in.golden;
  p.eps = harmless_perturbations(static_cast<std::size_t>(o.perturbations), o.perturbation_seed);
  p.perturbations = nlohmann::json::array();
  const std::vector<std::uint64_t> null_seeds(golden.seeds.begin(), golden.seeds.begin() + o.null_seeds);
  for (std::size_t k = 0; k < p.eps.size(); ++k) {
    RunParams r = in.reference;
    r.material.youngs = in.reference.material.youngs * (1.0 + p.eps[k]);
    p.parts.push_back({"null" + std::to_string(k + 1), plan_ensemble(r, parse_scheme_list(in.scheme_list), null_seeds)});
    p.perturbations.push_back({{"dir", p.parts.back().name}, {"eps", p.eps[k]}, {"youngs", r.material.youngs}});
  }
  p.changes = default_changes();
  for (auto& c : p.changes) {
    if (o.change_seeds) c.seeds = static_cast<std::size_t>(*o.change_seeds);
    c.seeds = std::min(c.seeds, golden.seeds.size());
    const std::vector<std::uint64_t> seeds(golden.seeds.begin(), golden.seeds.begin() + static_cast<long>(c.seeds));
    p.parts.push_back({c.name, plan_ensemble(params_from_json(change_config(c), in.reference), parse_scheme_list(in.scheme_list), seeds)});
  }
  return p;
}

// --- 4. The pool in memory: the golden runs, every complete harmless realisation, and each change
// on the seeds complete in every scheme (a change with fewer than two is left out).
CalibrationPool read_pool(const CalibrateOpts& o, const Inputs& in, PoolPlan& p, double& wall, std::size_t& walls) {
  const GoldenEnsemble& golden = in.golden;
  CalibrationPool pool;
  pool.golden = &golden;
  pool.realisations.resize(golden.schemes.size());
  for (std::size_t s = 0; s < golden.schemes.size(); ++s)
    for (const auto& m : golden.members[s]) pool.realisations[s].push_back({m});
  for (std::size_t k = 0; k < p.eps.size(); ++k) {
    const Found found = read_complete(p.parts[k].plan, fs::path(o.pool) / p.parts[k].name, !o.no_run, wall, walls);
    std::size_t n = 0;
    for (std::size_t s = 0; s < found.size(); ++s)
      for (std::size_t i = 0; i < found[s].size(); ++i)
        if (found[s][i]) pool.realisations[s][i].push_back(*found[s][i]), ++n;
    p.perturbations[k]["complete_runs"] = n;
  }
  for (std::size_t c = 0; c < p.changes.size(); ++c) {
    const auto& part = p.parts[p.eps.size() + c];
    const Found found = read_complete(part.plan, fs::path(o.pool) / part.name, !o.no_run, wall, walls);
    std::size_t prefix = found.front().size();  // seeds 1..prefix complete in every scheme
    for (const auto& per_scheme : found)
      for (std::size_t i = 0; i < per_scheme.size(); ++i)
        if (!per_scheme[i]) prefix = std::min(prefix, i);
    if (prefix < 2) {
      say(part.name + ": fewer than two complete seeds, left out");
      continue;
    }
    std::vector<std::vector<EnsembleMember>> per_scheme(found.size());
    for (std::size_t s = 0; s < found.size(); ++s)
      for (std::size_t i = 0; i < prefix; ++i) per_scheme[s].push_back(*found[s][i]);
    pool.changes.push_back(std::move(per_scheme));
    pool.change_list.push_back(p.changes[c]);
    pool.change_list.back().seeds = prefix;
  }
  say("pool read: " + std::to_string(p.eps.size()) + " perturbations x " + std::to_string(golden.seeds.size()) +
      " seeds, " + std::to_string(p.changes.size()) + " changes; " + std::to_string(in.cs.trials) + " trials per case");
  return pool;
}

int calibrate_command(const CalibrateOpts& o) {
  const auto start = clock_type::now();
  const Inputs in = read_inputs(o);
  PoolPlan p = plan_pool(o, in);

  // --- 3. The runs (resumable).
  const nlohmann::json prov = provenance(1, process_command_line());
  if (!o.no_run)
    for (const auto& part : p.parts) {
      say(part.name + ":");
      run_local_ensemble(part.plan, fs::path(o.pool) / part.name, o.jobs, prov, say, "--pool");
    }

  double wall = 0;
  std::size_t walls = 0;
  const CalibrationPool pool = read_pool(o, in, p, wall, walls);

  // --- 5. The trials and the document.
  nlohmann::ordered_json doc = calibrate_gate(pool, in.settings, in.cs);
  doc["perturbations"] = nlohmann::ordered_json::parse(p.perturbations.dump());
  // The pool's run times are what the runs took beside whatever else ran: a record, not a speed
  // measurement (scripts/calibrate_gate.sh times a default gate on its own and adds it).
  nlohmann::ordered_json cost = {{"pool_mean_run_wall_seconds", walls ? wall / static_cast<double>(walls) : 0.0},
                                 {"runs_timed", walls},
                                 {"jobs", o.jobs}};
  doc["cost"] = cost;
  doc["commands"] = {"scripts/calibrate_gate.sh", process_command_line()};
  doc["golden"] = {{"file", in.golden_file.string()}, {"sha256", sha256_file(in.golden_file)}, {"blessed_utc", in.golden.blessed_utc}};
  doc["margins"] = {{"file", in.margins_file.string()}, {"sha256", sha256_file(in.margins_file)}};
  doc["wall_seconds"] = std::chrono::duration<double>(clock_type::now() - start).count();
  const fs::path out = o.out.empty() ? fs::path(o.pool) / "gate_calibration.json" : fs::path(o.out);
  write_file_atomic(out, ensemble_json_text(doc));
  say("wrote " + out.string());
  return 0;
}

const bool registered = register_command(
    "gate-calibrate", "Measure the gate's false-alarm rate and power by resampling a pool of runs (long)",
    [](CLI::App& sub) {
      auto o = std::make_shared<CalibrateOpts>();
      add_reference_option(sub);
      sub.add_option("--pool", o->pool, "Where the pool's ensembles go, resumable (default out/calibration)");
      sub.add_option("--perturbations", o->perturbations, "Harmless realisations per seed (default 2)");
      sub.add_option("--perturbation-seed", o->perturbation_seed, "Seed of the perturbations' draws");
      sub.add_option("--change-seeds", o->change_seeds, "Seeds 1..N under every real change (default 16 for phi1 = 6 "
                     "deg, 8 for the others)");
      sub.add_option("--null-seeds", o->null_seeds, "Seeds 1..N with harmless realisations (default 16)");
      sub.add_option("--sizes", o->sizes, "Gate sizes (seeds) to calibrate (default 8,16)")->type_name("LIST");
      sub.add_option("--trials", o->trials, "Resampled trials per case (default 400)");
      sub.add_option("--trial-seed", o->trial_seed, "Seed of the trials' draws");
      add_jobs_option(sub, o->jobs, "Runs at a time (default 2)");
      add_no_run_flag(sub, o->no_run, "Use the complete runs of the pool as it is, run nothing");
      add_out_option(sub, o->out, "The calibration document (default POOL/gate_calibration.json)");
      add_golden_margins_options(sub, o->golden, o->margins, "The margins (default gate.json of the reference folder)");
      sub.add_option("--base", o->base, "Reference parameters over the defaults, as the golden was blessed");
      return std::function<int()>([o] { return calibrate_command(*o); });
    });

}  // namespace
}  // namespace rocksph::cli
