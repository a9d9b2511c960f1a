#include "verification/ensemble.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_statistics_double.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <unistd.h>

#include "solver/run.hpp"
#include "verification/atomic_file.hpp"
#include "verification/config.hpp"
#include "verification/format.hpp"
#include "verification/paper.hpp"
#include "verification/provenance.hpp"
#include "verification/result_io.hpp"
#include "verification/trends.hpp"

namespace rocksph {

namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

// "a,b,c" -> {"a","b","c"}, spaces around entries allowed; an empty entry is an error.
std::vector<std::string> split_list(const std::string& text, const char* option) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    std::size_t comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    item = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    if (item.empty())
      throw InputError(option, "empty entry in \"" + text + "\" (expected a comma-separated list, e.g. 1,2,3)");
    out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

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

// The first dotted key whose value differs between two parameter documents ("" when equal).
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b, const std::string& prefix) {
  if (a.is_object() && b.is_object()) {
    for (const auto& [k, v] : b.items()) {
      auto it = a.find(k);
      if (it == a.end()) return prefix + k + " is missing";
      std::string d = first_difference(*it, v, prefix + k + ".");
      if (!d.empty()) return d;
    }
    for (const auto& [k, v] : a.items())
      if (!b.contains(k)) return prefix + k + " is not planned";
    return "";
  }
  if (a == b) return "";
  std::string key = prefix.empty() ? "parameters" : prefix.substr(0, prefix.size() - 1);
  return key + " is " + a.dump() + ", planned " + b.dump();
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

std::size_t metric_index(const std::string& name) {
  const auto& ms = ensemble_metrics();
  for (std::size_t k = 0; k < ms.size(); ++k)
    if (ms[k].name == name) return k;
  throw std::logic_error("ensemble: unknown metric " + name);
}

}  // namespace

// ------------------------------------------------------------------------------------ the plan
std::vector<EnsembleScheme> parse_scheme_list(const std::string& text) {
  std::vector<EnsembleScheme> out;
  for (const auto& item : split_list(text, "--schemes")) {
    int n = 0;
    auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), n);
    if (ec != std::errc{} || ptr != item.data() + item.size() || n < 1 || n > kPaperSchemes)
      throw InputError("--schemes", "scheme \"" + item + "\": must be 1, 2, 3 or 4 (m = " + paper_shape_list() + ")");
    out.push_back({"scheme" + std::to_string(n), n, scheme_shape(n)});
  }
  return out;
}

std::vector<EnsembleScheme> parse_shape_list(const std::string& text) {
  std::vector<EnsembleScheme> out;
  for (const auto& item : split_list(text, "--shapes")) {
    double m = 0;
    auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), m);
    if (ec != std::errc{} || ptr != item.data() + item.size() || !std::isfinite(m) || m <= 0 || m > 100)
      throw InputError("--shapes", "shape \"" + item + "\": must be a number in (0, 100]");
    out.push_back({"m" + short_number(m), 0, m});
  }
  return out;
}

std::vector<std::uint64_t> parse_seed_list(const std::string& text) {
  std::vector<std::uint64_t> out;
  for (const auto& item : split_list(text, "--seed-list")) {
    std::uint64_t v = 0;
    auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.front() < '0' || item.front() > '9' || ec != std::errc{} || ptr != item.data() + item.size())
      throw InputError("--seed-list", "seed \"" + item + "\": must be an integer in [0, 2^64)");
    out.push_back(v);
  }
  return out;
}

std::vector<std::uint64_t> seeds_up_to(long n) {
  if (n < 1) throw InputError("--seeds", "must be >= 1 (seeds 1..N), not " + std::to_string(n));
  if (n > 100000) throw InputError("--seeds", "must be <= 100000, not " + std::to_string(n));
  std::vector<std::uint64_t> out;
  for (long k = 1; k <= n; ++k) out.push_back(static_cast<std::uint64_t>(k));
  return out;
}

