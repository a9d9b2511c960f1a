#include "verification/ensemble/golden_ensemble.hpp"

#include <algorithm>
#include <cmath>

#include "verification/documents/config.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/ensemble/ensemble.hpp"

namespace rocksph {

namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

const json& need(const json& j, const char* key, const std::string& at) { return json_member(j, key, at); }

double need_number(const json& j, const char* key, const std::string& at) {
  const json& v = need(j, key, at);
  if (!v.is_number()) throw InputError(at + "." + key, "not a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw InputError(at + "." + key, "not finite");
  return x;
}

bool non_negative_integer(const json& v) {
  return v.is_number_unsigned() || (v.is_number_integer() && v.get<long long>() >= 0);
}

}  // namespace

EnsembleMember member_of_result(const json& r) {
  EnsembleMember m;
  m.seed = r.at("parameters").at("heterogeneity").at("seed").get<std::uint64_t>();
  const RunMetrics rm = run_metrics(r);
  m.fingerprint = rm.fingerprint;
  m.metrics = rm.values;
  for (const auto& e : r.at("events")) {
    const long s = e.at("step").get<long>();
    if (m.first_ae_step < 0 || s < m.first_ae_step) m.first_ae_step = s;
  }
  const auto& steps = r.at("curve").at("step");
  const auto& stress = r.at("curve").at("stress_MPa");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const long s = steps[i].get<long>();
    if (m.first_ae_step >= 0 && s >= m.first_ae_step) break;
    m.elastic_step.push_back(s);
    m.elastic_stress_MPa.push_back(stress[i].get<double>());
  }
  return m;
}

ojson golden_ensemble_json(const GoldenEnsemble& g) {
  const auto& metrics = metric_table();
  auto held = [&](std::size_t k) { return golden_has_metric(g, k); };
  ojson j;
  j["schema"] = golden_ensemble_schema;
  j["note"] = "per scheme and seed: the summary metrics, the final-state fingerprint, the step of the first AE event "
              "and the sigma_a curve at the samples before it (the elastic layer). base_parameters are every run's "
              "parameters except heterogeneity.weibull_m (the scheme's) and heterogeneity.seed (the run's). Written "
              "by rocksph bless --ensemble; read by rocksph gate.";
  j["reason"] = g.reason;
  j["blessed_utc"] = g.blessed_utc;
  j["base_parameters"] = ojson::parse(params_to_json(g.base).dump());
  j["schemes"] = g.schemes;
  j["seeds"] = g.seeds;
  ojson names = ojson::array();
  for (std::size_t k = 0; k < metrics.size(); ++k)
    if (held(k)) names.push_back(metrics[k].name);
  j["metrics"] = names;
  ojson runs = ojson::object();
  for (std::size_t s = 0; s < g.schemes.size(); ++s) {
    ojson list = ojson::array();
    for (const auto& m : g.members[s]) {
      ojson values = ojson::object();
      for (std::size_t k = 0; k < metrics.size(); ++k)
        if (held(k)) values[metrics[k].name] = m.metrics.at(k);
      list.push_back({{"seed", m.seed},
                      {"fingerprint", m.fingerprint},
                      {"first_ae_step", m.first_ae_step},
                      {"metrics", values},
                      {"elastic", {{"step", m.elastic_step}, {"stress_MPa", m.elastic_stress_MPa}}}});
    }
    runs["scheme" + std::to_string(g.schemes[s])] = list;
  }
  j["runs"] = runs;
  j["provenance"] = ojson::parse(g.provenance.is_object() ? g.provenance.dump() : "{}");
  return j;
}

namespace {

// The metrics the document lists, each a name of metric_table() once.
std::vector<bool> listed_metrics(const json& j, const std::string& at) {
  std::vector<bool> has(metric_table().size(), false);
  const json& names = need(j, "metrics", at);
  if (!names.is_array() || names.empty()) throw InputError(at + ".metrics", "must be a non-empty array of metric names");
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string mat = at + ".metrics[" + std::to_string(i) + "]";
    const Metric* m = names[i].is_string() ? find_metric(names[i].get<std::string>()) : nullptr;
    if (!m) throw InputError(mat, "not a metric of this build (known: " + metric_names() + ")");
    const std::size_t k = metric_index(m->name);
    if (has[k]) throw InputError(mat, "\"" + std::string(m->name) + "\" is listed twice");
    has[k] = true;
  }
  return has;
}

