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

double calibration_number(const json& j, const char* key, const std::string& at) {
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
  r.of = count(j, "of", at);
  r.rate = calibration_number(j, "rate", at);
  const json& ci = need(j, "ci95", at);
  if (!ci.is_array() || ci.size() != 2 || !ci[0].is_number() || !ci[1].is_number())
    throw InputError(at + ".ci95", "not an interval [lo, hi]");
  r.lo = ci[0].get<double>(), r.hi = ci[1].get<double>();
  if (r.count > r.of || !(r.lo <= r.rate && r.rate <= r.hi))
    throw InputError(at, "count above its realisations, or a rate outside its interval");
  return r;
}

std::string text(const json& j, const char* key, const std::string& at) {
  const json& v = need(j, key, at);
  if (!v.is_string()) throw InputError(at + "." + key, "not a string");
  return v.get<std::string>();
}

std::vector<CalibratedOutcomes> outcomes_of(const json& per_size, const std::string& at) {
  if (!per_size.is_object() || per_size.empty()) throw InputError(at, "must hold the outcomes per size");
  std::vector<CalibratedOutcomes> out;
  for (const auto& [size, outcomes] : per_size.items()) {
    const json& t = outcomes;  // a lambda may not capture a structured binding under clang 14
    const std::string tat = at + "." + size;
    CalibratedOutcomes x;
    x.size = size;
    x.realisations = count(t, "independent_realisations", tat);
    auto rate = [&](const char* key) { return rate_of(need(t, key, tat), tat + "." + key); };
    x.identical = rate("identical");
    x.equivalent = rate("equivalent");
    x.shifted_within_margin = rate("shifted_within_margin");
    x.beyond_margin = rate("beyond_margin");
    x.changed = rate("changed");
    x.inconclusive = rate("inconclusive");
    x.mean_seeds_used = calibration_number(t, "mean_seeds_used", tat);
    out.push_back(x);
  }
  return out;
}

CalibratedChange read_change(const json& c, const std::string& at) {
  CalibratedChange x;
  x.name = text(c, "name", at);
  x.parameter = text(c, "parameter", at);
  x.value = calibration_number(c, "value", at);
  x.relative_change = calibration_number(c, "relative_change", at);
  const json& realisations = need(c, "realisations", at);
  if (!realisations.is_array()) throw InputError(at + ".realisations", "not an array");
  x.realisations = static_cast<long>(realisations.size());
  x.outcomes = outcomes_of(need(c, "per_size", at), at + ".per_size");
  for (const auto& [scheme, cells] : need(c, "effect", at).items())
    if (cells.is_object() && cells.contains("peak_stress_MPa"))
      x.peak_effect_percent[scheme] = number_or_nan(cells.at("peak_stress_MPa"), "percent", at + ".effect." + scheme);
  const std::string fat = at + ".fewest_seeds_for_80_percent_power";
  const json& fewest = need(c, "fewest_seeds_for_80_percent_power", at);
  x.fewest_seeds = count(fewest, "seeds", fat);
  x.fewest_cell = text(fewest, "cell", fat);
  const std::string pat = at + ".predicted_fail";
  const json& predicted = need(c, "predicted_fail", at);
  x.predicted_fail_null = calibration_number(predicted, "with_null_sd", pat);
  x.predicted_fail_own = calibration_number(predicted, "with_own_sd", pat);
  x.observed_fail = count(predicted, "observed", pat);
  if (x.observed_fail > count(predicted, "of", pat)) throw InputError(pat + ".observed", "more than its realisations");
  return x;
}

std::vector<double> numbers(const json& j, const std::string& at) {
  if (!j.is_array()) throw InputError(at, "not an array");
  std::vector<double> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_number()) throw InputError(at + "[" + std::to_string(i) + "]", "not a number");
    out.push_back(j[i].get<double>());
  }
  return out;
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

namespace {

void read_null(const json& j, const std::string& at, Calibration& c) {
  const std::string nat = at + ".null";
  const json& null = need(j, "null", at);
  c.independent_gates = count(null, "independent_gates", nat);
  const json& families = need(null, "families", nat);
  if (!families.is_array()) throw InputError(nat + ".families", "not an array");
  for (std::size_t i = 0; i < families.size(); ++i) {
    const std::string fat = nat + ".families[" + std::to_string(i) + "]";
    const json& f = families[i];
    const json& d = need(f, "decorrelated", fat);
    c.families.push_back({text(f, "name", fat), text(f, "parameter", fat), calibration_number(f, "size", fat), count(f, "gates", fat),
                          calibration_number(d, "share", fat + ".decorrelated"),
                          calibration_number(d, "elastic_max_difference_of_peak", fat + ".decorrelated")});
  }
  c.null = outcomes_of(need(null, "per_size", nat), nat + ".per_size");
  const json& p = need(null, "p_values", nat);
  c.p_values = count(p, "cells", nat + ".p_values");
  c.p_below_005 = count(p, "below_0.05", nat + ".p_values");
}

void read_scan(const json& j, const std::string& at, Calibration& c) {
  const json& points = need(need(j, "scan", at), "points", at + ".scan");
  if (!points.is_array()) throw InputError(at + ".scan.points", "not an array");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string sat = at + ".scan.points[" + std::to_string(i) + "]";
    c.scan.push_back({text(points[i], "family", sat), calibration_number(points[i], "eps", sat),
                      calibration_number(need(points[i], "decorrelated", sat), "share", sat + ".decorrelated"),
                      count(points[i], "seeds", sat)});
  }
}