EnsemblePlan plan_ensemble(const RunParams& base, std::vector<EnsembleScheme> schemes,
                           std::vector<std::uint64_t> seeds) {
  if (schemes.empty()) throw InputError("--schemes", "no schemes given");
  if (seeds.empty()) throw InputError("--seeds", "no seeds given");
  if (base.heterogeneity.uniform_cohesion > 0)
    throw InputError("heterogeneity.uniform_cohesion",
                     "an ensemble varies the Weibull cohesion field; a uniform cohesion makes every seed the same");
  std::stable_sort(schemes.begin(), schemes.end(), [](const auto& a, const auto& b) { return a.m < b.m; });
  for (std::size_t k = 1; k < schemes.size(); ++k)
    if (schemes[k].m == schemes[k - 1].m)
      throw InputError(schemes[k].scheme ? "--schemes" : "--shapes",
                       "m = " + short_number(schemes[k].m) + " given twice (" + schemes[k - 1].label + ", " +
                           schemes[k].label + ")");
  std::sort(seeds.begin(), seeds.end());
  for (std::size_t k = 1; k < seeds.size(); ++k)
    if (seeds[k] == seeds[k - 1])
      throw InputError("--seed-list", "seed " + std::to_string(seeds[k]) + " given twice");

  EnsemblePlan plan;
  plan.base = base;
  plan.schemes = std::move(schemes);
  plan.seeds = std::move(seeds);
  for (std::size_t s = 0; s < plan.schemes.size(); ++s) {
    for (std::uint64_t seed : plan.seeds) {
      EnsembleRun run;
      run.scheme_index = s;
      run.seed = seed;
      run.dir = plan.schemes[s].label + "/seed" + std::to_string(seed);
      run.params = plan.schemes[s].scheme ? scheme_params(plan.schemes[s].scheme, base) : shape_params(plan.schemes[s].m, base);
      run.params.heterogeneity.seed = seed;
      try {
        validate(run.params);
      } catch (const InputError& e) {
        if (e.field == "heterogeneity.weibull_m")
          throw InputError(plan.schemes[s].scheme ? "--schemes" : "--shapes", e.what());
        throw;
      }
      plan.runs.push_back(std::move(run));
    }
  }
  return plan;
}

// ------------------------------------------------------------------------------------ resume
ExistingRun check_existing_run(const fs::path& result_json, const RunParams& planned) {
  std::error_code ec;
  if (!fs::exists(result_json, ec)) return {false, "missing"};
  nlohmann::json r;
  try {
    r = read_result(result_json);
  } catch (const std::exception& e) {
    return {false, std::string("unreadable: ") + e.what()};
  }
  RunParams found;
  try {
    found = params_from_json(r.at("parameters"));
  } catch (const std::exception& e) {
    return {false, std::string("unreadable parameters: ") + e.what()};
  }
  if (!params_equal(found, planned)) {
    std::string d = first_difference(params_to_json(found), params_to_json(planned), "");
    return {false, "parameters differ: " + (d.empty() ? std::string("(field-by-field)") : d)};
  }
  return {true, "complete", std::move(r)};
}

std::vector<std::size_t> runs_to_do(const EnsemblePlan& plan, const fs::path& out, std::vector<std::string>* reasons) {
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const auto& run = plan.runs[i];
    ExistingRun e = check_existing_run(out / run.dir / "result.json", run.params);
    if (e.keep) continue;
    todo.push_back(i);
    if (reasons && e.reason != "missing") reasons->push_back(run.dir + ": " + e.reason);
  }
  return todo;
}

// ------------------------------------------------------------------------------------ statistics
SampleStats sample_stats(const std::vector<double>& x) {
  SampleStats s;
  s.n = x.size();
  if (x.empty()) return s;
  s.mean = gsl_stats_mean(x.data(), 1, x.size());
  gsl_stats_minmax(&s.min, &s.max, x.data(), 1, x.size());
  if (x.size() >= 2) {
    s.sd = gsl_stats_sd_m(x.data(), 1, x.size(), s.mean);
    s.t = gsl_cdf_tdist_Pinv(0.975, static_cast<double>(x.size() - 1));
    const double half = s.t * s.sd / std::sqrt(static_cast<double>(x.size()));
    s.ci_lo = s.mean - half;
    s.ci_hi = s.mean + half;
  }
  return s;
}

