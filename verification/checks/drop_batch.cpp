#include "verification/checks/drop_batch.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "solver/params.hpp"
#include "solver/failure_rule.hpp"
#include "solver/stress_drop.hpp"
#include "verification/documents/config.hpp"

namespace rocksph {
namespace {

using ordered_json = nlohmann::ordered_json;


double number_field(const nlohmann::json& obj, const char* key, std::optional<double> fallback) {
  const auto it = obj.find(key);
  if (it == obj.end()) {
    if (fallback) return *fallback;
    throw InputError(key, "missing");
  }
  if (!it->is_number()) throw InputError(key, "must be a number (got " + json_echo(*it) + ")");
  return it->get<double>();
}

}  // namespace

std::vector<const Parameter*> drop_parameters() {
  std::vector<const Parameter*> out;
  for (const Parameter& e : parameter_table()) {
    bool read = false;
    for (const FailureRuleInfo& rule : failure_rules())
      for (std::string_view field : rule.reads) read = read || field == e.field();
    if (!read) continue;
    if (e.kind() != ParamKind::number)
      throw std::logic_error("drop_parameters: " + e.field() + " is read by a rule but is not a number");
    out.push_back(&e);
  }
  return out;
}

namespace {

// An onset average only for a rule that reads one: for the others it would be ignored, silently.
// Its components have the stress's bounds (check_stress), named as the onset's.
void check_onset(const Stress2& onset, const RunParams& params) {
  const FailureRuleInfo& info = failure_rule_info(params.material.rule);
  if (!info.onset_length) {
    std::string with;
    for (const FailureRuleInfo& rule : failure_rules())
      if (rule.onset_length) with += (with.empty() ? "" : ", ") + std::string(rule.name);
    throw InputError(kDropOnsetKeys[0], "rule " + std::string(info.name) + " has no nonlocal onset (only " + with + " reads an average)");
  }
  try {
    check_stress(onset);
  } catch (const InputError& e) {
    throw e.refiled("onset_" + e.field);
  }
}

}  // namespace

ordered_json drop_answer(const DropRecord& r) {
  const FailureState state = parse_failure_state(r.state);
  for (const Parameter* e : drop_parameters())
    if (!std::isfinite(std::get<double>(e->value(r.params))))
      throw InputError(std::string(e->short_name()), "must be finite (" + std::string(e->unit.empty() ? "a ratio" : e->unit) + ")");
  const Stress2 stress{r.sx, r.sy, r.txy};
  check_stress(stress);  // a bad stress is named before a bad strength, whatever else is wrong
  if (r.onset) check_onset(*r.onset, r.params);
  const Strength strength = particle_strength(r.params.material, r.c);  // names c, phi0, phi1, k1, k2
  const auto rule = make_failure_rule(r.params);
  const DropResult d = r.onset ? rule->drop_nonlocal(stress, *r.onset, strength, state) : rule->drop(stress, strength, state);
  ordered_json out;
  out["state"] = std::string(to_string(d.state));
  out["event"] = d.event == FailureEvent::none ? ordered_json(nullptr) : ordered_json(std::string(to_string(d.event)));
  out["sx"] = d.stress.sx;
  out["sy"] = d.stress.sy;
  out["txy"] = d.stress.txy;
  out["k"] = d.k;
  out["r0"] = d.r0;
  out["r1"] = d.r1;
  out["capped"] = d.capped;
  return out;
}

DropRecord parse_drop_record(const std::string& line, const DropRecord& defaults) {
  // The shared JSON layer: depth limit, duplicated keys, NUL bytes, 1e400 (field: the key, or none).
  const nlohmann::json obj = parse_json(line, "");
  if (!obj.is_object()) throw std::invalid_argument("expected a JSON object");
  const std::vector<const Parameter*> parameters = drop_parameters();
  std::vector<std::string> known = {"sx", "sy", "txy", "c", "state", "rule", "onset_sx", "onset_sy", "onset_txy"};
  for (const Parameter* e : parameters) known.emplace_back(e->short_name());
  for (const auto& [key, value] : obj.items())
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError(key, "unknown key (expected " + list + ")");
    }
  DropRecord r = defaults;
  r.sx = number_field(obj, "sx", std::nullopt);
  r.sy = number_field(obj, "sy", std::nullopt);
  r.txy = number_field(obj, "txy", std::nullopt);
  r.c = number_field(obj, "c", std::nullopt);
  for (const Parameter* e : parameters) {
    const std::string name(e->short_name());
    e->access.set(r.params, number_field(obj, name.c_str(), std::get<double>(e->value(defaults.params))));
  }
  if (const auto it = obj.find("state"); it != obj.end()) {
    if (!it->is_string()) throw InputError("state", "must be a string (intact, tensile, shear)");
    r.state = it->get<std::string>();
  }
  if (const auto it = obj.find("rule"); it != obj.end()) {
    if (!it->is_string()) throw InputError("rule", "must be a string (" + failure_rule_list() + ")");
    r.params.material.rule = parse_failure_rule(it->get<std::string>());
  }
  int given = 0;
  for (const char* key : kDropOnsetKeys) given += obj.contains(key) ? 1 : 0;
  if (given > 0)  // the three or none: number_field names a missing one
    r.onset = Stress2{number_field(obj, kDropOnsetKeys[0], std::nullopt), number_field(obj, kDropOnsetKeys[1], std::nullopt),
                      number_field(obj, kDropOnsetKeys[2], std::nullopt)};
  return r;
}

ordered_json drop_error_line(const std::string& what, std::optional<std::string> field, long line) {
  ordered_json e;
  e["error"] = what;
  e["field"] = field ? ordered_json(*field) : ordered_json(nullptr);
  e["line"] = line;
  return e;
}

bool drop_blank_line(const std::string& line) { return line.find_first_not_of(" \t\r\n") == std::string::npos; }

ordered_json drop_batch_answer(const std::string& text, const DropRecord& defaults, long line, bool& bad) {
  try {
    return drop_answer(parse_drop_record(text, defaults));
  } catch (const InputError& e) {
    bad = true;
    if (e.field.empty()) return drop_error_line(e.reason, std::nullopt, line);
    return drop_error_line(e.what(), e.field, line);
  } catch (const std::invalid_argument& e) {
    bad = true;
    return drop_error_line(e.what(), std::nullopt, line);
  } catch (const nlohmann::json::exception& e) {
    bad = true;
    return drop_error_line(e.what(), std::nullopt, line);
  }
}

}  // namespace rocksph
