#pragma once
// RunParams <-> JSON (the --config file and the "parameters" block of result.json).
// Keys are the struct field names of solver/params.hpp, grouped by struct, SI units:
//   {"geometry":{...}, "material":{...}, "heterogeneity":{...},
//    "loading":{"platen_velocity":0.2, "platen":"frictionless"|"bonded"}, "numerics":{...}}
#include <filesystem>
#include <string>
#include <string_view>
#include <nlohmann/json.hpp>

#include "solver/params.hpp"

namespace rocksph {

// Every field, doubles at full (round-trip) precision, seed as an unsigned integer.
nlohmann::json params_to_json(const RunParams& p);

// Applies a (possibly partial) object on top of `base`. Throws InputError naming the dotted key:
// unknown keys ("material.phii0: unknown key"), wrong types ("numerics.steps: must be an integer").
// Values are not validated: the caller validates the parameters it will run, once, after its own
// changes (a config file with command-line options over it: verification/cli/run_options.cpp).
RunParams read_params(const nlohmann::json& j, RunParams base = {});
// read_params, then validate(): a document that must hold a whole, valid parameter set (a result's
// parameters, a golden's base, a --base or --config file used as it is). Out-of-range values throw
// InputError naming the field (from validate()).
RunParams params_from_json(const nlohmann::json& j, RunParams base = {});

// The limits of every JSON text rocksph reads (files and --batch lines): deeper nesting would make
// the recursive parts of nlohmann::json (dump, ==) overflow the stack, so it is refused when parsed.
constexpr int kMaxJsonDepth = 64;

// Parses JSON text under the limits above. InputError(field, "...") when it does not parse, is nested
// deeper than kMaxJsonDepth, holds a key twice in one object, or holds a NUL byte (nlohmann would stop
// reading at it); `origin` (e.g. "in PATH") is appended to the message when not empty. The error's
// field is `field`, or, when the problem lies under a key, `field_prefix` + the dotted key path
// (e.g. "numerics.steps": a duplicated key or a value nested too deep).
nlohmann::json parse_json(std::string_view text, const std::string& field, const std::string& origin = "",
                          const std::string& field_prefix = "");

// A JSON value for an error message: compact, invalid UTF-8 replaced, at most `max` bytes (longer
// values are cut and end in "...").
std::string json_echo(const nlohmann::json& v, std::size_t max = 80);

// Parses a JSON file (read_file, then parse_json). InputError(field, "cannot read PATH") when
// missing, unreadable or too large, InputError(field, "malformed JSON at byte N: ...") when it does not
// parse; duplicated keys and nesting deeper than kMaxJsonDepth are refused naming the key.
nlohmann::json read_json_file(const std::filesystem::path& path, const char* field = "config",
                              const std::string& field_prefix = "");

// read_json_file(path, "config") then params_from_json.
RunParams load_config(const std::filesystem::path& path, RunParams base = {});

// Field-by-field equality (doubles compared with ==), for round-trip checks.
bool params_equal(const RunParams& a, const RunParams& b);

}  // namespace rocksph
