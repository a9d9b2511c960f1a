#pragma once
// The report's section "Mesh objectivity" from an objectivity document (rocksph.objectivity/1,
// written by rocksph objectivity; the committed one is reference/objectivity/objectivity.json): the
// verdict table per rule, refinement path, scheme and quantity, the negative control and the
// study's power, and one figure per scheme with a panel per quantity: each rule on each path, the
// seed mean against dx with the seeds' range as bars.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "verification/report/report.hpp"

namespace rocksph {

// Figures are drawn into out_dir. InputError ("objectivity.<field>") when the document lacks what
// the section shows; std::runtime_error when gnuplot fails.
ReportSection objectivity_section(const nlohmann::json& doc, const std::filesystem::path& out_dir);

}  // namespace rocksph
