#include "verification/convergence/study.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "solver/parameter_table.hpp"
#include "verification/checks/elastic_checks.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/documents/config.hpp"
#include "verification/documents/format.hpp"
#include "verification/documents/json.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/documents/reference_dir.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/ensemble/ensemble.hpp"
#include "verification/ensemble/golden_ensemble.hpp"

namespace rocksph {

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;
using ojson = nlohmann::ordered_json;

std::string mm(double dx) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", dx * 1e3);
  return b;
}

namespace {

void tell(const Say& say, const std::string& line) {
  if (say) say(line);
}

// Every comma-separated item a decimal number: "2," has an empty last item, "0x2" is not decimal.
std::vector<double> parse_numbers(const std::string& text, const char* option) {
  std::vector<double> out;
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = text.find(',', from);
    const std::string item = text.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    const double v = decimal_number_text(item) ? std::strtod(item.c_str(), nullptr) : 0.0;
    if (!decimal_number_text(item) || !std::isfinite(v))
      throw InputError(option, "'" + item.substr(0, 40) + "' is not a decimal number");
    out.push_back(v);
    if (comma == std::string::npos) return out;
    from = comma + 1;
  }
}

// "2,1,0.5" -> metres, coarse to fine, each half the previous (Richardson needs a constant ratio).
std::vector<double> parse_dx_list(const std::string& text, const char* option) {
  std::vector<double> out = parse_numbers(text, option);
  for (double& v : out) {
    if (!(v > 0)) throw InputError(option, "each spacing must be a positive number of mm");
    v *= 1e-3;
  }
  for (std::size_t k = 1; k < out.size(); ++k)
    if (std::abs(out[k - 1] / out[k] - 2.0) > 1e-9)
      throw InputError(option, "must halve from each value to the next, coarse to fine (e.g. 2,1,0.5,0.25)");
  return out;
}

// --- 2. one elastic level, cached in its own file -------------------------------------------------
// The cache is rocksph's own file, but a tampered or cut one gave a raw [json.exception] naming
// neither file nor field (issue 24): every field is checked, and an error names FILE.field.
double cached_number(const nlohmann::json& j, const char* key, const fs::path& file) {
  const nlohmann::json& v = json_member(j, key, file.string());
  if (!v.is_number()) throw InputError(file.string() + "." + key, "must be a number (got " + json_echo(v) + ")");
  return v.get<double>();
}

RunParams cached_parameters(const nlohmann::json& j, const fs::path& file) {
  try {
    return params_from_json(json_member(j, "parameters", file.string()));
  } catch (const InputError& e) {
    if (e.field.rfind(file.string(), 0) == 0) throw;
    throw InputError(file.string() + ".parameters." + e.field, e.reason);
  }
}

ElasticLevel elastic_level(const RunParams& p, const fs::path& file, bool run, int threads) {
  ElasticLevel l;
  l.dx = p.geometry.dx;
  if (fs::exists(file)) {
    const nlohmann::json j = read_json_file(file, "elastic level");
    if (params_equal(cached_parameters(j, file), p)) {
      l.p_wave = cached_number(j, "p_wave_speed", file);
      l.bar_wave = cached_number(j, "bar_wave_speed", file);
      l.modulus = cached_number(j, "modulus", file);
      l.seconds = cached_number(j, "seconds", file);
      return l;
    }
  }
  if (!run) throw InputError("--no-run", file.string() + " is missing or from other parameters");
  const auto start = clock_type::now();
  l.p_wave = measured_p_wave_speed(p, threads);
  l.bar_wave = measured_bar_wave_speed(p, threads);
  l.modulus = measured_modulus(p, threads);
  l.seconds = std::chrono::duration<double>(clock_type::now() - start).count();
  ojson j = {{"parameters", params_to_json(p)}, {"p_wave_speed", l.p_wave}, {"bar_wave_speed", l.bar_wave},
             {"modulus", l.modulus},            {"seconds", l.seconds}};
  write_file_atomic(file, j.dump(1) + "\n");
  return l;
}