double sign_test_p(int holds, int n) {
  if (n <= 0 || holds <= 0) return 1.0;
  if (holds > n) throw std::invalid_argument("sign_test_p: holds > n");
  // P(K >= holds) = P(K > holds - 1).
  return gsl_cdf_binomial_Q(static_cast<unsigned>(holds - 1), 0.5, static_cast<unsigned>(n));
}

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::robust: return "robust";
    case Verdict::on_average_only: return "on average only";
    case Verdict::not_reproduced: return "not reproduced";
  }
  return "?";
}

Verdict judge(const SampleStats& d, int direction) {
  if (d.n == 0 || !std::isfinite(d.mean) || direction * d.mean <= 0) return Verdict::not_reproduced;
  if (std::isfinite(d.ci_lo) && (direction > 0 ? d.ci_lo > 0 : d.ci_hi < 0)) return Verdict::robust;
  return Verdict::on_average_only;
}

Comparison one_sample_comparison(const std::vector<double>& d, int direction) {
  Comparison c;
  c.n = static_cast<int>(d.size());
  for (double v : d) {
    if (v == 0) ++c.ties;
    else if (direction * v > 0) ++c.holds;
  }
  c.difference = sample_stats(d);
  c.sign_p = sign_test_p(c.holds, c.n - c.ties);
  c.verdict = judge(c.difference, direction);
  return c;
}

