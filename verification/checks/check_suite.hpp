#pragma once
// What `rocksph verify` runs, as one call: the command (verification/cli/cmd_verify.cpp) reads the
// options and the result files and prints the table.
#include <vector>

#include <nlohmann/json.hpp>

#include "verification/checks/check.hpp"

namespace rocksph {

// The analytic checks; then, with no `results`, the elastic checks (SPH runs on `threads`) unless
// `analytic_only`; with `results` (result.json documents, one per scheme), each run's sanity checks
// (labelled by its Weibull shape, "m3") and the paper's trends over them.
std::vector<Check> verification_suite(const std::vector<nlohmann::json>& results, bool analytic_only, int threads);

}  // namespace rocksph
