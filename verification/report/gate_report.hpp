#pragma once
// The report's section on the statistical gate, from the committed calibration
// (reference/gate_calibration.json, written by rocksph gate-calibrate): how far a single-field
// number can be trusted (the spread from field to field against the spread from chaos alone), the
// gate's measured false-alarm rate and power with their intervals, the minimal detectable effects,
// and an operating-characteristic figure.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "verification/report/report.hpp"

namespace rocksph {

// Throws std::runtime_error when gnuplot fails; InputError("gate_calibration.<field>") when the
// document lacks what the section shows.
ReportSection gate_calibration_section(const nlohmann::json& calibration, const nlohmann::json& margins,
                                       const std::filesystem::path& out_dir);

}  // namespace rocksph
