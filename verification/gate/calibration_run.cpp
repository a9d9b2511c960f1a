#include "verification/gate/calibration_run.hpp"

#include <algorithm>
#include <chrono>

#include "verification/documents/config.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/ensemble/ensemble.hpp"

namespace rocksph {

namespace {

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;

void tell(const Say& say, const std::string& line) {
  if (say) say(line);
}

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

}  // namespace

CalibrationInputs calibration_inputs(const CalibrationRequest& o) {
  CalibrationInputs in;
  static_cast<GateReference&>(in) = read_gate_reference(o.golden_file, o.margins_file, o.base_file, o.reviewed_margins_file);
  const GoldenEnsemble& golden = in.golden;
  if (o.perturbations < 1 || o.perturbations > 64) throw InputError("--perturbations", "must lie in 1..64");
  const long have = static_cast<long>(golden.seeds.size());
  if (o.change_seeds && (*o.change_seeds < 2 || *o.change_seeds > have))
    throw InputError("--change-seeds", "must lie in 2.." + std::to_string(have));
  if (o.null_seeds < 2 || o.null_seeds > have) throw InputError("--null-seeds", "must lie in 2.." + std::to_string(have));
  // 400 trials take seconds; 1e11 took days before anything said so (issue 24).
  if (o.trials < 40 || o.trials > 100000) throw InputError("--trials", "must lie in 40..100000");
  in.cs.trials = static_cast<std::size_t>(o.trials);
  in.cs.trial_seed = o.trial_seed;
  in.cs.sizes.clear();
  for (auto s : parse_seed_list(o.sizes)) {
    if (s < 2 || s > golden.seeds.size()) throw InputError("--sizes", "each size must lie in 2.." + std::to_string(golden.seeds.size()));
    if (std::find(in.cs.sizes.begin(), in.cs.sizes.end(), static_cast<std::size_t>(s)) != in.cs.sizes.end())
      throw InputError("--sizes", "size " + std::to_string(s) + " is listed twice (it was computed twice into one key)");
    in.cs.sizes.push_back(static_cast<std::size_t>(s));
  }
  for (int s : golden.schemes) in.scheme_list += (in.scheme_list.empty() ? "" : ",") + std::to_string(s);
  return in;
}

PoolPlan plan_pool(const CalibrationRequest& o, const CalibrationInputs& in) {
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

CalibrationPool read_pool(const CalibrationRequest& o, const CalibrationInputs& in, PoolPlan& p, double& wall,
                          std::size_t& walls, const Say& say) {
  const GoldenEnsemble& golden = in.golden;
  CalibrationPool pool;
  pool.golden = &golden;
  pool.realisations.resize(golden.schemes.size());
  for (std::size_t s = 0; s < golden.schemes.size(); ++s)
    for (const auto& m : golden.members[s]) pool.realisations[s].push_back({m});
  std::size_t harmless = 0, planned = 0;
  for (std::size_t k = 0; k < p.eps.size(); ++k) {
    const Found found = read_complete(p.parts[k].plan, fs::path(o.pool) / p.parts[k].name, !o.no_run, wall, walls);
    std::size_t n = 0;
    for (std::size_t s = 0; s < found.size(); ++s)
      for (std::size_t i = 0; i < found[s].size(); ++i)
        if (found[s][i]) pool.realisations[s][i].push_back(*found[s][i]), ++n;
    p.perturbations[k]["complete_runs"] = n;
    harmless += n;
    planned += p.parts[k].plan.runs.size();
  }
  // Refused here, naming the pool, before anything says what was read (an empty or unfinished pool
  // under --no-run once printed a pool of 2 x 24 seeds, then failed inside the statistics).
  const std::size_t eligible = perturbed_seeds(pool).size();
  if (eligible < 2)
    throw InputError("--pool", o.pool.string() + " holds " + std::to_string(harmless) + " of " + std::to_string(planned) +
                                   " harmless runs complete, " + std::to_string(eligible) +
                                   " seed(s) with one in every scheme; the calibration needs two" +
                                   (o.no_run ? " (--no-run uses the pool as it is)" : ""));
  for (std::size_t c = 0; c < p.changes.size(); ++c) {
    const auto& part = p.parts[p.eps.size() + c];
    const Found found = read_complete(part.plan, fs::path(o.pool) / part.name, !o.no_run, wall, walls);
    std::size_t prefix = found.front().size();  // seeds 1..prefix complete in every scheme
    for (const auto& per_scheme : found)
      for (std::size_t i = 0; i < per_scheme.size(); ++i)
        if (!per_scheme[i]) prefix = std::min(prefix, i);
    if (prefix < 2) {
      tell(say, part.name + ": fewer than two complete seeds, left out");
      continue;
    }
    std::vector<std::vector<EnsembleMember>> per_scheme(found.size());
    for (std::size_t s = 0; s < found.size(); ++s)
      for (std::size_t i = 0; i < prefix; ++i) per_scheme[s].push_back(*found[s][i]);
    pool.changes.push_back(std::move(per_scheme));
    pool.change_list.push_back(p.changes[c]);
    pool.change_list.back().seeds = prefix;
  }
  tell(say, "pool read: " + std::to_string(harmless) + " of " + std::to_string(planned) + " harmless runs (" +
                std::to_string(p.eps.size()) + " perturbations), " + std::to_string(eligible) + " of " +
                std::to_string(golden.seeds.size()) + " seeds perturbed in every scheme, " +
                std::to_string(pool.changes.size()) + " of " + std::to_string(p.changes.size()) + " changes; " +
                std::to_string(in.cs.trials) + " trials per case");
  return pool;
}

nlohmann::ordered_json run_calibration(const CalibrationRequest& o, const Say& say) {
  const auto start = clock_type::now();
  const CalibrationInputs in = calibration_inputs(o);
  PoolPlan p = plan_pool(o, in);
  std::error_code ec;
  if (o.no_run && !fs::is_directory(o.pool, ec))
    throw InputError("--pool", o.pool.string() + " is not a folder (--no-run reads the complete runs of an existing pool)");

  // --- 3. The runs (resumable).
  const nlohmann::json prov = provenance(1, process_command_line());
  if (!o.no_run)
    for (const auto& part : p.parts) {
      tell(say, part.name + ":");
      run_local_ensemble(part.plan, fs::path(o.pool) / part.name, o.jobs, prov, say, "--pool");
    }

  double wall = 0;
  std::size_t walls = 0;
  const CalibrationPool pool = read_pool(o, in, p, wall, walls, say);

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
  return doc;
}

}  // namespace rocksph