// The headline lines of the study, from its document: the paper's resolution against the limit.
std::vector<std::string> summary_lines(const ojson& elastic, const ojson& failure) {
  std::vector<std::string> out;
  for (const auto& s : elastic) {
    if (s.at("h_over_dx").get<double>() != 1.2) continue;
    for (const auto& q : s.at("quantities"))
      for (const auto& l : q.at("levels"))
        if (l.at("dx_mm").get<double>() == 1.0) {
          char b[320];
          std::snprintf(b, sizeof b, "elastic, h/dx 1.2 %s, %s at dx = 1 mm: %+.2f%% from the continuum, %+.2f%% from the "
                        "discretisation's limit (%.4f x continuum)",
                        s.at("gradient_correction").get<bool>() ? "corrected" : "plain", q.at("quantity").get<std::string>().c_str(),
                        100 * l.at("error_vs_continuum").get<double>(), 100 * l.at("error_vs_limit").get<double>(),
                        q.at("limit_factor").get<double>());
          out.push_back(b);
        }
  }
  for (const auto& s : failure)
    for (const auto& q : s.at("quantities"))
      out.push_back("scheme " + std::to_string(s.at("scheme").get<int>()) + ", " + q.at("quantity").get<std::string>() + ": " +
                    q.at("statement").get<std::string>());
  return out;
}

}  // namespace

StudyPlan plan_study(const StudyRequest& o) {
  StudyPlan plan;
  plan.base = o.config.empty() ? RunParams{} : params_from_json(read_json_file(o.config, "--config"));
  const std::vector<double> dxs = parse_dx_list(o.dx, "--dx"), h_dxs = parse_dx_list(o.other_dx, "--other-h-spacings");
  const std::vector<double> hs = parse_numbers(o.h_over_dx, "--h-over-dx");
  if (o.elastic_only && o.failure_only) throw InputError("--elastic-only", "excludes --failure-only");
  if (o.seeds < 2 || o.seeds > 64) throw InputError("--seeds", "must lie in 2..64 (a spread needs two)");
  if (!(std::isfinite(o.cell_mm) && o.cell_mm > 0)) throw InputError("--cell", "must be a positive number of mm");
  if (o.jobs < 1 || o.jobs > 256) throw InputError("--jobs", "must lie in 1..256");
  plan.out = o.out;
  try {  // the folder must take a file before hours of runs, not after them
    fs::create_directories(plan.out);
    write_file_atomic(plan.out / ".rocksph-write-probe", "");
    fs::remove(plan.out / ".rocksph-write-probe");
  } catch (const std::exception& e) {
    throw InputError("--out", "cannot write into " + plan.out.string() + " (" + e.what() + ")");
  }
  if (!o.failure_only)
    for (std::size_t k = 0; k < hs.size(); ++k)
      for (bool corrected : {false, true}) {
        ElasticPlan s;
        s.s.h_over_dx = hs[k];
        s.s.corrected = corrected;
        for (double dx : k == 0 ? dxs : h_dxs) {
          RunParams p = plan.base;
          p.geometry.h_over_dx = hs[k];
          p.numerics.gradient_correction = corrected;
          s.params.push_back(at_resolution(p, dx));
        }
        plan.series.push_back(std::move(s));
      }
  const auto schemes = parse_scheme_list(o.schemes);
  plan.schemes = schemes.size();
  if (!o.elastic_only) {
    RunParams cells = plan.base;
    cells.heterogeneity.cell = o.cell_mm * 1e-3;
    for (double dx : dxs) plan.failure.emplace_back(dx, plan_ensemble(at_resolution(cells, dx), schemes, seeds_up_to(o.seeds)));
    const std::vector<double> h = parse_numbers(o.fixed_h, "--fixed-h");
    if (h.size() != 1 || !(h[0] >= 0)) throw InputError("--fixed-h", "must be one smoothing length in mm (0: no fixed-h path)");
    if (h[0] > 0) {
      plan.fixed_h = h[0] * 1e-3;
      for (double dx : parse_dx_list(o.fixed_h_dx, "--fixed-h-spacings"))
        plan.failure_fixed_h.emplace_back(dx, plan_ensemble(at_fixed_h(cells, dx, plan.fixed_h), schemes, seeds_up_to(o.seeds)));
    }
  }
  return plan;
}

