#pragma once
// Presenting verification checks: a table for a person, JSON for a machine. Shared by every command
// that runs checks (verify, and later ones).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "verification/checks/check.hpp"

namespace rocksph {

// Columns check, expected, measured, tolerance, unit, verdict (PASS/FAIL), aligned, one row per
// check, then a summary line "N checks, M failed". Numbers with 10 significant digits.
std::string format_check_table(const std::vector<Check>& checks);

// {"checks": [{"name", "expected", "measured", "tolerance", "unit", "pass", "note"}, ...]} in the
// order given. Numbers round-trip (17 significant digits); a non-finite measured value is null.
nlohmann::json checks_to_json(const std::vector<Check>& checks);

// True when every check passes (an empty list passes).
bool all_pass(const std::vector<Check>& checks);

}  // namespace rocksph
