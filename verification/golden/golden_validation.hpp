#pragma once
// The structural checks of the golden comparison's three inputs: a run's result.json
// ("rocksph.result/1"), a golden ("rocksph.golden/1") and the tolerance rules
// ("rocksph.tolerances/1"); and the JSON file loader that names the file in its errors.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "verification/documents/result_validation.hpp"  // validate_result_json, the result's one validator

namespace rocksph {

inline constexpr const char* golden_schema = "rocksph.golden/1";

// Structural checks; each throws InputError naming the offending field (e.g. "schema",
// "summary.peak_stress_MPa", "rules[3].kind"). A golden's summary, parameters and series are checked
// by validate_run_contents, the part of result.json's validator they share.
void validate_golden_json(const nlohmann::json& golden);
void validate_tolerances_json(const nlohmann::json& tolerances);

// The value at the dotted path `a.b.c` in `j`, or nullptr.
const nlohmann::json* lookup(const nlohmann::json& j, const std::string& path);

// Reads and parses a JSON file; throws InputError(path, "cannot read" / "malformed JSON: ...").
nlohmann::json load_json_file(const std::filesystem::path& path);

// load_json_file, then validate: a structural error is re-filed under "PATH: field" with its reason.
nlohmann::json load_checked_json(const std::filesystem::path& path, void (*validate)(const nlohmann::json&));

}  // namespace rocksph