void read_spread(const json& j, const std::string& at, Calibration& c) {
  const json& spread = need(need(j, "chaos_vs_heterogeneity", at), "per_scheme", at + ".chaos_vs_heterogeneity");
  for (const auto& [scheme, metrics] : spread.items())
    for (const auto& [metric, x] : metrics.items()) {
      const std::string mat = at + ".chaos_vs_heterogeneity.per_scheme." + scheme + "." + metric;
      c.spread[scheme][metric] = {number_or_nan(x, "field_sd_percent", mat), number_or_nan(x, "chaos_sd_percent", mat),
                                  number_or_nan(x, "golden_rank_z", mat)};
    }
}

void read_power(const json& j, const std::string& at, Calibration& c) {
  const json& changes = need(need(j, "power", at), "changes", at + ".power");
  if (!changes.is_array()) throw InputError(at + ".power.changes", "not an array");
  const std::string blind_key = "blind_at_" + std::to_string(c.seeds) + "_seeds";
  for (std::size_t i = 0; i < changes.size(); ++i) {
    const std::string cat = at + ".power.changes[" + std::to_string(i) + "]";
    c.power.push_back(read_change(changes[i], cat));
    const json& blind = need(changes[i], blind_key.c_str(), cat);
    if (!blind.is_boolean()) throw InputError(cat + "." + blind_key, "not a boolean");
    c.power.back().blind = blind.get<bool>();
  }
}

void read_detectable(const json& j, const std::string& at, Calibration& c) {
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
}

void read_operating_characteristic(const json& j, const std::string& at, Calibration& c) {
  const std::string oat = at + ".operating_characteristic";
  const json& oc = need(j, "operating_characteristic", at);
  c.oc_shift = numbers(need(oc, "shift_over_margin", oat), oat + ".shift_over_margin");
  const json& oc_sizes = need(oc, "per_size", oat);
  if (!oc_sizes.is_object()) throw InputError(oat + ".per_size", "not an object");
  for (const auto& [size, cells] : oc_sizes.items()) {
    std::map<std::string, CalibratedCurve> curves;
    for (const auto& [cell, curves_of_cell] : cells.items()) {
      const json& x = curves_of_cell;  // a lambda may not capture a structured binding under clang 14
      const std::string cl = oat + ".per_size." + size + "." + cell;
      auto curve = [&](const char* key) {
        std::vector<double> v = numbers(need(x, key, cl), cl + "." + key);
        if (v.size() != c.oc_shift.size()) throw InputError(cl + "." + key, "not one value per shift");
        return v;
      };
      curves[cell] = {curve("detected_failing"), curve("shifted_within_margin"), curve("equivalent"), curve("inconclusive")};
    }
    c.oc.emplace_back(size, std::move(curves));
  }
}

void read_reference_spread(const json& j, const std::string& at, Calibration& c) {
  const std::string rat = at + ".reference_spread.per_R";
  const json& per_r = need(need(j, "reference_spread", at), "per_R", at + ".reference_spread");
  if (!per_r.is_array()) throw InputError(rat, "not an array");
  for (std::size_t i = 0; i < per_r.size(); ++i) {
    const std::string iat = rat + "[" + std::to_string(i) + "]";
    c.reference_spread.push_back({count(per_r[i], "reference_runs_per_seed", iat), calibration_number(per_r[i], "p_harmless_passes", iat),
                                  calibration_number(per_r[i], "min_p_detected_failing_at_one_margin", iat)});
  }
}

}  // namespace

Calibration calibration_from_json(const json& j) {
  const std::string at = "gate_calibration";
  Calibration c;
  if (!j.is_object()) throw InputError(at, "not a JSON object");
  const json& schema = need(j, "schema", at);
  if (!schema.is_string() || schema.get<std::string>() != gate_calibration_schema)
    throw InputError(at + ".schema", std::string("expected \"") + gate_calibration_schema + "\"");
  const json& settings = need(j, "settings", at);
  c.alpha = calibration_number(settings, "alpha", at + ".settings");
  c.seeds = count(settings, "seeds", at + ".settings");
  read_null(j, at, c);
  read_scan(j, at, c);
  read_spread(j, at, c);
  read_power(j, at, c);
  read_detectable(j, at, c);
  read_operating_characteristic(j, at, c);
  read_reference_spread(j, at, c);
  if (j.contains("cost") && j["cost"].is_object() && j["cost"].contains("measured_gate_16_seeds")) {
    const json& m = j["cost"]["measured_gate_16_seeds"];
    c.gate_seconds = calibration_number(m, "wall_seconds", at + ".cost.measured_gate_16_seeds");
    c.gate_jobs = m.value("jobs", 0L);
  }
  return c;
}

}  // namespace rocksph
