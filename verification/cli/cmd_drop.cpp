// rocksph drop: apply the stress-drop map (SPEC.md §5) to one stress, or to a stream of them.
//
// Units: stresses and c in MPa, tension-positive; angles in degrees (the map is homogeneous in stress
// and cohesion, so MPa in gives MPa out). Output: one JSON object
//   {"state", "event" (null | "tensile" | "shear" | "mode_change"), "sx", "sy", "txy", "k", "r0", "r1",
//    "capped"}
// whose numbers round-trip to the same doubles.
//
// --batch reads JSON Lines from stdin, one object per line with keys sx, sy, txy, c (required) and
// state, phi0, phi1, k1, k2 (optional; the command-line values are their defaults). It writes one
// output line per input line, in order, flushed as it goes (nothing accumulates). A bad line gets
// {"error": "FIELD: why", "field": FIELD or null, "line": N}; the other lines are still answered and
// the exit status is 1. Line numbers count every physical line of stdin. Blank (whitespace-only)
// lines are skipped without output: they are not records. Unknown keys are errors, so that a typo
// (e.g. "phi_0") cannot silently fall back to a default.
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "solver/params.hpp"
#include "solver/stress_drop.hpp"
#include "verification/cli/command.hpp"

namespace {

using rocksph::InputError;
using ordered_json = nlohmann::ordered_json;

constexpr double deg = std::numbers::pi / 180.0;

// One input record, in the units of the command line.
struct Record {
  double sx = 0, sy = 0, txy = 0, c = 0;
  std::string state = "intact";
  double phi0 = 30.0, phi1 = 5.0;  // degrees
  double k1 = 1.0 / 1.8, k2 = 0.5;
};

struct Opts {
  Record defaults;  // sx, sy, txy, c are set from the options in single mode only
  CLI::Option* stress_opts[4] = {};
  bool batch = false;
};

// Validates (via parse_failure_state and stress_drop: InputError names the field) and applies the map.
ordered_json apply(const Record& r) {
  const rocksph::FailureState state = rocksph::parse_failure_state(r.state);
  for (auto [value, field] : {std::pair{r.phi0, "phi0"}, {r.phi1, "phi1"}})
    if (!std::isfinite(value)) throw InputError(field, "must be a finite angle in degrees");
  const rocksph::Strength m{r.c, r.phi0 * deg, r.phi1 * deg, r.k1, r.k2};
  const rocksph::DropResult d = rocksph::stress_drop({r.sx, r.sy, r.txy}, m, state);
  ordered_json out;
  out["state"] = std::string(rocksph::to_string(d.state));
  out["event"] = d.event == rocksph::FailureEvent::none ? ordered_json(nullptr)
                                                        : ordered_json(std::string(rocksph::to_string(d.event)));
  out["sx"] = d.stress.sx;
  out["sy"] = d.stress.sy;
  out["txy"] = d.stress.txy;
  out["k"] = d.k;
  out["r0"] = d.r0;
  out["r1"] = d.r1;
  out["capped"] = d.capped;
  return out;
}

double number_field(const nlohmann::json& obj, const char* key, std::optional<double> fallback) {
  const auto it = obj.find(key);
  if (it == obj.end()) {
    if (fallback) return *fallback;
    throw InputError(key, "missing");
  }
  if (!it->is_number()) throw InputError(key, "must be a number (got " + it->dump() + ")");
  return it->get<double>();
}

Record parse_record(const std::string& line, const Record& defaults) {
  nlohmann::json obj;
  try {
    obj = nlohmann::json::parse(line);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument(std::string("malformed JSON: ") + e.what());
  }
  if (!obj.is_object()) throw std::invalid_argument("expected a JSON object");
  for (const auto& [key, value] : obj.items()) {
    static const char* known[] = {"sx", "sy", "txy", "c", "state", "phi0", "phi1", "k1", "k2"};
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) throw InputError(key, "unknown key (expected sx, sy, txy, c, state, phi0, phi1, k1, k2)");
  }
  Record r = defaults;
  r.sx = number_field(obj, "sx", std::nullopt);
  r.sy = number_field(obj, "sy", std::nullopt);
  r.txy = number_field(obj, "txy", std::nullopt);
  r.c = number_field(obj, "c", std::nullopt);
  r.phi0 = number_field(obj, "phi0", defaults.phi0);
  r.phi1 = number_field(obj, "phi1", defaults.phi1);
  r.k1 = number_field(obj, "k1", defaults.k1);
  r.k2 = number_field(obj, "k2", defaults.k2);
  if (const auto it = obj.find("state"); it != obj.end()) {
    if (!it->is_string()) throw InputError("state", "must be a string (intact, tensile, shear)");
    r.state = it->get<std::string>();
  }
  return r;
}