Comparison paired_comparison(const std::vector<double>& from, const std::vector<double>& to, int direction) {
  if (from.size() != to.size()) throw std::invalid_argument("paired_comparison: samples of different sizes");
  std::vector<double> d(from.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = to[i] - from[i];
  return one_sample_comparison(d, direction);
}

// ------------------------------------------------------------------------------------ metrics
const std::vector<MetricInfo>& ensemble_metrics() {
  static const std::vector<MetricInfo> m = {
      {"peak_stress_MPa", "peak sigma_c (MPa)"},
      {"peak_strain", "strain at the peak eps_c"},
      {"ae_before_peak", "AE events up to the peak"},
      {"ae_total", "final AE (events in the whole run)"},
      {"ae_rate_max", "maximum AE rate (events per AE bin)"},
      {"ae_rate_max_strain", "strain at the maximum AE rate"},
      {"failed_shear", "particles shear-failed at the end"},
      {"failed_tensile", "particles tensile-failed at the end"},
      {"mode_changes", "tensile-failed particles that later failed in shear"},
      {"capped_events", "applications of the edge cap"},
      {"capped_particles", "particles ever capped"},
      {"ae_percent", "final AE as a share of the particles (%)"},
      {"pre_peak_ae_share", "AE before the peak / final AE"},
      {"rate_max_after_peak_strain", "strain of the maximum AE rate minus the peak strain"},
      {"band_outside_share", "failed particles outside the main shear band / failed"},
      {"band_spans", "the main shear band reaches two faces (1) or not (0)"},
  };
  return m;
}

RunMetrics run_metrics(const nlohmann::json& r) {
  RunMetrics out;
  const auto& s = r.at("summary");
  auto num = [&](const char* k) { return s.at(k).get<double>(); };
  const double particles = static_cast<double>(r.at("cohesion_MPa").size());
  const double ae_total = num("ae_total");
  const ShearBand band = main_shear_band(r);
  for (const auto& m : ensemble_metrics()) {
    const std::string name = m.name;
    double v = 0;
    if (name == "ae_percent") v = particles > 0 ? 100.0 * ae_total / particles : 0.0;
    else if (name == "pre_peak_ae_share") v = ae_total > 0 ? num("ae_before_peak") / ae_total : 0.0;
    else if (name == "rate_max_after_peak_strain") v = num("ae_rate_max_strain") - num("peak_strain");
    else if (name == "band_outside_share") v = band.outside_share;
    else if (name == "band_spans") v = band.spans ? 1.0 : 0.0;
    else v = num(m.name);
    out.values.push_back(v);
  }
  out.strain = r.at("curve").at("strain").get<std::vector<double>>();
  out.stress_MPa = r.at("curve").at("stress_MPa").get<std::vector<double>>();
  out.fingerprint = s.at("fingerprint").get<std::string>();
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
  const auto& metrics = ensemble_metrics();
  const std::size_t nseeds = plan.seeds.size();
  auto run_of = [&](std::size_t scheme, std::size_t seed) -> const RunMetrics& {
    return per_run[scheme * nseeds + seed];  // plan.runs is scheme-major
  };
  // values[scheme][metric][seed]
  std::vector<std::vector<std::vector<double>>> values(plan.schemes.size(),
                                                       std::vector<std::vector<double>>(metrics.size()));
  for (std::size_t s = 0; s < plan.schemes.size(); ++s)
    for (std::size_t k = 0; k < nseeds; ++k)
      for (std::size_t m = 0; m < metrics.size(); ++m) values[s][m].push_back(run_of(s, k).values.at(m));

  ojson j;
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
  {
    ojson base = ojson::parse(params_to_json(plan.base).dump());
    base["heterogeneity"]["weibull_m"] = "per scheme";
    base["heterogeneity"]["seed"] = "per run";
    j["base_parameters"] = base;
  }
  ojson runs = ojson::array();
  for (std::size_t i = 0; i < plan.runs.size(); ++i)
    runs.push_back({{"dir", plan.runs[i].dir},
                    {"scheme", plan.schemes[plan.runs[i].scheme_index].label},
                    {"seed", plan.runs[i].seed},
                    {"fingerprint", per_run[i].fingerprint}});
  j["runs"] = runs;

  ojson per_scheme;
  for (std::size_t s = 0; s < plan.schemes.size(); ++s) {
    ojson e;
    e["weibull_m"] = plan.schemes[s].m;
    e["n"] = nseeds;
    ojson ms;
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      ojson st = stats_json(sample_stats(values[s][m]));
      st["values"] = values[s][m];
      ms[metrics[m].name] = st;
    }
    e["metrics"] = ms;
    // The mean curve: every run samples sigma_a at the same steps, so average pointwise.
    const RunMetrics& first = run_of(s, 0);
    for (std::size_t k = 1; k < nseeds; ++k) {
      const RunMetrics& r = run_of(s, k);
      if (r.strain != first.strain || r.stress_MPa.size() != first.stress_MPa.size())
        throw std::runtime_error("ensemble: the curves of " + plan.runs[s * nseeds].dir + " and " +
                                 plan.runs[s * nseeds + k].dir + " are not sampled on the same strain grid");
    }
    std::vector<double> mean, sd, lo, hi;
    std::vector<double> column(nseeds);
    for (std::size_t p = 0; p < first.strain.size(); ++p) {
      for (std::size_t k = 0; k < nseeds; ++k) column[k] = run_of(s, k).stress_MPa[p];
      const SampleStats st = sample_stats(column);
      mean.push_back(st.mean);
      sd.push_back(nseeds >= 2 ? st.sd : 0.0);
      lo.push_back(st.min);
      hi.push_back(st.max);
    }
    e["curve"] = {{"strain", first.strain},
                  {"stress_MPa_mean", mean},
                  {"stress_MPa_sd", sd},
                  {"stress_MPa_min", lo},
                  {"stress_MPa_max", hi}};
    per_scheme[plan.schemes[s].label] = e;
  }
  j["per_scheme"] = per_scheme;

  ojson trends = ojson::array();
  for (const auto& t : ensemble_trends()) {
    const std::size_t m = metric_index(t.metric);
    ojson tj;
    tj["name"] = t.name;
    tj["statement"] = t.statement;
    tj["metric"] = t.metric;
    tj["direction"] = t.direction > 0 ? "rises" : "falls";
    tj["paper"] = t.paper;
    ojson comps = ojson::array();
    bool any = false;
    Verdict overall = Verdict::robust;
    if (t.across_schemes) {
      for (std::size_t s = 0; s + 1 < plan.schemes.size(); ++s) {
        const Comparison c = paired_comparison(values[s][m], values[s + 1][m], t.direction);
        ojson cj = {{"from", plan.schemes[s].label}, {"to", plan.schemes[s + 1].label}};
        const ojson cjs = comparison_json(c);
        for (auto& [k, v] : cjs.items()) cj[k] = v;
        comps.push_back(cj);
        overall = worst(overall, c.verdict);
        any = true;
      }
    } else {
      for (std::size_t s = 0; s < plan.schemes.size(); ++s) {
        const Comparison c = one_sample_comparison(values[s][m], t.direction);
        ojson cj = {{"scheme", plan.schemes[s].label}};
        const ojson cjs = comparison_json(c);
        for (auto& [k, v] : cjs.items()) cj[k] = v;
        comps.push_back(cj);
        overall = worst(overall, c.verdict);
        any = true;
      }
    }
    tj["comparisons"] = comps;
    if (t.across_schemes && plan.schemes.size() > 2) {
      const Comparison c = paired_comparison(values.front()[m], values.back()[m], t.direction);
      ojson cj = {{"from", plan.schemes.front().label}, {"to", plan.schemes.back().label}};
      const ojson cjs = comparison_json(c);
      for (auto& [k, v] : cjs.items()) cj[k] = v;
      tj["first_to_last"] = cj;
    }
    tj["verdict"] = any ? ojson(verdict_name(overall)) : ojson(nullptr);
    trends.push_back(tj);
  }
  j["trends"] = trends;
  const PaperTable1Row &first = paper_table1_row(1), &last = paper_table1_row(kPaperSchemes);
  j["paper"] = {{"source", "SPEC.md §9: one cohesion field per scheme"},
                {"ae_before_peak", {{"scheme1", first.ae_before_peak}, {"scheme4", last.ae_before_peak}}},
                {"ae_total", {{"scheme1", first.ae_final}, {"scheme4", last.ae_final}}},
                {"ae_percent", {{"scheme1", first.ae_percent}, {"scheme4", last.ae_percent}}}};
  return j;
}

