#include "verification/golden/golden_validation.hpp"

#include <cmath>
#include <set>

#include "verification/documents/config.hpp"
#include "verification/documents/format.hpp"
#include "verification/documents/json.hpp"

namespace rocksph {
namespace {

using nlohmann::json;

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

void validate_golden_json(const json& g) {
  require_schema(g, golden_schema);
  if (!g.contains("scheme") || !g["scheme"].is_number_integer()) throw InputError("scheme", "missing or not an integer");
  validate_run_contents(g);  // what a golden shares with its result: checked by result.json's validator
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
