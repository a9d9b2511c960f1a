#include "verification/gate/calibration_reader.hpp"

#include <algorithm>
#include <cmath>

#include "solver/errors.hpp"
#include "verification/documents/json.hpp"
#include "verification/gate/gate_calibration.hpp"

namespace rocksph {

namespace {

using json = nlohmann::json;

const json& need(const json& j, const char* key, const std::string& at) { return json_member(j, key, at); }

// A number, or NaN for null (a spread the document could not measure).
double number_or_nan(const json& j, const char* key, const std::string& at) {
  const json& v = need(j, key, at);
  if (v.is_null()) return NAN;
  if (!v.is_number()) throw InputError(at + "." + key, "not a number");
  return v.get<double>();
}

double number(const json& j, const char* key, const std::string& at) {
  const double v = number_or_nan(j, key, at);
  if (!std::isfinite(v)) throw InputError(at + "." + key, "not a finite number");
  return v;
}

long count(const json& j, const char* key, const std::string& at) {
  const json& v = need(j, key, at);
  if (!v.is_number_integer() || v.get<long>() < 0) throw InputError(at + "." + key, "not a count");
  return v.get<long>();
}

CalibratedRate rate_of(const json& j, const std::string& at) {
  CalibratedRate r;
  r.count = count(j, "count", at);
  r.trials = count(j, "trials", at);
  r.rate = number(j, "rate", at);
  const json& ci = need(j, "ci95", at);
  if (!ci.is_array() || ci.size() != 2 || !ci[0].is_number() || !ci[1].is_number())
    throw InputError(at + ".ci95", "not an interval [lo, hi]");
  r.lo = ci[0].get<double>(), r.hi = ci[1].get<double>();
  if (r.count > r.trials || !(r.lo <= r.rate && r.rate <= r.hi))
    throw InputError(at, "count above trials, or a rate outside its interval");
  return r;
}

std::vector<CalibratedTrials> trials_of(const json& per_size, const std::string& at) {
  if (!per_size.is_object() || per_size.empty()) throw InputError(at, "must hold the trials per size");
  std::vector<CalibratedTrials> out;
  for (const auto& [size, t] : per_size.items()) {
    const std::string tat = at + "." + size;
    CalibratedTrials x;
    x.size = size;
    x.changed = rate_of(need(t, "changed", tat), tat + ".changed");
    x.equivalent = rate_of(need(t, "equivalent", tat), tat + ".equivalent");
    x.inconclusive = rate_of(need(t, "inconclusive", tat), tat + ".inconclusive");
    x.mean_seeds_used = number(t, "mean_seeds_used", tat);
    out.push_back(x);
  }
  return out;
}

CalibratedChange change_of(const json& c, const std::string& at) {
  CalibratedChange x;
  const json& name = need(c, "name", at);
  const json& parameter = need(c, "parameter", at);
  if (!name.is_string() || !parameter.is_string()) throw InputError(at, "name and parameter must be strings");
  x.name = name.get<std::string>(), x.parameter = parameter.get<std::string>();
  x.value = number(c, "value", at);
  x.relative_change = number(c, "relative_change", at);
  for (const auto& [scheme, cells] : need(c, "effect", at).items())
    if (cells.is_object() && cells.contains("peak_stress_MPa"))
      x.peak_effect_percent[scheme] = number_or_nan(cells.at("peak_stress_MPa"), "percent", at + ".effect." + scheme);
  const json& per_size = need(c, "per_size", at);
  if (!per_size.is_object()) throw InputError(at + ".per_size", "not an object");
  for (const auto& [size, t] : per_size.items())
    x.detected.emplace_back(size, rate_of(need(t, "changed", at + ".per_size." + size), at + ".per_size." + size + ".changed"));
  return x;
}

}  // namespace

std::optional<CalibratedSpread> Calibration::spread_of(const std::string& scheme, const std::string& metric) const {
  auto s = spread.find(scheme);
  if (s == spread.end()) return std::nullopt;
  auto m = s->second.find(metric);
  if (m == s->second.end()) return std::nullopt;
  return m->second;
}

std::optional<double> Calibration::worst_detectable(std::size_t size_index, const std::string& metric) const {
  std::optional<double> worst;
  for (const auto& [scheme, cells] : detectable.at(size_index).second)
    if (auto it = cells.find(metric); it != cells.end() && std::isfinite(it->second))
      worst = std::max(worst.value_or(it->second), it->second);
  return worst;
}

Calibration calibration_from_json(const json& j) {
  const std::string at = "gate_calibration";
  Calibration c;
  if (!j.is_object()) throw InputError(at, "not a JSON object");
  const json& schema = need(j, "schema", at);
  if (!schema.is_string() || schema.get<std::string>() != gate_calibration_schema)
    throw InputError(at + ".schema", std::string("expected \"") + gate_calibration_schema + "\"");
  const json& pool = need(j, "pool", at);
  c.golden_seeds = count(pool, "golden_seeds", at + ".pool");
  c.perturbed_seeds = count(pool, "perturbed_seeds", at + ".pool");
  c.perturbed_runs = count(pool, "perturbed_runs", at + ".pool");
  const json& schemes = need(pool, "schemes", at + ".pool");
  if (!schemes.is_array()) throw InputError(at + ".pool.schemes", "not an array");
  for (const auto& s : schemes) c.schemes.push_back(s.get<int>());
  c.decorrelated_share = number(need(pool, "decorrelated", at + ".pool"), "share", at + ".pool.decorrelated");

  const json& spread = need(need(j, "chaos_vs_heterogeneity", at), "per_scheme", at + ".chaos_vs_heterogeneity");
  for (const auto& [scheme, metrics] : spread.items())
    for (const auto& [metric, x] : metrics.items()) {
      const std::string mat = at + ".chaos_vs_heterogeneity.per_scheme." + scheme + "." + metric;
      c.spread[scheme][metric] = {number_or_nan(x, "field_sd_percent", mat), number_or_nan(x, "chaos_sd_percent", mat)};
    }

  c.alpha = number(need(j, "settings", at), "alpha", at + ".settings");
  c.null = trials_of(need(need(j, "null", at), "per_size", at + ".null"), at + ".null.per_size");
  const json& changes = need(need(j, "power", at), "changes", at + ".power");
  if (!changes.is_array()) throw InputError(at + ".power.changes", "not an array");
  for (std::size_t i = 0; i < changes.size(); ++i)
    c.power.push_back(change_of(changes[i], at + ".power.changes[" + std::to_string(i) + "]"));

  const json& mde = need(need(j, "minimal_detectable_effect", at), "per_size", at + ".minimal_detectable_effect");
  if (!mde.is_object()) throw InputError(at + ".minimal_detectable_effect.per_size", "not an object");
  for (const auto& [size, per_scheme] : mde.items()) {
    std::map<std::string, std::map<std::string, double>> cells;
    for (const auto& [scheme, metrics] : per_scheme.items())
      for (const auto& [metric, x] : metrics.items())
        cells[scheme][metric] = number_or_nan(x, "percent", at + ".minimal_detectable_effect.per_size." + size + "." +
                                                               scheme + "." + metric);
    c.detectable.emplace_back(size, std::move(cells));
  }

  if (j.contains("cost") && j["cost"].is_object() && j["cost"].contains("measured_gate_16_seeds")) {
    const json& m = j["cost"]["measured_gate_16_seeds"];
    c.gate_seconds = number(m, "wall_seconds", at + ".cost.measured_gate_16_seeds");
    c.gate_jobs = m.value("jobs", 0L);
  }
  return c;
}

}  // namespace rocksph
