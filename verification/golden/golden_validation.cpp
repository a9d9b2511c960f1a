#include "verification/golden/golden_validation.hpp"

#include <cmath>
#include <limits>
#include <set>

#include "solver/params.hpp"
#include "verification/documents/config.hpp"
#include "verification/documents/format.hpp"

namespace rocksph {
namespace {

using nlohmann::json;

constexpr const char* kResultSchema = "rocksph.result/1";
constexpr const char* kTolerancesSchema = "rocksph.tolerances/1";

}  // namespace

const json* lookup(const json& j, const std::string& path) {
  const json* cur = &j;
  std::size_t pos = 0;
  while (pos <= path.size()) {
    std::size_t dot = path.find('.', pos);
    std::string key = path.substr(pos, dot == std::string::npos ? std::string::npos : dot - pos);
    if (!cur->is_object()) return nullptr;
    auto it = cur->find(key);
    if (it == cur->end()) return nullptr;
    cur = &*it;
    if (dot == std::string::npos) break;
    pos = dot + 1;
  }
  return cur;
}

namespace {

void require_object(const json& j, const std::string& field) {
  const json* v = lookup(j, field);
  if (!v) throw InputError(field, "missing");
  if (!v->is_object()) throw InputError(field, "not an object");
}

void require_number_array(const json& j, const std::string& field) {
  const json* v = lookup(j, field);
  if (!v) throw InputError(field, "missing");
  if (!v->is_array()) throw InputError(field, "not an array");
  for (std::size_t i = 0; i < v->size(); ++i)
    if (!(*v)[i].is_number()) throw InputError(field + "[" + std::to_string(i) + "]", "not a number");
}

void require_same_length(const json& j, const std::string& a, const std::string& b) {
  if (lookup(j, a)->size() != lookup(j, b)->size())
    throw InputError(b, "length " + std::to_string(lookup(j, b)->size()) + " differs from " + a + " (" +
                            std::to_string(lookup(j, a)->size()) + ")");
}

void require_ascending(const json& j, const std::string& field) {
  const json& v = *lookup(j, field);
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i].get<double>() < v[i - 1].get<double>())
      throw InputError(field + "[" + std::to_string(i) + "]", "steps not ascending");
}

// Step numbers are ints in the solver and in the comparison's report (CurvePointDiff::step): one
// outside that range would make the conversion undefined.
void require_steps(const json& j, const std::string& field) {
  const json& v = *lookup(j, field);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double s = v[i].get<double>();
    if (!(s >= 0 && s <= std::numeric_limits<int>::max()))
      throw InputError(field + "[" + std::to_string(i) + "]",
                       "must be a step number in [0, " + std::to_string(std::numeric_limits<int>::max()) + "], not " +
                           json_echo(v[i]));
  }
}

void require_schema(const json& j, const char* schema) {
  if (!j.is_object()) throw InputError("schema", "not a JSON object");
  auto it = j.find("schema");
  if (it == j.end()) throw InputError("schema", std::string("missing (expected \"") + schema + "\")");
  if (!it->is_string() || it->get<std::string>() != schema)
    throw InputError("schema", std::string("expected \"") + schema + "\", got " + json_echo(*it));
}

void validate_series(const json& j) {
  require_object(j, "curve");
  require_number_array(j, "curve.step");
  require_number_array(j, "curve.strain");
  require_number_array(j, "curve.stress_MPa");
  require_same_length(j, "curve.step", "curve.strain");
  require_same_length(j, "curve.step", "curve.stress_MPa");
  require_steps(j, "curve.step");
  require_ascending(j, "curve.step");
  require_object(j, "ae");
  require_number_array(j, "ae.step_end");
  require_number_array(j, "ae.cumulative");
  require_same_length(j, "ae.step_end", "ae.cumulative");
  require_steps(j, "ae.step_end");
  require_ascending(j, "ae.step_end");
}

// What a golden shares with the result it was blessed from, after the schema (and a golden's scheme).
void validate_run_contents(const json& d) {
  require_object(d, "summary");
  require_object(d, "parameters");
  validate_series(d);
}

}  // namespace

void validate_result_json(const json& r) {
  require_schema(r, kResultSchema);
  validate_run_contents(r);
}

void validate_golden_json(const json& g) {
  require_schema(g, golden_schema);
  if (!g.contains("scheme") || !g["scheme"].is_number_integer()) throw InputError("scheme", "missing or not an integer");
  validate_run_contents(g);
}

void validate_tolerances_json(const json& t) {
  require_schema(t, kTolerancesSchema);
  if (!t.contains("rules") || !t["rules"].is_array()) throw InputError("rules", "missing or not an array");
  if (t["rules"].empty()) throw InputError("rules", "empty: a gate without rules would pass anything");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < t["rules"].size(); ++i) {
    const json& r = t["rules"][i];
    std::string at = "rules[" + std::to_string(i) + "]";
    if (!r.is_object()) throw InputError(at, "not an object");
    if (!r.contains("metric") || !r["metric"].is_string() || r["metric"].get<std::string>().empty())
      throw InputError(at + ".metric", "missing or not a string");
    std::string metric = r["metric"].get<std::string>();
    if (!seen.insert(metric).second) throw InputError(at + ".metric", "duplicate rule for " + metric);
    if (!r.contains("kind") || !r["kind"].is_string()) throw InputError(at + ".kind", "missing or not a string");
    std::string kind = r["kind"].get<std::string>();
    if (kind != "exact" && kind != "absolute" && kind != "relative" && kind != "curve")
      throw InputError(at + ".kind", "\"" + kind + "\" is not exact, absolute, relative or curve");
    for (const char* key : {"value", "floor"}) {
      if (!r.contains(key)) {
        if (kind == "exact") continue;
        throw InputError(at + "." + key, "missing");
      }
      if (!r[key].is_number() || !std::isfinite(r[key].get<double>()) || r[key].get<double>() < 0)
        throw InputError(at + "." + key, "not a finite number >= 0");
    }
    if (kind == "curve" && metric.rfind("curve.", 0) != 0 && metric.rfind("ae.", 0) != 0)
      throw InputError(at + ".metric", "a curve rule needs a curve.* or ae.* series, got " + metric);
    if (r.contains("informational") && !r["informational"].is_boolean())
      throw InputError(at + ".informational", "not a boolean");
    if (!r.contains("why") || !r["why"].is_string() || r["why"].get<std::string>().empty())
      throw InputError(at + ".why", "every rule needs its justification");
  }
}

json load_json_file(const std::filesystem::path& path) {
  // The one JSON file loader (verification/documents/json.cpp): size cap, depth limit, duplicated keys.
  return read_json_file(path, path.string().c_str(), path.string() + ": ");
}

json load_checked_json(const std::filesystem::path& path, void (*validate)(const json&)) {
  json j = load_json_file(path);
  try {
    validate(j);
  } catch (const InputError& e) {
    throw e.refiled(path.string() + ": " + e.field);
  }
  return j;
}

}  // namespace rocksph
