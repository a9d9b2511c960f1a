#include "verification/documents/result_validation.hpp"

#include <cstdint>
#include <initializer_list>
#include <limits>

#include "solver/errors.hpp"
#include "solver/params.hpp"
#include "verification/documents/config.hpp"
#include "verification/documents/json.hpp"
#include "verification/documents/result_io.hpp"

namespace rocksph {
namespace {

using nlohmann::json;

std::string item(const std::string& field, std::size_t i) { return field + "[" + std::to_string(i) + "]"; }

// json_member, which names "at.key"; a top-level member (at empty) is named by its key alone.
const json& member(const json& obj, const std::string& at, const char* key) {
  if (!at.empty()) return json_member(obj, key, at);
  const auto it = obj.find(key);
  if (it == obj.end()) throw InputError(key, "missing");
  return *it;
}

const json& object_member(const json& obj, const std::string& at, const char* key) {
  const json& v = member(obj, at, key);
  if (!v.is_object()) throw InputError(at.empty() ? key : at + "." + key, "must be an object, not " + json_echo(v));
  return v;
}

void need_number(const json& obj, const std::string& at, const char* key) {
  const json& v = member(obj, at, key);
  if (!v.is_number()) throw InputError(at + "." + key, "must be a number, not " + json_echo(v));
}

// A step: the solver's steps are ints, and the readers convert them (the golden comparison's worst
// points, the ensemble's first AE step); a whole number outside [0, INT_MAX] would make that undefined.
void need_step(const json& v, const std::string& field) {
  const double s = v.is_number() ? v.get<double>() : -1.0;
  if (!(s >= 0 && s <= std::numeric_limits<int>::max()) || s != static_cast<double>(static_cast<long>(s)))
    throw InputError(field, "must be a step number, a whole number in [0, " +
                                std::to_string(std::numeric_limits<int>::max()) + "], not " + json_echo(v));
}

// Columns of numbers, every one `n` entries long (n < 0: the first one sets n); the steps column
// `steps` (when named) holds step numbers, none below the one before it. Returns n.
long need_columns(const json& obj, const std::string& at, std::initializer_list<const char*> keys, long n,
                  const char* steps = nullptr) {
  for (const char* k : keys) {
    const std::string field = at.empty() ? k : at + "." + k;
    const json& v = member(obj, at, k);
    if (!v.is_array()) throw InputError(field, "must be an array, not " + json_echo(v));
    if (n < 0) n = static_cast<long>(v.size());
    if (static_cast<long>(v.size()) != n)
      throw InputError(field, "has " + std::to_string(v.size()) + " entries, expected " + std::to_string(n));
    const bool is_steps = steps && std::string(k) == steps;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_number()) throw InputError(item(field, i), "must be a number, not " + json_echo(v[i]));
      if (!is_steps) continue;
      need_step(v[i], item(field, i));
      if (i > 0 && v[i].get<double>() < v[i - 1].get<double>())
        throw InputError(item(field, i), "steps not ascending (" + json_echo(v[i - 1]) + " then " + json_echo(v[i]) + ")");
    }
  }
  return n;
}

void validate_summary(const json& doc) {
  const json& summary = object_member(doc, "", "summary");
  for (const char* k : {"peak_stress_MPa", "peak_strain", "peak_step", "ae_before_peak", "ae_total", "ae_rate_max",
                        "ae_rate_max_strain", "failed_shear", "failed_tensile", "mode_changes", "capped_events",
                        "capped_particles", "final_strain"})
    need_number(summary, "summary", k);
  // The energy and catalogue fields came later (issue 21): checked where present, so that results and
  // goldens written before them still read.
  for (const char* k : {"ae_energy_J_per_m", "drop_energy_J_per_m", "wall_work_J_per_m", "energy_residual", "ae_clusters"})
    if (summary.contains(k)) need_number(summary, "summary", k);
  // A b-value is null where the events are too few.
  for (const char* k : {"b_value", "b_value_sigma", "b_pre_peak", "b_pre_peak_sigma"})
    if (summary.contains(k) && !summary[k].is_null()) need_number(summary, "summary", k);
  const json& fp = member(summary, "summary", "fingerprint");
  if (!fp.is_string() || fp.get<std::string>().size() != 16 ||
      fp.get<std::string>().find_first_not_of("0123456789abcdef") != std::string::npos)
    throw InputError("summary.fingerprint", "must be 16 lowercase hex digits, not " + json_echo(fp));
}