std::string ensemble_json_text(const ojson& ensemble) {
  std::string out;
  pretty(out, ensemble, 0);
  out += "\n";
  return out;
}

// ------------------------------------------------------------------------------------ running
namespace {

using clock_type = std::chrono::steady_clock;

long particles_of(const RunParams& p) {
  return std::lround(p.geometry.width / p.geometry.dx) * std::lround(p.geometry.height / p.geometry.dx);
}

// The files of one finished run, as text, with what the progress line shows.
struct Finished {
  std::size_t todo = 0;  // index into the to-do list
  int rank = 0;
  std::string host;
  double wall = 0, peak_MPa = 0;
  long ae = 0;
  std::string result, curve, ae_csv;
};

// For MPI: a JSON header line, then the three texts back to back.
std::string pack(const Finished& f) {
  nlohmann::json h = {{"todo", f.todo}, {"rank", f.rank}, {"host", f.host}, {"wall", f.wall},
                      {"peak_MPa", f.peak_MPa}, {"ae", f.ae},
                      {"sizes", {f.result.size(), f.curve.size(), f.ae_csv.size()}}};
  return h.dump() + "\n" + f.result + f.curve + f.ae_csv;
}

Finished unpack(const std::string& s) {
  const auto nl = s.find('\n');
  if (nl == std::string::npos) throw std::runtime_error("malformed result message from a rank");
  const auto h = nlohmann::json::parse(s.substr(0, nl));
  Finished f;
  f.todo = h.at("todo").get<std::size_t>();
  f.rank = h.at("rank").get<int>();
  f.host = h.at("host").get<std::string>();
  f.wall = h.at("wall").get<double>();
  f.peak_MPa = h.at("peak_MPa").get<double>();
  f.ae = h.at("ae").get<long>();
  const auto sizes = h.at("sizes").get<std::vector<std::size_t>>();
  const std::size_t pos = nl + 1;
  if (sizes.size() != 3 || pos + sizes[0] + sizes[1] + sizes[2] != s.size())
    throw std::runtime_error("truncated result message from rank " + std::to_string(f.rank));
  f.result = s.substr(pos, sizes[0]);
  f.curve = s.substr(pos + sizes[0], sizes[1]);
  f.ae_csv = s.substr(pos + sizes[0] + sizes[1], sizes[2]);
  return f;
}

struct Cancelled {};

// One rank's runs on `jobs` worker threads. Workers only compute and format: finished runs queue up
// for the calling thread, which writes or sends them.
class Pool {
 public:
  Pool(std::vector<std::size_t> mine, const std::vector<EnsembleTodo>& todo, const EnsembleExecution& exec, int rank)
      : mine_(std::move(mine)), todo_(todo), exec_(exec), rank_(rank),
        progress_(static_cast<std::size_t>(std::max(1, exec.jobs))) {
    const int n = std::min<int>(std::max(1, exec.jobs), static_cast<int>(mine_.size()));
    for (int w = 0; w < n; ++w) workers_.emplace_back([this, w] { work(w); });
  }
  ~Pool() {
    stop_ = true;
    for (auto& t : workers_)
      if (t.joinable()) t.join();
  }
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;