void measure_elastic(StudyPlan& plan, const StudyRequest& o, const Say& say) {
  for (auto& s : plan.series) {
    const std::string name = "h" + mm(s.s.h_over_dx * 1e-3) + (s.s.corrected ? "-corrected" : "-plain");
    for (const auto& p : s.params) {
      const ElasticLevel l = elastic_level(p, plan.out / "elastic" / name / ("dx" + mm(p.geometry.dx) + ".json"), !o.no_run, o.threads);
      char line[256];
      std::snprintf(line, sizeof line, "elastic %s dx %s mm: c_p %.1f m/s, c_bar %.1f m/s, E' %.3f GPa (%.0f s)", name.c_str(),
                    mm(p.geometry.dx).c_str(), l.p_wave, l.bar_wave, l.modulus / 1e9, l.seconds);
      tell(say, line);
      s.s.levels.push_back(l);
    }
  }
}

namespace {

std::vector<FailureScheme> run_levels(const std::vector<std::pair<double, EnsemblePlan>>& levels, std::size_t schemes,
                                      const fs::path& root, const StudyRequest& o, const nlohmann::json& prov, const Say& say) {
  // No failure ensembles (--elastic-only): no schemes either, rather than schemes without levels.
  if (levels.empty()) return {};
  std::vector<FailureScheme> failure(schemes);
  for (const auto& [dx, ensemble] : levels) {
    const fs::path dir = root / ("dx" + mm(dx));
    if (!o.no_run) {
      tell(say, "failure runs at dx = " + mm(dx) + " mm (h/dx " + number_text(ensemble.base.geometry.h_over_dx) + ") into " +
                    dir.string());
      run_local_ensemble(ensemble, dir, o.jobs, prov, say);
    }
    for (std::size_t s = 0; s < ensemble.schemes.size(); ++s) {
      failure[s].scheme = ensemble.schemes[s].scheme;
      failure[s].m = ensemble.schemes[s].m;
      FailureLevel level;
      level.dx = dx;
      for (const auto& r : ensemble.runs) {
        if (r.scheme_index != s) continue;
        const ExistingRun e = check_existing_run(dir / r.dir / "result.json", r.params);
        if (!e.keep) throw InputError("--out", (dir / r.dir).string() + ": " + e.reason);
        level.seeds.push_back(r.seed);
        level.runs.push_back(failure_values(e.result));
      }
      failure[s].levels.push_back(std::move(level));
    }
  }
  return failure;
}

}  // namespace

std::vector<FailureScheme> run_failure(const StudyPlan& plan, const StudyRequest& o, const nlohmann::json& prov,
                                       const Say& say) {
  return run_levels(plan.failure, plan.schemes, plan.out / "failure", o, prov, say);
}

std::vector<FailureScheme> run_failure_fixed_h(const StudyPlan& plan, const StudyRequest& o, const nlohmann::json& prov,
                                               const Say& say) {
  return run_levels(plan.failure_fixed_h, plan.schemes, plan.out / ("failure-h" + mm(plan.fixed_h)), o, prov, say);
}

// The fixed grid at the paper's dx is the ordinary field (heterogeneity.cell = dx): those runs must be
// the golden ensemble's, bit for bit, when the golden holds their parameters.
ojson golden_fingerprint_check(const StudyPlan& plan, const Say& say) {
  ojson golden_check = {{"compared", 0}, {"identical", 0}};
  const fs::path golden_file = reference_dir().path / "golden" / "ensemble.json";
  if (!fs::exists(golden_file)) return golden_check;
  const GoldenEnsemble golden = golden_ensemble_from_json(read_json_file(golden_file, "golden"));
  for (const auto& [dx, ensemble] : plan.failure) {
    RunParams plain = ensemble.base;
    plain.heterogeneity.cell = 0;
    if (dx != golden.base.geometry.dx || !params_diff(golden.base, plain).empty()) continue;
    for (const auto& r : ensemble.runs) {
      const int scheme = ensemble.schemes[r.scheme_index].scheme;
      for (std::size_t s = 0; s < golden.schemes.size(); ++s)
        for (std::size_t i = 0; i < golden.seeds.size(); ++i)
          if (golden.schemes[s] == scheme && golden.seeds[i] == r.seed) {
            const ExistingRun e = check_existing_run(plan.out / "failure" / ("dx" + mm(dx)) / r.dir / "result.json", r.params);
            golden_check["compared"] = golden_check["compared"].get<int>() + 1;
            if (e.keep && e.result.at("summary").at("fingerprint").get<std::string>() == golden.members[s][i].fingerprint)
              golden_check["identical"] = golden_check["identical"].get<int>() + 1;
          }
    }
  }
  tell(say, "the fixed-grid runs at the golden's dx against " + golden_file.string() + ": " +
      std::to_string(golden_check["identical"].get<int>()) + " of " + std::to_string(golden_check["compared"].get<int>()) +
      " bitwise identical");
  return golden_check;
}

