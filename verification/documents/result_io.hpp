#pragma once
// The files a run leaves behind (schema "rocksph.result/1"):
//   result.json  parameters (a valid --config file), provenance, summary, performance, the σ_a-ε_a
//                curve and AE bins (columnar arrays), AE events (each with the energy its drop
//                released, J/m), the energy balance, the AE catalogue (clustered events, magnitudes,
//                b-values: verification/documents/ae_catalogue_json.hpp), the cohesion map, the
//                lattice and the final state (positions, displacements, stresses, failure state and
//                step per particle);
//   curve.csv    step,strain,stress_MPa
//   ae.csv       step_end,strain,events,cumulative,energy_J_per_m
// Units as the key names say (MPa, mm); strains dimensionless. "performance" is the only part that
// differs between two runs of the same parameters.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "solver/particles.hpp"
#include "solver/run.hpp"
#include "verification/documents/output_set.hpp"

namespace rocksph {

inline constexpr const char* result_schema = "rocksph.result/1";

nlohmann::json result_to_json(const RunResult& r, const nlohmann::json& provenance);

// The text written to result.json: small blocks indented, each long array on one line.
std::string result_json_text(const nlohmann::json& result);

std::string curve_csv(const RunResult& r);
std::string ae_csv(const RunResult& r);

// The names of the files a run leaves (vtk/ aside): the members of its OutputSet.
std::vector<std::string> result_files();

// Writes curve.csv, ae.csv and result.json into the set's staging folder (commit() is the caller's).
void stage_result(const OutputSet& set, const RunResult& r, const nlohmann::json& provenance);

// Replaces DIR's curve.csv, ae.csv and result.json as one set (verification/documents/output_set.hpp).
void write_result(const std::filesystem::path& dir, const RunResult& r, const nlohmann::json& provenance);

// Reads and checks a result.json: schema, every required key, consistent array lengths and a
// parameters block that is a valid config. Throws InputError("result", ...) naming the problem.
nlohmann::json read_result(const std::filesystem::path& path);
// The same checks on the text of a result.json read from `path` (named in the messages).
nlohmann::json parse_result(std::string_view text, const std::filesystem::path& path);

// Legacy ASCII VTK POLYDATA (ParaView-readable): points (x, y, 0) in mm, one vertex per particle,
// point data displacement (mm), sxx, syy, sxy, cohesion (MPa), state (0 intact, 1 tensile, 2 shear),
// fail_step (-1: none).
std::string vtk_snapshot(const Particles& p, int step);

}  // namespace rocksph