  // Waits up to `wait` for a finished run; rethrows a worker's error.
  std::optional<Finished> next(std::chrono::milliseconds wait) {
    std::unique_lock lock(mutex_);
    cv_.wait_for(lock, wait, [&] { return !done_.empty() || error_; });
    if (error_) std::rethrow_exception(error_);
    if (done_.empty()) return std::nullopt;
    Finished f = std::move(done_.front());
    done_.pop_front();
    return f;
  }
  long partial_work() const {  // particle-steps of the runs in progress
    long s = 0;
    for (const auto& p : progress_) s += p.load();
    return s;
  }
  std::size_t count() const { return mine_.size(); }

 private:
  void work(int w) {
    try {
      while (!stop_) {
        const std::size_t k = next_.fetch_add(1);
        if (k >= mine_.size()) return;
        const EnsembleTodo& t = todo_[mine_[k]];
        if (const char* f = std::getenv("ROCKSPH_ENSEMBLE_FAIL_RANK"); f && *f && std::atoi(f) == rank_)
          throw std::runtime_error("injected failure (ROCKSPH_ENSEMBLE_FAIL_RANK=" + std::string(f) + ")");
        const long np = particles_of(t.params);
        auto& slot = progress_[static_cast<std::size_t>(w)];
        RunObserver obs;
        obs.progress_every = 20;
        obs.progress = [&](const Progress& p) {
          if (stop_) throw Cancelled{};
          slot = static_cast<long>(p.step) * np;
        };
        RunResult r = run_specimen(t.params, exec_.threads, obs);
        nlohmann::json prov = exec_.provenance.is_object() ? exec_.provenance : nlohmann::json::object();
        prov["threads"] = r.threads;
        prov["ensemble_run"] = {{"dir", t.dir}, {"rank", rank_}, {"host", exec_.host}};
        Finished f;
        f.todo = mine_[k];
        f.rank = rank_;
        f.host = exec_.host;
        f.wall = r.wall_seconds;
        f.peak_MPa = r.summary.peak_stress / 1e6;
        f.ae = r.summary.ae_total;
        f.result = result_json_text(result_to_json(r, prov));
        f.curve = curve_csv(r);
        f.ae_csv = ae_csv(r);
        slot = 0;
        std::lock_guard lock(mutex_);
        done_.push_back(std::move(f));
        cv_.notify_all();
      }
    } catch (const Cancelled&) {
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      stop_ = true;
      cv_.notify_all();
    }
  }

  std::vector<std::size_t> mine_;
  const std::vector<EnsembleTodo>& todo_;
  const EnsembleExecution& exec_;
  int rank_;
  std::vector<std::atomic<long>> progress_;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Finished> done_;
  std::exception_ptr error_;
  std::vector<std::thread> workers_;  // last: started once everything above exists
};

std::string duration(double s) {
  char b[64];
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  if (t >= 3600) std::snprintf(b, sizeof b, "%ldh%02ldm%02lds", t / 3600, t / 60 % 60, t % 60);
  else if (t >= 60) std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(b, sizeof b, "%.1fs", s);
  return b;
}

void write_run_files(const fs::path& dir, const Finished& f) {
  write_file_atomic(dir / "curve.csv", f.curve);
  write_file_atomic(dir / "ae.csv", f.ae_csv);
  write_file_atomic(dir / "result.json", f.result);  // last: its presence means a complete set
}

// Temporary files an interrupted writer left in a run folder that is about to be redone.
void remove_stale_temporaries(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) fs::remove(e.path(), ec);
}

}  // namespace

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::vector<EnsembleTodo> ensemble_todo(const EnsemblePlan& plan, const fs::path& out,
                                        std::vector<std::string>* redo_reasons) {
  std::vector<EnsembleTodo> todo;
  for (std::size_t i : runs_to_do(plan, out, redo_reasons)) {
    const auto& r = plan.runs[i];
    todo.push_back({i, r.dir, r.params, particles_of(r.params) * r.params.numerics.steps});
  }
  return todo;
}

