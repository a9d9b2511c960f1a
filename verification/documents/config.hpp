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
#include "verification/documents/json.hpp"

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

// read_json_file(path, "config") then params_from_json.
RunParams load_config(const std::filesystem::path& path, RunParams base = {});

// Field-by-field equality (doubles compared with ==), for round-trip checks.
bool params_equal(const RunParams& a, const RunParams& b);

}  // namespace rocksph