// Run i of a scheme's list: its seed (the golden's i-th), fingerprint, first AE step, the listed
// metrics (NaN for the others) and the elastic curve.
EnsembleMember member_from_json(const json& r, const std::string& rat, std::uint64_t seed, const std::vector<bool>& has) {
  EnsembleMember m;
  const json& s = need(r, "seed", rat);
  if (!non_negative_integer(s) || s.get<std::uint64_t>() != seed)
    throw InputError(rat + ".seed", "expected " + std::to_string(seed) + ", got " + s.dump());
  m.seed = seed;
  const json& fp = need(r, "fingerprint", rat);
  if (!fp.is_string()) throw InputError(rat + ".fingerprint", "not a string");
  m.fingerprint = fp.get<std::string>();
  const json& first = need(r, "first_ae_step", rat);
  if (!first.is_number_integer()) throw InputError(rat + ".first_ae_step", "not an integer");
  m.first_ae_step = first.get<long>();
  const json& values = need(r, "metrics", rat);
  const auto& metrics = metric_table();
  for (std::size_t k = 0; k < metrics.size(); ++k)
    m.metrics.push_back(has[k] ? need_number(values, metrics[k].name, rat + ".metrics") : NAN);
  const json& elastic = need(r, "elastic", rat);
  const json& steps = need(elastic, "step", rat + ".elastic");
  const json& stress = need(elastic, "stress_MPa", rat + ".elastic");
  if (!steps.is_array() || !stress.is_array() || steps.size() != stress.size())
    throw InputError(rat + ".elastic", "step and stress_MPa must be arrays of one length");
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (!steps[k].is_number_integer() || !stress[k].is_number() || !std::isfinite(stress[k].get<double>()))
      throw InputError(rat + ".elastic[" + std::to_string(k) + "]", "not an integer step and a finite stress");
    m.elastic_step.push_back(steps[k].get<long>());
    m.elastic_stress_MPa.push_back(stress[k].get<double>());
  }
  return m;
}

}  // namespace

GoldenEnsemble golden_ensemble_from_json(const json& j) {
  const std::string at = "golden";
  if (!j.is_object()) throw InputError(at, "not a JSON object");
  const json& schema = need(j, "schema", at);
  if (!schema.is_string() || schema.get<std::string>() != golden_ensemble_schema)
    throw InputError(at + ".schema", std::string("expected \"") + golden_ensemble_schema + "\", got " + schema.dump());
  GoldenEnsemble g;
  try {
    g.base = params_from_json(need(j, "base_parameters", at));
  } catch (const InputError& e) {
    throw e.refiled(at + ".base_parameters." + e.field);
  }
  g.reason = need(j, "reason", at).is_string() ? j["reason"].get<std::string>() : "";
  g.blessed_utc = j.value("blessed_utc", "");
  g.provenance = j.value("provenance", json::object());

  const json& schemes = need(j, "schemes", at);
  if (!schemes.is_array() || schemes.empty()) throw InputError(at + ".schemes", "must be a non-empty array");
  for (std::size_t i = 0; i < schemes.size(); ++i) {
    const auto& v = schemes[i];
    if (!v.is_number_integer() || v.get<int>() < 1 || v.get<int>() > 4 ||
        (!g.schemes.empty() && v.get<int>() <= g.schemes.back()))
      throw InputError(at + ".schemes[" + std::to_string(i) + "]", "must be the schemes 1..4, ascending, once each");
    g.schemes.push_back(v.get<int>());
  }
  const json& seeds = need(j, "seeds", at);
  if (!seeds.is_array() || seeds.empty()) throw InputError(at + ".seeds", "must be a non-empty array");
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    if (!non_negative_integer(seeds[i]) || (!g.seeds.empty() && seeds[i].get<std::uint64_t>() <= g.seeds.back()))
      throw InputError(at + ".seeds[" + std::to_string(i) + "]", "must be non-negative integers, ascending, once each");
    g.seeds.push_back(seeds[i].get<std::uint64_t>());
  }

  g.has_metric = listed_metrics(j, at);
  const json& runs = need(j, "runs", at);
  for (int scheme : g.schemes) {
    const std::string key = "scheme" + std::to_string(scheme);
    const std::string sat = at + ".runs." + key;
    const json& list = need(runs, key.c_str(), at + ".runs");
    if (!list.is_array() || list.size() != g.seeds.size())
      throw InputError(sat, "must hold one run per seed (" + std::to_string(g.seeds.size()) + ")");
    std::vector<EnsembleMember> members;
    for (std::size_t i = 0; i < list.size(); ++i)
      members.push_back(member_from_json(list[i], sat + "[" + std::to_string(i) + "]", g.seeds[i], g.has_metric));
    g.members.push_back(std::move(members));
  }
  return g;
}

GoldenEnsemble bless_golden_ensemble(const RunParams& base, long seeds, const std::filesystem::path& work, int jobs,
                                     const std::string& reason, const Say& say) {
  const EnsemblePlan plan = plan_ensemble(base, parse_scheme_list("1,2,3,4"), seeds_up_to(seeds));
  if (jobs < 1) throw InputError("--jobs", "must be >= 1");
  const json prov = provenance(1, process_command_line());
  run_local_ensemble(plan, work, jobs, prov, say, "--work");
  GoldenEnsemble g;
  g.base = plan.base;
  g.seeds = plan.seeds;
  for (const auto& s : plan.schemes) g.schemes.push_back(s.scheme);
  g.members.resize(plan.schemes.size());
  for (const auto& r : plan.runs)
    g.members[r.scheme_index].push_back(member_of_result(read_result(work / r.dir / "result.json")));
  g.reason = reason;
  g.blessed_utc = utc_now();
  g.provenance = prov;
  return g;
}

bool golden_has_metric(const GoldenEnsemble& g, std::size_t k) { return g.has_metric.empty() || g.has_metric.at(k); }

double golden_mean(const GoldenEnsemble& g, std::size_t s, std::size_t k) {
  double sum = 0;
  for (const auto& m : g.members.at(s)) sum += m.metrics.at(k);
  return sum / static_cast<double>(g.members.at(s).size());
}

}  // namespace rocksph