std::string todo_to_text(const std::vector<EnsembleTodo>& todo) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& t : todo) a.push_back({{"run", t.run}, {"dir", t.dir}, {"params", params_to_json(t.params)}});
  return a.dump();
}

std::vector<EnsembleTodo> todo_from_text(const std::string& text) {
  std::vector<EnsembleTodo> out;
  for (const auto& e : nlohmann::json::parse(text)) {
    EnsembleTodo t;
    t.run = e.at("run").get<std::size_t>();
    t.dir = e.at("dir").get<std::string>();
    t.params = params_from_json(e.at("params"));
    t.work = particles_of(t.params) * t.params.numerics.steps;
    out.push_back(std::move(t));
  }
  return out;
}

nlohmann::json execute_ensemble(const std::vector<EnsembleTodo>& todo, const fs::path& out,
                                const EnsembleExecution& exec, const EnsembleTransport& transport) {
  const auto start = clock_type::now();
  const bool root = transport.rank == 0;
  const bool remote = transport.size > 1;
  std::vector<std::size_t> mine;
  for (std::size_t k = 0; k < todo.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(std::max(1, transport.size))) == transport.rank)
      mine.push_back(k);
  if (root)  // rank 0 writes every run's files
    for (const auto& t : todo) remove_stale_temporaries(out / t.dir);

  Pool pool(mine, todo, exec, transport.rank);
  nlohmann::json done = nlohmann::json::array();
  if (!root) {
    for (std::size_t sent = 0; sent < pool.count();) {
      if (auto f = pool.next(std::chrono::milliseconds(200))) {
        transport.send(pack(*f));
        ++sent;
      }
    }
    return done;
  }
  long total_work = 0, done_work = 0;
  for (const auto& t : todo) total_work += t.work;
  std::size_t received = 0;
  auto last_line = clock_type::now();
  while (received < todo.size()) {
    std::optional<Finished> f = pool.next(std::chrono::milliseconds(remote ? 50 : 200));
    if (!f && remote && transport.receive) {
      if (auto msg = transport.receive()) f = unpack(*msg);
    }
    const auto now = clock_type::now();
    const double elapsed = std::chrono::duration<double>(now - start).count();
    const long partial = pool.partial_work();
    if (f) {
      if (f->todo >= todo.size()) throw std::runtime_error("a result message for an unknown run");
      const EnsembleTodo& t = todo[f->todo];
      write_run_files(out / t.dir, *f);
      ++received;
      done_work += t.work;
      done.push_back({{"dir", t.dir}, {"rank", f->rank}, {"host", f->host}, {"wall_seconds", f->wall}});
      if (exec.say) {
        const double rate = elapsed > 0 ? (done_work + partial) / elapsed : 0;
        const double eta = rate > 0 ? (total_work - done_work - partial) / rate : NAN;
        char line[512];
        std::snprintf(line, sizeof line, "run %zu of %zu done: %s (%s%.1f s; peak %.3f MPa, AE %ld); elapsed %s, ETA %s",
                      received, todo.size(), t.dir.c_str(),
                      remote ? ("rank " + std::to_string(f->rank) + ", ").c_str() : "", f->wall, f->peak_MPa, f->ae,
                      duration(elapsed).c_str(), received == todo.size() ? "0s" : duration(eta).c_str());
        exec.say(line);
      }
      last_line = now;
    } else if (exec.say && now - last_line >= std::chrono::seconds(std::max(1, exec.progress_every_s))) {
      last_line = now;
      const double rate = elapsed > 0 ? (done_work + partial) / elapsed : 0;
      const double eta = rate > 0 ? (total_work - done_work - partial) / rate : NAN;
      char line[256];
      std::snprintf(line, sizeof line, "%zu of %zu runs done, %.0f%% of the work; %.3g M particle-steps/s; elapsed %s, ETA %s",
                    received, todo.size(), total_work > 0 ? 100.0 * (done_work + partial) / total_work : 100.0,
                    rate * 1e-6, duration(elapsed).c_str(), duration(eta).c_str());
      exec.say(line);
    }
  }
  return done;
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

