#pragma once
// The report's section on solution verification, from a convergence study document
// (rocksph.convergence/1, written by rocksph converge; the committed one is
// reference/convergence/convergence.json): the elastic quantities against the continuum and the
// limit of the discretisation, the failure quantities per scheme with their seed spread, Richardson
// extrapolation and GCI, how far the paper's dx = 1 mm is from the converged value, and a figure
// with a panel per quantity for each.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "verification/report/report.hpp"

namespace rocksph {

// Figures are drawn into out_dir. Throws std::runtime_error when gnuplot fails; InputError
// ("convergence.<field>") when the document lacks what the section shows.
ReportSection convergence_section(const nlohmann::json& study, const std::filesystem::path& out_dir);

}  // namespace rocksph
