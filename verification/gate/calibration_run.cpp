#include "verification/gate/calibration_run.hpp"

#include <algorithm>
#include <chrono>
#include <sstream>

#include "verification/documents/config.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/ensemble/ensemble.hpp"
#include "verification/gate/calibration_archive.hpp"

namespace rocksph {

namespace {

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;

void tell(const Say& say, const std::string& line) {
  if (say) say(line);
}

// Per scheme, per seed of the plan: the complete run's member, or nothing (a pool still being run:
// with --no-run the calibration uses what is complete, and says how much that is). Each result is
// read once; the single-threaded runs' wall times are summed into wall / walls on the way, and the
// first run's provenance kept (the archive's record of what made the runs).
using Found = std::vector<std::vector<std::optional<EnsembleMember>>>;
Found read_complete(const EnsemblePlan& plan, const fs::path& dir, bool require_all, ArchivedPart& record) {
  Found out(plan.schemes.size());
  for (const auto& r : plan.runs) {
    const fs::path file = dir / r.dir / "result.json";
    const ExistingRun e = check_existing_run(file, r.params);
    if (!e.keep && require_all) throw InputError("--pool", file.string() + ": " + e.reason);
    if (e.keep && e.result.at("performance").value("threads", 0) == 1) {
      record.wall_seconds += e.result.at("performance").at("wall_seconds").get<double>();
      ++record.timed_runs;
    }
    if (e.keep && record.provenance.is_null()) record.provenance = e.result.value("provenance", nlohmann::json::object());
    out[r.scheme_index].push_back(e.keep ? std::optional(member_of_result(e.result)) : std::nullopt);
  }
  return out;
}

bool whole(const Found& found) {
  for (const auto& per_scheme : found)
    for (const auto& m : per_scheme)
      if (!m) return false;
  return true;
}

// A part's runs: from the archive when it holds the part, else from the pool's folder (and then
// archived, when whole and an archive is named).
Found read_part(const CalibrationRequest& o, const PoolPart& part, double& wall, std::size_t& walls) {
  if (!o.archive.empty())
    if (auto a = read_archived_part(o.archive, part.name, part.plan)) {
      wall += a->wall_seconds;
      walls += a->timed_runs;
      Found found;
      for (auto& per_scheme : a->members) found.emplace_back(per_scheme.begin(), per_scheme.end());
      return found;
    }
  ArchivedPart record;
  Found found = read_complete(part.plan, fs::path(o.pool) / part.name, !o.no_run, record);
  wall += record.wall_seconds;
  walls += record.timed_runs;
  if (!o.archive.empty() && whole(found)) {
    for (const auto& per_scheme : found) {
      record.members.emplace_back();
      for (const auto& m : per_scheme) record.members.back().push_back(*m);
    }
    archive_part(o.archive, part.name, part.plan, record);
  }
  return found;
}

}  // namespace

CalibrationInputs calibration_inputs(const CalibrationRequest& o) {
  CalibrationInputs in;
  static_cast<GateReference&>(in) = read_gate_reference(o.golden_file, o.margins_file, o.base_file, o.reviewed_margins_file);
  const long have = static_cast<long>(in.golden.seeds.size());
  if (o.gates_per_family < 1 || o.gates_per_family > 64) throw InputError("--gates-per-family", "must lie in 1..64");
  if (o.realisations < 1 || o.realisations > 16) throw InputError("--realisations", "must lie in 1..16");
  auto seeds = [&](const char* option, long n, long lo) {
    if (n < lo || n > have) throw InputError(option, "must lie in " + std::to_string(lo) + ".." + std::to_string(have) +
                                                         " (the golden's seeds)");
  };
  seeds("--null-seeds", o.null_seeds, 2);
  seeds("--change-seeds", o.change_seeds, 2);
  seeds("--scan-seeds", o.scan_seeds, 1);
  if (o.seeds_per_look < 1 || o.seeds_per_look >= o.null_seeds)
    throw InputError("--seeds-per-look", "must lie in 1..--null-seeds - 1");
  std::error_code ec;
  if (!o.archive.empty() && fs::exists(o.archive, ec) && !fs::is_directory(o.archive, ec))
    throw InputError("--archive", o.archive.string() + " is not a folder");
  in.cs.seeds = static_cast<std::size_t>(o.null_seeds);
  in.cs.batch = static_cast<std::size_t>(o.seeds_per_look);
  for (int s : in.golden.schemes) in.scheme_list += (in.scheme_list.empty() ? "" : ",") + std::to_string(s);
  return in;
}

namespace {

std::string two_digits(std::size_t k) { return (k < 10 ? "0" : "") + std::to_string(k); }

std::vector<std::uint64_t> first_seeds(const GoldenEnsemble& g, long n) { return {g.seeds.begin(), g.seeds.begin() + n}; }

}  // namespace

PoolPlan plan_pool(const CalibrationRequest& o, const CalibrationInputs& in) {
  PoolPlan p;
  p.families = harmless_families();
  p.changes = dose_ladder();
  const auto schemes = parse_scheme_list(in.scheme_list);
  auto part = [&](PartKind kind, std::string name, std::size_t index, double eps, const RunParams& r, long seeds) {
    p.parts.push_back({kind, std::move(name), index, eps, plan_ensemble(r, schemes, first_seeds(in.golden, seeds))});
  };
  std::vector<std::vector<double>> eps;
  for (std::size_t f = 0; f < p.families.size(); ++f)
    eps.push_back(family_perturbations(p.families[f].size, static_cast<std::size_t>(o.gates_per_family),
                                       family_seed(o.perturbation_seed, f)));
  auto null_gate = [&](std::size_t f, std::size_t k) {
    const HarmlessFamily& fam = p.families[f];
    part(PartKind::null_gate, "null-" + fam.name + "-g" + two_digits(k + 1), f, eps[f][k],
         perturbed(in.reference, *fam.parameter, eps[f][k]), o.null_seeds);
  };
  // The first gate of every family, then the scan, then the other gates: a pool cut short still
  // holds every family and its bifurcation size.
  for (std::size_t f = 0; f < p.families.size(); ++f) null_gate(f, 0);
  for (std::size_t f = 0; f < p.families.size(); ++f)
    for (double fraction : scan_fractions) {
      const double e = p.families[f].size * fraction;
      std::ostringstream name;
      name << "scan-" << p.families[f].name << "-" << fraction;
      part(PartKind::scan, name.str(), f, e, perturbed(in.reference, *p.families[f].parameter, e), o.scan_seeds);
    }
  for (std::size_t k = 1; k < static_cast<std::size_t>(o.gates_per_family); ++k)
    for (std::size_t f = 0; f < p.families.size(); ++f) null_gate(f, k);
  const Parameter& youngs = *find_parameter("material.youngs");
  std::vector<std::vector<double>> ladder_eps;
  for (std::size_t c = 0; c < p.changes.size(); ++c)
    ladder_eps.push_back(family_perturbations(ladder_youngs_size, static_cast<std::size_t>(o.realisations),
                                              ladder_seed(o.perturbation_seed, c)));
  for (std::size_t r = 0; r < static_cast<std::size_t>(o.realisations); ++r)
    for (std::size_t c = 0; c < p.changes.size(); ++c) {
      const RunParams changed = params_from_json(change_config(p.changes[c]), in.reference);
      part(PartKind::ladder, "ladder-" + p.changes[c].name + "-r" + std::to_string(r + 1), c, ladder_eps[c][r],
           perturbed(changed, youngs, ladder_eps[c][r]), o.change_seeds);
    }
  return p;
}

CalibrationPool read_pool(const CalibrationRequest& o, const CalibrationInputs& in, const PoolPlan& p, double& wall,
                          std::size_t& walls, const Say& say) {
  CalibrationPool pool;
  pool.golden = &in.golden;
  pool.families = p.families;
  pool.changes = p.changes;
  std::size_t complete_runs = 0, planned_runs = 0;
  std::size_t planned[3] = {0, 0, 0};
  for (const auto& part : p.parts) {
    const Found found = read_part(o, part, wall, walls);
    planned_runs += part.plan.runs.size();
    ++planned[static_cast<int>(part.kind)];
    Realisation r{part.name, part.index, part.eps, {}};
    bool whole = true;
    for (const auto& per_scheme : found) {
      r.runs.emplace_back();
      for (const auto& m : per_scheme) {
        if (m) r.runs.back().push_back(*m), ++complete_runs;
        else whole = false;
      }
    }
    if (!whole) continue;
    (part.kind == PartKind::null_gate ? pool.nulls : part.kind == PartKind::scan ? pool.scan : pool.ladder)
        .push_back(std::move(r));
  }
  // Refused here, naming the pool, before anything says what was read (an empty or unfinished pool
  // under --no-run once printed a pool, then failed inside the statistics).
  if (pool.nulls.empty())
    throw InputError("--pool", o.pool.string() + " holds " + std::to_string(complete_runs) + " of " +
                                   std::to_string(planned_runs) + " planned runs complete and no whole null gate" +
                                   (o.no_run ? " (--no-run uses the pool as it is)" : ""));
  tell(say, "pool read: " + std::to_string(complete_runs) + " of " + std::to_string(planned_runs) + " runs; " +
                std::to_string(pool.nulls.size()) + " of " + std::to_string(planned[0]) + " null gates, " +
                std::to_string(pool.scan.size()) + " of " + std::to_string(planned[1]) + " scan points, " +
                std::to_string(pool.ladder.size()) + " of " + std::to_string(planned[2]) + " change realisations whole");
  return pool;
}

nlohmann::ordered_json run_calibration(const CalibrationRequest& o, const Say& say) {
  const auto start = clock_type::now();
  const CalibrationInputs in = calibration_inputs(o);
  const PoolPlan p = plan_pool(o, in);
  std::error_code ec;
  if (o.no_run && !fs::is_directory(o.pool, ec))
    throw InputError("--pool", o.pool.string() + " is not a folder (--no-run reads the complete runs of an existing pool)");

  // --- 3. The runs (resumable).
  const nlohmann::json prov = provenance(1, process_command_line());
  if (!o.no_run) {
    std::size_t done = 0;
    for (const auto& part : p.parts) {
      const std::string head = part.name + " (part " + std::to_string(++done) + " of " + std::to_string(p.parts.size()) + ")";
      if (!o.archive.empty() && read_archived_part(o.archive, part.name, part.plan)) {
        tell(say, head + ": in the archive " + archived_part_file(o.archive, part.name).string());
        continue;
      }
      tell(say, head + ":");
      run_local_ensemble(part.plan, fs::path(o.pool) / part.name, o.jobs, prov, say, "--pool");
      if (!o.archive.empty()) {
        double wall = 0;
        std::size_t walls = 0;
        read_part(o, part, wall, walls);
        tell(say, part.name + ": archived in " + archived_part_file(o.archive, part.name).string());
      }
    }
  }

  double wall = 0;
  std::size_t walls = 0;
  const CalibrationPool pool = read_pool(o, in, p, wall, walls, say);

  // --- 5. The statistics and the document.
  nlohmann::ordered_json doc = calibrate_gate(pool, in.settings, in.cs);
  // The pool's run times are what the runs took beside whatever else ran: a record, not a speed
  // measurement (scripts/calibrate_gate.sh times a default gate on its own and adds it).
  doc["cost"] = {{"pool_mean_run_wall_seconds", walls ? wall / static_cast<double>(walls) : 0.0},
                 {"runs_timed", walls},
                 {"jobs", o.jobs}};
  doc["commands"] = {"scripts/calibrate_gate.sh", process_command_line()};
  // Relative to the reference folder: the same document on every machine (issue 23).
  doc["golden"] = {{"file", in.golden_file.filename().string()}, {"sha256", sha256_file(in.golden_file)},
                   {"blessed_utc", in.golden.blessed_utc}};
  doc["margins"] = {{"file", in.margins_file.filename().string()}, {"sha256", sha256_file(in.margins_file)},
                    {"frozen", "the margins were set before this pool was planned, from Young's modulus realisations "
                               "no null gate uses; the sha256 is that of the file judged with"}};
  doc["wall_seconds"] = std::chrono::duration<double>(clock_type::now() - start).count();
  return doc;
}

}  // namespace rocksph
