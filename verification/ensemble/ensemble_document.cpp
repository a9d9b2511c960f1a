#include "verification/ensemble/ensemble_document.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "verification/documents/ae_catalogue_json.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/documents/config.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/checks/trends.hpp"

namespace rocksph {

namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

// JSON number, or null when not finite (n < 2 has no sd or interval).
ojson number(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }

ojson stats_json(const SampleStats& s) {
  ojson j;
  j["n"] = s.n;
  j["mean"] = number(s.mean);
  j["sd"] = number(s.sd);
  j["min"] = number(s.min);
  j["max"] = number(s.max);
  j["ci95"] = std::isfinite(s.ci_lo) ? ojson::array({s.ci_lo, s.ci_hi}) : ojson(nullptr);
  return j;
}

ojson comparison_json(const Comparison& c) {
  ojson j;
  j["n"] = c.n;
  j["holds"] = c.holds;
  j["ties"] = c.ties;
  j["mean_difference"] = number(c.difference.mean);
  j["sd_difference"] = number(c.difference.sd);
  j["ci95"] = std::isfinite(c.difference.ci_lo) ? ojson::array({c.difference.ci_lo, c.difference.ci_hi})
                                                : ojson(nullptr);
  j["sign_test_p"] = c.sign_p;
  j["verdict"] = verdict_name(c.verdict);
  return j;
}

// Small containers and arrays of scalars on one line; larger objects one key a line, larger arrays of
// containers one element a line.
template <class J>
void pretty(std::string& out, const J& j, int indent) {
  const bool container = j.is_object() || (j.is_array() && !j.empty() && j.front().is_structured());
  std::string flat = j.dump();
  if (!container || j.empty() || flat.size() <= 300) {
    out += flat;
    return;
  }
  const std::string pad(static_cast<std::size_t>(indent) + 2, ' ');
  out += j.is_object() ? "{\n" : "[\n";
  bool first = true;
  for (const auto& [k, v] : j.items()) {
    if (!first) out += ",\n";
    first = false;
    out += pad;
    if (j.is_object()) out += J(k).dump() + ": ";
    pretty(out, v, indent + 2);
  }
  out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + (j.is_object() ? "}" : "]");
}

Verdict worst(Verdict a, Verdict b) { return static_cast<int>(a) > static_cast<int>(b) ? a : b; }

// values[scheme][metric][seed]
using SchemeValues = std::vector<std::vector<std::vector<double>>>;

SchemeValues scheme_values(const EnsemblePlan& plan, const std::vector<RunMetrics>& per_run) {
  const std::size_t nmetrics = metric_table().size(), nseeds = plan.seeds.size();
  SchemeValues values(plan.schemes.size(), std::vector<std::vector<double>>(nmetrics));
  for (std::size_t s = 0; s < plan.schemes.size(); ++s)
    for (std::size_t k = 0; k < nseeds; ++k)
      for (std::size_t m = 0; m < nmetrics; ++m)
        values[s][m].push_back(per_run[s * nseeds + k].values.at(m));  // plan.runs is scheme-major
  return values;
}

// What the ensemble is: seeds, schemes, the base parameters and every run's fingerprint.
void describe_plan(ojson& j, const EnsemblePlan& plan, const std::vector<RunMetrics>& per_run) {
  j["schema"] = ensemble_schema;
  j["seeds"] = plan.seeds;
  ojson schemes = ojson::array();
  for (const auto& s : plan.schemes)
    schemes.push_back({{"label", s.label}, {"scheme", s.scheme ? ojson(s.scheme) : ojson(nullptr)}, {"weibull_m", s.m}});
  j["schemes"] = schemes;
  j["note"] = "per scheme: n, mean, sample sd, min, max, the 95% t-interval of the mean (gsl_cdf_tdist_Pinv(0.975, "
              "n-1)) and the per-seed values in seed order; per trend: paired differences (later scheme minus "
              "earlier) over the same seeds, a one-sided sign test, and a verdict: robust (the 95% interval excludes "
              "zero on the trend's side), on average only (the mean difference is on that side, the interval "
              "includes zero), not reproduced";
  ojson base = ojson::parse(params_to_json(plan.base).dump());
  base["heterogeneity"]["weibull_m"] = "per scheme";
  base["heterogeneity"]["seed"] = "per run";
  j["base_parameters"] = base;
  ojson runs = ojson::array();
  for (std::size_t i = 0; i < plan.runs.size(); ++i)
    runs.push_back({{"dir", plan.runs[i].dir},
                    {"scheme", plan.schemes[plan.runs[i].scheme_index].label},
                    {"seed", plan.runs[i].seed},
                    {"fingerprint", per_run[i].fingerprint}});
  j["runs"] = runs;
}

// The mean curve of scheme s: every run samples sigma_a at the same steps, so average pointwise.
ojson mean_curve(const EnsemblePlan& plan, const std::vector<RunMetrics>& per_run, std::size_t s) {
  const std::size_t nseeds = plan.seeds.size();
  const RunMetrics& first = per_run[s * nseeds];
  for (std::size_t k = 1; k < nseeds; ++k) {
    const RunMetrics& r = per_run[s * nseeds + k];
    if (r.strain != first.strain || r.stress_MPa.size() != first.stress_MPa.size())
      throw std::runtime_error("ensemble: the curves of " + plan.runs[s * nseeds].dir + " and " +
                               plan.runs[s * nseeds + k].dir + " are not sampled on the same strain grid");
  }
  std::vector<double> mean, sd, lo, hi;
  std::vector<double> column(nseeds);
  for (std::size_t p = 0; p < first.strain.size(); ++p) {
    for (std::size_t k = 0; k < nseeds; ++k) column[k] = per_run[s * nseeds + k].stress_MPa[p];
    const SampleStats st = sample_stats(column);
    mean.push_back(st.mean);
    sd.push_back(nseeds >= 2 ? st.sd : 0.0);
    lo.push_back(st.min);
    hi.push_back(st.max);
  }
  return {{"strain", first.strain},
          {"stress_MPa_mean", mean},
          {"stress_MPa_sd", sd},
          {"stress_MPa_min", lo},
          {"stress_MPa_max", hi}};
}

// Scheme s's clustered AE events over all its seeds: the b-values (verification/documents/
// ae_catalogue_json.hpp) and N(>= M) on magnitudes k/10, for the Gutenberg-Richter figure.
ojson pooled_catalogue(const EnsemblePlan& plan, const std::vector<RunMetrics>& per_run, std::size_t s) {
  const std::size_t nseeds = plan.seeds.size();
  std::vector<CatalogueEntry> pooled;
  for (std::size_t k = 0; k < nseeds; ++k) {
    const auto& c = per_run[s * nseeds + k].catalogue;
    pooled.insert(pooled.end(), c.begin(), c.end());
  }
  std::vector<double> m;
  for (const CatalogueEntry& e : pooled)
    if (std::isfinite(e.magnitude)) m.push_back(e.magnitude);
  std::sort(m.begin(), m.end());
  std::vector<double> at, count;
  if (!m.empty())
    for (long k = static_cast<long>(std::floor(m.front() * 10)); k <= static_cast<long>(std::floor(m.back() * 10)); ++k) {
      const double mk = k / 10.0;
      at.push_back(mk);
      count.push_back(static_cast<double>(m.end() - std::lower_bound(m.begin(), m.end(), mk)));
    }
  return {{"events", pooled.size()},
          {"b_value", ojson::parse(b_values_to_json(b_values(pooled)).dump())},
          {"gutenberg_richter", {{"magnitude", at}, {"at_least", count}}}};
}

ojson per_scheme_json(const EnsemblePlan& plan, const std::vector<RunMetrics>& per_run, const SchemeValues& values) {
  const auto& metrics = metric_table();
  ojson per_scheme;
  for (std::size_t s = 0; s < plan.schemes.size(); ++s) {
    ojson e;
    e["weibull_m"] = plan.schemes[s].m;
    e["n"] = plan.seeds.size();
    ojson ms;
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      ojson st = stats_json(sample_stats(values[s][m]));
      st["values"] = values[s][m];
      ms[metrics[m].name] = st;
    }
    e["metrics"] = ms;
    e["curve"] = mean_curve(plan, per_run, s);
    e["ae_catalogue"] = pooled_catalogue(plan, per_run, s);
    per_scheme[plan.schemes[s].label] = e;
  }
  return per_scheme;
}

