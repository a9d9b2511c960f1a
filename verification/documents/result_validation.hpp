#pragma once
// The one validator of result.json ("rocksph.result/1"), and the part of it a golden shares with the
// result it was blessed from. Every reader of a result goes through it: read_result (the ensemble and
// gate runs, the report, verify), compare and bless (golden/golden_validation.hpp). Two validators
// once checked one document differently, so compare accepted a result that read_result refused
// (issue 24).
#include <string>

#include <nlohmann/json.hpp>

namespace rocksph {

// Each throws InputError(field, reason), the field the dotted JSON path of the first problem
// ("summary.peak_stress_MPa", "curve.step[3]", "final_state.sxx_MPa", "parameters.geometry.dx").

// The run's contents: summary (every metric a number, the fingerprint 16 hex digits), parameters (a
// valid config), provenance, the σ-ε curve and the AE bins (numeric columns of one length each, their
// steps ascending whole numbers an int holds).
void validate_run_contents(const nlohmann::json& doc);

// A whole result.json: its schema, validate_run_contents, then performance, the AE events, the
// lattice, the cohesion map and the final state (one entry per particle of the lattice).
void validate_result_json(const nlohmann::json& result);

}  // namespace rocksph