void validate_events(const json& result, long particles) {
  const json& events = member(result, "", "events");
  if (!events.is_array()) throw InputError("events", "must be an array, not " + json_echo(events));
  for (std::size_t i = 0; i < events.size(); ++i) {
    const std::string at = item("events", i);
    const json& e = events[i];
    const json& p = member(e, at, "particle");
    if (!p.is_number_integer() || p.get<std::int64_t>() < 0 || p.get<std::int64_t>() >= particles)
      throw InputError(at + ".particle", "must be a particle index in [0, " + std::to_string(particles) + "), not " + json_echo(p));
    need_step(member(e, at, "step"), at + ".step");
    need_number(e, at, "strain");
    need_number(e, at, "cohesion_MPa");
    const json& mode = member(e, at, "mode");
    if (mode != "tensile" && mode != "shear") throw InputError(at + ".mode", "must be \"tensile\" or \"shear\", not " + json_echo(mode));
    for (const char* k : {"energy_J_per_m", "x_mm", "y_mm", "stress_MPa"})
      if (e.contains(k)) need_number(e, at, k);
  }
}

// The lattice's particle count, range-checked before the product (an int lattice, as the solver makes
// it; no wrap).
long validate_lattice(const json& result) {
  const json& lattice = object_member(result, "", "lattice");
  need_number(lattice, "lattice", "dx_mm");
  std::uint64_t count = 1;
  for (const char* key : {"nx", "ny"}) {
    const json& v = member(lattice, "lattice", key);
    const bool in_range = v.is_number_unsigned()  ? v.get<std::uint64_t>() >= 1 && v.get<std::uint64_t>() <= kMaxLatticeSide
                          : v.is_number_integer() ? v.get<std::int64_t>() >= 1 &&
                                                        v.get<std::int64_t>() <= static_cast<std::int64_t>(kMaxLatticeSide)
                                                  : false;
    if (!in_range)
      throw InputError("lattice." + std::string(key),
                       "must lie in [1, " + std::to_string(kMaxLatticeSide) + "] (a whole number), not " + json_echo(v));
    count *= v.get<std::uint64_t>();
  }
  if (count > kMaxParticles)
    throw InputError("lattice", "nx * ny = " + std::to_string(count) + " exceeds " + std::to_string(kMaxParticles) + " particles");
  return static_cast<long>(count);
}

}  // namespace

void validate_run_contents(const json& doc) {
  validate_summary(doc);
  const json& parameters = object_member(doc, "", "parameters");
  try {
    params_from_json(parameters);
  } catch (const InputError& e) {
    throw e.refiled("parameters." + e.field);
  }
  object_member(doc, "", "provenance");
  need_columns(object_member(doc, "", "curve"), "curve", {"step", "strain", "stress_MPa"}, -1, "step");
  const json& ae = object_member(doc, "", "ae");
  need_number(ae, "ae", "bin_steps");
  need_columns(ae, "ae", {"step_end", "strain", "events", "cumulative"}, -1, "step_end");
}

void validate_result_json(const json& r) {
  require_schema(r, result_schema);
  validate_run_contents(r);
  const json& perf = object_member(r, "", "performance");
  for (const char* k : {"wall_seconds", "particle_steps_per_second", "threads"}) need_number(perf, "performance", k);
  const long n = validate_lattice(r);
  validate_events(r, n);
  need_columns(r, "", {"cohesion_MPa"}, n);
  need_columns(object_member(r, "", "final_state"), "final_state",
               {"x_mm", "y_mm", "ux_mm", "uy_mm", "state", "fail_step", "sxx_MPa", "syy_MPa", "sxy_MPa"}, n);
}

}  // namespace rocksph
