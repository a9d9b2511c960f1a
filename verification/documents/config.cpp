#include "verification/documents/config.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "solver/parameter_table.hpp"
#include "verification/documents/atomic_file.hpp"

namespace rocksph {

namespace {

// Levenshtein distance, for "did you mean" on unknown keys.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diag = up;
    }
  }
  return row[b.size()];
}

// A name from the file as a message shows it: at most 40 bytes (a 10 MB key or value was echoed
// whole, 10 MB on stderr, issue 24).
std::string shown(const std::string& s) { return s.size() <= 40 ? s : s.substr(0, 40) + "..."; }

[[noreturn]] void unknown_key(const std::string& field, const std::string& key,
                              const std::vector<std::string>& known) {
  std::string msg = "unknown key";
  std::size_t best = std::numeric_limits<std::size_t>::max();
  std::string suggestion;
  for (const auto& k : known) {
    std::size_t d = edit_distance(key, k);
    if (d < best) best = d, suggestion = k;
  }
  if (!suggestion.empty() && best <= std::max<std::size_t>(2, key.size() / 3)) {
    msg += " (did you mean \"" + suggestion + "\"?)";
  } else {
    msg += " (known:";
    for (std::size_t i = 0; i < known.size(); ++i) msg += (i ? ", " : " ") + known[i];
    msg += ")";
  }
  throw InputError(field, msg);
}

// A JSON value of an entry's kind, as the config file holds it.
nlohmann::json to_json(const Parameter& e, const ParamValue& v) {
  switch (e.kind()) {
    case ParamKind::number: return std::get<double>(v);
    case ParamKind::integer: return std::get<int>(v);
    case ParamKind::boolean: return std::get<bool>(v);
    case ParamKind::seed: return std::get<std::uint64_t>(v);
    case ParamKind::choice: return std::string(e.names[static_cast<std::size_t>(std::get<Choice>(v).index)]);
  }
  return nullptr;
}

int integer_of(const nlohmann::json& v, const std::string& field) {
  if (!v.is_number_integer()) throw InputError(field, "must be an integer");
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) throw InputError(field, "integer out of range");
    return static_cast<int>(u);
  }
  const auto s = v.get<std::int64_t>();
  if (s < std::numeric_limits<int>::min() || s > std::numeric_limits<int>::max())
    throw InputError(field, "integer out of range");
  return static_cast<int>(s);
}

// "must be \"frictionless\" or \"bonded\"", then the name given when it is none of them.
Choice choice_of(const Parameter& e, const nlohmann::json& v, const std::string& field) {
  std::string msg = "must be ";
  for (std::size_t i = 0; i < e.names.size(); ++i)
    msg += (i == 0 ? "" : i + 1 == e.names.size() ? " or " : ", ") + ("\"" + std::string(e.names[i]) + "\"");
  if (!v.is_string()) throw InputError(field, msg);
  const auto& s = v.get_ref<const std::string&>();
  for (std::size_t i = 0; i < e.names.size(); ++i)
    if (s == e.names[i]) return Choice{static_cast<int>(i)};
  throw InputError(field, msg + ", not \"" + shown(s) + "\"");
}

// An entry's value from its JSON, or InputError naming the field and the kind it must be.
ParamValue from_json(const Parameter& e, const nlohmann::json& v) {
  const std::string field = e.field();
  switch (e.kind()) {
    case ParamKind::number:
      if (!v.is_number()) throw InputError(field, "must be a number");
      return v.get<double>();
    case ParamKind::integer: return integer_of(v, field);
    case ParamKind::boolean:
      if (!v.is_boolean()) throw InputError(field, "must be true or false");
      return v.get<bool>();
    case ParamKind::seed:
      // A document built in memory holds 2020 as a signed integer; parsed text, as an unsigned one.
      if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
        throw InputError(field, "must be a non-negative integer");
      return v.get<std::uint64_t>();
    case ParamKind::choice: return choice_of(e, v, field);
  }
  throw std::logic_error("from_json: unknown kind");
}

std::vector<std::string> names(std::span<const std::string_view> v) { return {v.begin(), v.end()}; }

// One group's object on top of p: every key of the table in order (type errors), then anything left
// over is unknown.
void read_group(std::string_view group, const nlohmann::json& obj, RunParams& p) {
  if (!obj.is_object()) throw InputError(std::string(group), "must be a JSON object");
  std::vector<std::string> known;
  for (const Parameter& e : parameter_table()) {
    if (e.group != group) continue;
    known.emplace_back(e.key);
    if (const auto it = obj.find(known.back()); it != obj.end()) e.access.set(p, from_json(e, *it));
  }
  for (const auto& [k, v] : obj.items())
    if (std::find(known.begin(), known.end(), k) == known.end()) unknown_key(std::string(group) + "." + shown(k), k, known);
}

}  // namespace

nlohmann::json params_to_json(const RunParams& p) {
  nlohmann::json j;
  for (std::string_view group : parameter_groups()) j[std::string(group)] = nlohmann::json::object();
  for (const Parameter& e : parameter_table()) {
    const ParamValue v = e.value(p);
    if (e.written == Written::unless_default && v == e.default_value()) continue;
    j[std::string(e.group)][std::string(e.key)] = to_json(e, v);
  }
  // A group whose every line holds its default is left out as its lines are (a newer group, "ae").
  for (std::string_view group : parameter_groups())
    if (j[std::string(group)].empty()) j.erase(std::string(group));
  return j;
}

RunParams read_params(const nlohmann::json& j, RunParams p) {
  if (!j.is_object()) throw InputError("config", "must be a JSON object");
  const std::vector<std::string> groups = names(parameter_groups());
  for (const auto& [k, v] : j.items())
    if (std::find(groups.begin(), groups.end(), k) == groups.end()) unknown_key(shown(k), k, groups);
  for (const std::string& group : groups)
    if (auto it = j.find(group); it != j.end()) read_group(group, *it, p);
  return p;
}

RunParams params_from_json(const nlohmann::json& j, RunParams base) {
  RunParams p = read_params(j, std::move(base));
  validate(p);
  return p;
}

RunParams load_config(const std::filesystem::path& path, RunParams base) {
  return params_from_json(read_json_file(path, "config"), base);
}

bool params_equal(const RunParams& a, const RunParams& b) {
  for (const Parameter& e : parameter_table())
    if (!(e.value(a) == e.value(b))) return false;
  return true;
}

}  // namespace rocksph