void write_ensemble_provenance(const fs::path& out, const nlohmann::json& provenance, const EnsembleRecord& rec,
                               const std::string& ensemble_text, const nlohmann::json& hashes) {
  nlohmann::json prov = provenance.is_object() ? provenance : nlohmann::json::object();
  prov["threads"] = rec.threads;
  std::vector<std::string> hosts;
  for (const auto& d : rec.done) {
    const std::string h = d.value("host", "");
    if (!h.empty() && std::find(hosts.begin(), hosts.end(), h) == hosts.end()) hosts.push_back(h);
  }
  prov["ensemble"] = {{"mode", rec.mode},
                      {"ranks", rec.ranks},
                      {"jobs_per_rank", rec.jobs},
                      {"threads_per_run", rec.threads},
                      {"hosts", hosts},
                      {"runs", rec.runs},
                      {"kept", rec.runs - rec.done_now},
                      {"done_now", rec.done_now},
                      {"wall_seconds", rec.wall_seconds},
                      {"particle_steps_done_now", rec.work_done},
                      {"particle_steps_per_second", rec.wall_seconds > 0 ? rec.work_done / rec.wall_seconds : 0.0},
                      {"done", rec.done},
                      {"ensemble_json_sha256", sha256_hex(ensemble_text)},
                      {"result_json_sha256", hashes}};
  // Earlier invocations on this folder (a resumed or re-reported ensemble keeps their timings).
  nlohmann::json history = nlohmann::json::array();
  try {
    const nlohmann::json old = read_json_file(out / "provenance.json", "provenance");
    if (old.is_object() && old.contains("ensemble") && old["ensemble"].is_object()) {
      const auto& oe = old["ensemble"];
      if (oe.contains("history") && oe["history"].is_array()) history = oe["history"];
      nlohmann::json entry = nlohmann::json::object();
      for (const char* k : {"date_utc", "command", "git_commit", "git_dirty"})
        if (old.contains(k)) entry[k] = old[k];
      for (const char* k : {"mode", "ranks", "jobs_per_rank", "threads_per_run", "hosts", "done_now", "kept",
                            "wall_seconds", "particle_steps_per_second"})
        if (oe.contains(k)) entry[k] = oe[k];
      history.push_back(entry);
      if (history.size() > 100) history.erase(history.begin(), history.end() - 100);
    }
  } catch (const std::exception&) {
    // No earlier provenance.json, or an unreadable one: no history.
  }
  prov["ensemble"]["history"] = history;
  write_file_atomic(out / "provenance.json", prov.dump(2) + "\n");
}

nlohmann::json run_local_ensemble(const EnsemblePlan& plan, const fs::path& out, int jobs,
                                  const nlohmann::json& provenance, const std::function<void(const std::string&)>& say) {
  const auto start = clock_type::now();
  std::vector<std::string> reasons;
  const std::vector<EnsembleTodo> todo = ensemble_todo(plan, out, &reasons);
  if (say) {
    say(std::to_string(plan.runs.size()) + " runs, " + std::to_string(plan.runs.size() - todo.size()) +
        " complete, " + std::to_string(todo.size()) + " to do on " + std::to_string(jobs) + " job(s)");
    for (const auto& r : reasons) say("redo " + r);
  }
  EnsembleExecution exec;
  exec.jobs = std::max(1, jobs);
  exec.provenance = provenance;
  exec.host = host_name();
  exec.say = say;
  EnsembleRecord rec;
  rec.jobs = exec.jobs;
  rec.runs = plan.runs.size();
  rec.done_now = todo.size();
  rec.done = execute_ensemble(todo, out, exec);
  for (const auto& t : todo) rec.work_done += t.work;
  nlohmann::json hashes = nlohmann::json::object();
  const std::string text = write_ensemble_json(plan, out, &hashes);
  rec.wall_seconds = std::chrono::duration<double>(clock_type::now() - start).count();
  write_ensemble_provenance(out, provenance, rec, text, hashes);
  return nlohmann::json::parse(text);
}

}  // namespace rocksph