ojson study_document(const StudyPlan& plan, const std::vector<FailureScheme>& failure, const ojson& golden_check,
                     const StudyRequest& o, const nlohmann::json& prov, double invocation_seconds,
                     const std::vector<FailureScheme>& failure_fixed_h) {
  std::vector<ElasticSeries> elastic;
  double elastic_seconds = 0, failure_seconds = 0;
  for (const auto& s : plan.series) {
    elastic.push_back(s.s);
    for (const auto& l : s.s.levels) elastic_seconds += l.seconds;
  }
  for (const auto* study : {&failure, &failure_fixed_h})
    for (const auto& s : *study)
      for (const auto& l : s.levels)
        for (const auto& r : l.runs) failure_seconds += r.seconds;
  ojson doc;
  doc["schema"] = convergence_schema;
  doc["settings"] = {{"dx_mm", o.dx}, {"h_over_dx", o.h_over_dx}, {"h_dx_mm", o.other_dx}, {"schemes", o.schemes},
                     {"seeds", o.seeds}, {"cell_mm", o.cell_mm}, {"base_parameters", params_to_json(plan.base)}};
  if (plan.fixed_h > 0) doc["settings"]["fixed_h"] = {{"h_mm", o.fixed_h}, {"dx_mm", o.fixed_h_dx}};
  doc["elastic"] = elastic_study_json(plan.base, elastic);
  doc["failure"] = failure_study_json(failure);
  if (plan.fixed_h > 0)
    doc["failure_fixed_h"] = {{"h_mm", plan.fixed_h * 1e3}, {"dx_mm", o.fixed_h_dx}, {"schemes", failure_study_json(failure_fixed_h, false)}};
  doc["failure_golden_check"] = golden_check;
  doc["summary"] = summary_lines(doc["elastic"], doc["failure"]);
  const double total = elastic_seconds + failure_seconds / std::max(1, o.jobs);
  doc["cost"] = {{"elastic_seconds", elastic_seconds},
                 {"failure_run_seconds", failure_seconds},
                 {"jobs", o.jobs},
                 {"total_seconds", total},
                 {"note", "elastic measurements on " + std::string(o.threads > 0 ? std::to_string(o.threads) : "all") +
                              " threads plus the failure runs' single-threaded wall time divided by " +
                              std::to_string(o.jobs) + " jobs; this invocation took " +
                              std::to_string(static_cast<long>(invocation_seconds)) + " s (resumed levels are not re-run)"}};
  doc["provenance"] = prov;
  return doc;
}

ojson run_convergence_study(const StudyRequest& request, const Say& say) {
  const auto start = clock_type::now();
  StudyPlan plan = plan_study(request);
  measure_elastic(plan, request, say);
  const nlohmann::json prov = provenance(1, process_command_line());
  const std::vector<FailureScheme> failure = run_failure(plan, request, prov, say);
  const std::vector<FailureScheme> fixed_h = run_failure_fixed_h(plan, request, prov, say);
  const ojson golden_check = golden_fingerprint_check(plan, say);
  const double seconds = std::chrono::duration<double>(clock_type::now() - start).count();
  return study_document(plan, failure, golden_check, request, prov, seconds, fixed_h);
}

}  // namespace rocksph