// `head` ({"from", "to"} or {"scheme"}) followed by the comparison's fields.
ojson labelled(ojson head, const Comparison& c) {
  const ojson fields = comparison_json(c);
  for (auto& [k, v] : fields.items()) head[k] = v;
  return head;
}

ojson trend_json(const TrendInfo& t, const EnsemblePlan& plan, const SchemeValues& values) {
  const std::size_t m = metric_index(t.metric);
  ojson tj;
  tj["name"] = t.name;
  tj["statement"] = t.statement;
  tj["metric"] = t.metric;
  tj["direction"] = t.direction > 0 ? "rises" : "falls";
  tj["paper"] = t.paper;
  ojson comps = ojson::array();
  Verdict overall = Verdict::robust;
  const auto& sc = plan.schemes;
  if (t.across_schemes) {
    for (std::size_t s = 0; s + 1 < sc.size(); ++s) {
      const Comparison c = paired_comparison(values[s][m], values[s + 1][m], t.direction);
      comps.push_back(labelled({{"from", sc[s].label}, {"to", sc[s + 1].label}}, c));
      overall = worst(overall, c.verdict);
    }
  } else {
    for (std::size_t s = 0; s < sc.size(); ++s) {
      const Comparison c = one_sample_comparison(values[s][m], t.direction);
      comps.push_back(labelled({{"scheme", sc[s].label}}, c));
      overall = worst(overall, c.verdict);
    }
  }
  const bool any = !comps.empty();
  tj["comparisons"] = comps;
  if (t.across_schemes && sc.size() > 2)
    tj["first_to_last"] = labelled({{"from", sc.front().label}, {"to", sc.back().label}},
                                   paired_comparison(values.front()[m], values.back()[m], t.direction));
  tj["verdict"] = any ? ojson(verdict_name(overall)) : ojson(nullptr);
  return tj;
}

}  // namespace

