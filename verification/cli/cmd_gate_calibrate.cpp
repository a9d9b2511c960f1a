// rocksph gate-calibrate [--pool DIR] [--perturbations K] [--change-seeds N] [--sizes 8,16]
//                        [--trials T] [--jobs J] [--no-run] [--out FILE] [--golden F] [--margins F]
// Measures the statistical gate's error rates (verification/gate_calibration.hpp): runs the pool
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
#include "verification/atomic_file.hpp"
#include "verification/cli/command.hpp"
#include "verification/config.hpp"
#include "verification/ensemble.hpp"
#include "verification/gate.hpp"
#include "verification/gate_calibration.hpp"
#include "verification/golden.hpp"
#include "verification/provenance.hpp"
#include "verification/result_io.hpp"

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

int calibrate_command(const CalibrateOpts& o) {
  const auto start = clock_type::now();
  // --- 1. The golden, the margins, the reference parameters. -------------------------------------
  const fs::path golden_file = o.golden.empty() ? reference_dir().path / "golden" / "ensemble.json" : fs::path(o.golden);
  const fs::path margins_file = o.margins.empty() ? reference_dir().path / "gate.json" : fs::path(o.margins);
  const GateSettings settings = gate_settings_from_json(read_json_file(margins_file, "--margins"));
  const GoldenEnsemble golden = golden_ensemble_from_json(read_json_file(golden_file, "--golden"));
  const RunParams reference = o.base.empty() ? RunParams{} : params_from_json(read_json_file(o.base, "--base"));
  if (const auto d = parameter_differences(reference, golden.base); !d.empty())
    throw InputError("golden.base_parameters", "blessed with other parameters (" + d.front() + ")");
  if (o.perturbations < 1 || o.perturbations > 64) throw InputError("--perturbations", "must lie in 1..64");
  const long have = static_cast<long>(golden.seeds.size());
  if (o.change_seeds && (*o.change_seeds < 2 || *o.change_seeds > have))
    throw InputError("--change-seeds", "must lie in 2.." + std::to_string(have));
  if (o.null_seeds < 2 || o.null_seeds > have) throw InputError("--null-seeds", "must lie in 2.." + std::to_string(have));
  if (o.trials < 40) throw InputError("--trials", "must be >= 40");
  CalibrationSettings cs;
  cs.trials = static_cast<std::size_t>(o.trials);
  cs.trial_seed = o.trial_seed;
  cs.sizes.clear();
  for (auto s : parse_seed_list(o.sizes)) {
    if (s < 2 || s > golden.seeds.size()) throw InputError("--sizes", "each size must lie in 2.." + std::to_string(golden.seeds.size()));
    cs.sizes.push_back(static_cast<std::size_t>(s));
  }
  std::string scheme_list;
  for (int s : golden.schemes) scheme_list += (scheme_list.empty() ? "" : ",") + std::to_string(s);

  // --- 2. The pool's plans: harmless realisations of every seed, the changes on the first seeds. --
  const std::vector<double> eps = harmless_perturbations(static_cast<std::size_t>(o.perturbations), o.perturbation_seed);
  std::vector<PoolPart> parts;
  nlohmann::json perturbations = nlohmann::json::array();
  const std::vector<std::uint64_t> null_seeds(golden.seeds.begin(), golden.seeds.begin() + o.null_seeds);
  for (std::size_t k = 0; k < eps.size(); ++k) {
    RunParams p = reference;
    p.material.youngs = reference.material.youngs * (1.0 + eps[k]);
    parts.push_back({"null" + std::to_string(k + 1), plan_ensemble(p, parse_scheme_list(scheme_list), null_seeds)});
    perturbations.push_back({{"dir", parts.back().name}, {"eps", eps[k]}, {"youngs", p.material.youngs}});
  }
  auto changes = default_changes();
  for (auto& c : changes) {
    if (o.change_seeds) c.seeds = static_cast<std::size_t>(*o.change_seeds);
    c.seeds = std::min(c.seeds, golden.seeds.size());
    const std::vector<std::uint64_t> seeds(golden.seeds.begin(), golden.seeds.begin() + static_cast<long>(c.seeds));
    parts.push_back({c.name, plan_ensemble(params_from_json(change_config(c), reference), parse_scheme_list(scheme_list), seeds)});
  }

  // --- 3. The runs (resumable). ---------------------------------------------------------------------
  const nlohmann::json prov = provenance(1, process_command_line());
  if (!o.no_run)
    for (const auto& part : parts) {
      say(part.name + ":");
      run_local_ensemble(part.plan, fs::path(o.pool) / part.name, o.jobs, prov, say);
    }

  // --- 4. The pool in memory, then the trials. --------------------------------------------------------
  CalibrationPool pool;
  pool.golden = &golden;
  pool.realisations.resize(golden.schemes.size());
  double wall = 0;
  std::size_t walls = 0;
  for (std::size_t s = 0; s < golden.schemes.size(); ++s)
    for (const auto& m : golden.members[s]) pool.realisations[s].push_back({m});
  for (std::size_t k = 0; k < eps.size(); ++k) {
    const Found found = read_complete(parts[k].plan, fs::path(o.pool) / parts[k].name, !o.no_run, wall, walls);
    std::size_t n = 0;
    for (std::size_t s = 0; s < found.size(); ++s)
      for (std::size_t i = 0; i < found[s].size(); ++i)
        if (found[s][i]) pool.realisations[s][i].push_back(*found[s][i]), ++n;
    perturbations[k]["complete_runs"] = n;
  }
  std::vector<CalibrationChange> used;
  for (std::size_t c = 0; c < changes.size(); ++c) {
    const auto& part = parts[eps.size() + c];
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
    used.push_back(changes[c]);
    used.back().seeds = prefix;
  }
  pool.change_list = used;
  say("pool read: " + std::to_string(eps.size()) + " perturbations x " + std::to_string(golden.seeds.size()) +
      " seeds, " + std::to_string(changes.size()) + " changes; " +
      std::to_string(cs.trials) + " trials per case");
  nlohmann::ordered_json doc = calibrate_gate(pool, settings, cs);
  doc["perturbations"] = nlohmann::ordered_json::parse(perturbations.dump());
  // The pool's run times are what the runs took beside whatever else ran: a record, not a speed
  // measurement (scripts/calibrate_gate.sh times a default gate on its own and adds it).
  nlohmann::ordered_json cost = {{"pool_mean_run_wall_seconds", walls ? wall / static_cast<double>(walls) : 0.0},
                                 {"runs_timed", walls},
                                 {"jobs", o.jobs}};
  doc["cost"] = cost;
  doc["commands"] = {"scripts/calibrate_gate.sh", process_command_line()};
  doc["golden"] = {{"file", golden_file.string()}, {"sha256", sha256_file(golden_file)}, {"blessed_utc", golden.blessed_utc}};
  doc["margins"] = {{"file", margins_file.string()}, {"sha256", sha256_file(margins_file)}};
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
      sub.add_option("--jobs", o->jobs, "Runs at a time (default 2)");
      sub.add_flag("--no-run", o->no_run, "Use the complete runs of the pool as it is, run nothing");
      sub.add_option("--out", o->out, "The calibration document (default POOL/gate_calibration.json)");
      sub.add_option("--golden", o->golden, "The golden ensemble (default golden/ensemble.json of the reference folder)");
      sub.add_option("--margins", o->margins, "The margins (default gate.json of the reference folder)");
      sub.add_option("--base", o->base, "Reference parameters over the defaults, as the golden was blessed");
      return std::function<int()>([o] { return calibrate_command(*o); });
    });

}  // namespace
}  // namespace rocksph::cli
