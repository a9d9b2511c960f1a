#pragma once
// RunParams <-> JSON (the --config file and the "parameters" block of result.json).
// Keys are the struct field names of solver/params.hpp, grouped by struct, SI units:
//   {"geometry":{...}, "material":{...}, "heterogeneity":{...},
//    "loading":{"platen_velocity":0.2, "platen":"frictionless"|"bonded"}, "numerics":{...}}
#include <filesystem>
#include <nlohmann/json.hpp>

#include "solver/params.hpp"

namespace rocksph {

// Every field, doubles at full (round-trip) precision, seed as an unsigned integer.
nlohmann::json params_to_json(const RunParams& p);

// Applies a (possibly partial) object on top of `base`, then validate()s the result.
// Throws InputError naming the dotted key: unknown keys ("material.phii0: unknown key"),
// wrong types ("numerics.steps: must be an integer"), out-of-range values (from validate()).
RunParams params_from_json(const nlohmann::json& j, RunParams base = {});

// Parses a JSON file. InputError(field, "cannot read PATH") when missing,
// InputError(field, "malformed JSON at byte N: ...") when it does not parse.
nlohmann::json read_json_file(const std::filesystem::path& path, const char* field = "config");

// read_json_file(path, "config") then params_from_json.
RunParams load_config(const std::filesystem::path& path, RunParams base = {});

// Field-by-field equality (doubles compared with ==), for round-trip checks.
bool params_equal(const RunParams& a, const RunParams& b);

}  // namespace rocksph