// ------------------------------------------------------------------------------------ metrics
RunMetrics run_metrics(const nlohmann::json& r) {
  RunMetrics out;
  out.values = metric_values(r);
  out.strain = r.at("curve").at("strain").get<std::vector<double>>();
  out.stress_MPa = r.at("curve").at("stress_MPa").get<std::vector<double>>();
  out.fingerprint = r.at("summary").at("fingerprint").get<std::string>();
  if (r.contains("ae_catalogue")) out.catalogue = read_catalogue_entries(r, "result.json");
  return out;
}

const std::vector<TrendInfo>& ensemble_trends() {
  // The paper's trends that have a direction to test on paired seeds (an ordering of the schemes
  // has none).
  static const std::vector<TrendInfo> t = [] {
    std::vector<TrendInfo> out;
    for (const auto& trend : paper_trends())
      if (trend.direction != 0) out.push_back(trend);
    return out;
  }();
  return t;
}

// ------------------------------------------------------------------------------------ the document
ojson ensemble_json(const EnsemblePlan& plan, const std::vector<RunMetrics>& per_run) {
  if (per_run.size() != plan.runs.size()) throw std::invalid_argument("ensemble_json: one RunMetrics per run");
  const SchemeValues values = scheme_values(plan, per_run);
  ojson j;
  describe_plan(j, plan, per_run);
  j["per_scheme"] = per_scheme_json(plan, per_run, values);
  ojson trends = ojson::array();
  for (const auto& t : ensemble_trends()) trends.push_back(trend_json(t, plan, values));
  j["trends"] = trends;
  const PaperTable1Row &first = paper_table1_row(1), &last = paper_table1_row(kPaperSchemes);
  j["paper"] = {{"source", "SPEC.md §9: one cohesion field per scheme"},
                {"ae_before_peak", {{"scheme1", first.ae_before_peak}, {"scheme4", last.ae_before_peak}}},
                {"ae_total", {{"scheme1", first.ae_final}, {"scheme4", last.ae_final}}},
                {"ae_percent", {{"scheme1", first.ae_percent}, {"scheme4", last.ae_percent}}}};
  return j;
}

RunParams ensemble_base_parameters(const nlohmann::json& ensemble) {
  if (!ensemble.is_object() || !ensemble.contains("base_parameters"))
    throw InputError("ensemble.base_parameters", "missing");
  nlohmann::json base = ensemble.at("base_parameters");
  if (base.is_object() && base.contains("heterogeneity") && base["heterogeneity"].is_object()) {
    base["heterogeneity"].erase("weibull_m");
    base["heterogeneity"].erase("seed");
  }
  try {
    return params_from_json(base);
  } catch (const InputError& e) {
    throw e.refiled("ensemble.base_parameters." + e.field);
  }
}

std::string ensemble_json_text(const ojson& ensemble) {
  std::string out;
  pretty(out, ensemble, 0);
  out += "\n";
  return out;
}

std::string write_ensemble_json(const EnsemblePlan& plan, const fs::path& out, nlohmann::json* hashes) {
  std::vector<RunMetrics> per_run;
  for (const auto& r : plan.runs) {
    const fs::path file = out / r.dir / "result.json";
    const ExistingRun e = check_existing_run(file, r.params);
    if (!e.keep) throw std::runtime_error(file.string() + ": " + e.reason);
    per_run.push_back(run_metrics(e.result));
    if (hashes) (*hashes)[r.dir] = sha256_file(file);
  }
  const std::string text = ensemble_json_text(ensemble_json(plan, per_run));
  write_file_atomic(out / "ensemble.json", text);
  return text;
}

}  // namespace rocksph