ordered_json error_line(const std::string& what, std::optional<std::string> field, long line) {
  ordered_json e;
  e["error"] = what;
  e["field"] = field ? ordered_json(*field) : ordered_json(nullptr);
  e["line"] = line;
  return e;
}

bool blank(const std::string& line) { return line.find_first_not_of(" \t\r\n") == std::string::npos; }

int run_batch(const Record& defaults) {
  bool any_bad = false;
  long number = 0;
  std::string line;
  while (std::getline(std::cin, line)) {
    ++number;
    if (blank(line)) continue;
    ordered_json out;
    try {
      out = apply(parse_record(line, defaults));
    } catch (const InputError& e) {
      out = error_line(e.what(), e.field, number);
      any_bad = true;
    } catch (const std::invalid_argument& e) {
      out = error_line(e.what(), std::nullopt, number);
      any_bad = true;
    }
    std::cout << out.dump() << '\n' << std::flush;  // streaming: a consumer sees each answer at once
  }
  return any_bad ? 1 : 0;
}

int run_single(const Opts& o) {
  static const char* names[] = {"sx", "sy", "txy", "c"};
  for (int i = 0; i < 4; ++i)
    if (o.stress_opts[i]->count() == 0) throw InputError(names[i], "required (or use --batch)");
  std::cout << apply(o.defaults).dump() << '\n';
  return 0;
}

const bool registered = rocksph::cli::register_command(
    "drop", "Apply the stress-drop map to one stress (MPa, tension-positive) or a JSON Lines stream",
    [](CLI::App& sub) {
      auto o = std::make_shared<Opts>();
      Record& d = o->defaults;
      o->stress_opts[0] = sub.add_option("--sx", d.sx, "sigma_x, MPa, tension-positive");
      o->stress_opts[1] = sub.add_option("--sy", d.sy, "sigma_y, MPa, tension-positive");
      o->stress_opts[2] = sub.add_option("--txy", d.txy, "tau_xy, MPa");
      o->stress_opts[3] = sub.add_option("--c", d.c, "cohesion, MPa (> 0)");
      sub.add_option("--state", d.state, "failure state before the map: intact, tensile or shear")
          ->capture_default_str();
      sub.add_option("--phi0", d.phi0, "initial friction angle, degrees")->capture_default_str();
      sub.add_option("--phi1", d.phi1, "residual friction angle, degrees")->capture_default_str();
      sub.add_option("--k1", d.k1, "actual/theoretical tensile strength Rt0/Rt (default 1/1.8)");
      sub.add_option("--k2", d.k2, "residual/actual tensile strength Rt1/Rt0")->capture_default_str();
      CLI::Option* batch = sub.add_flag("--batch", o->batch,
                                        "Read JSON Lines from stdin (keys sx, sy, txy, c; optional state, "
                                        "phi0, phi1, k1, k2 default to the options); one line out per line in");
      for (CLI::Option* s : o->stress_opts) batch->excludes(s);
      return std::function<int()>([o] { return o->batch ? run_batch(o->defaults) : run_single(*o); });
    });

}  // namespace
