#pragma once
// What the ensemble's report sections share: how a number, a scheme, a colour and a table cell look,
// and where a metric's statistics live in an ensemble document (rocksph.ensemble/1).
#include <cstddef>
#include <initializer_list>
#include <string>

#include <nlohmann/json.hpp>

namespace rocksph {

// A number not measured (NaN) is "–" in the tables.
std::string fmt(double v, const char* f);
// A JSON number, NaN for anything else (null: not measured).
double num(const nlohmann::json& v);
// The scheme colours of the report (colour-blind safe); shapes beyond four cycle through more.
const char* colour(const nlohmann::json& scheme, std::size_t k);
// "scheme 2 (m = 3)", or "m = 3.5" for a shape that is not one of the paper's.
std::string scheme_name(const nlohmann::json& scheme);
// per_scheme.LABEL.metrics.NAME of an ensemble document.
const nlohmann::json& metric(const nlohmann::json& ensemble, const std::string& label, const char* name);
// "mean ± sd [lo, hi]" with printf format f for each number (scale multiplies them).
std::string stat_cell(const nlohmann::json& m, const char* f, double scale = 1.0);
// A Markdown table's header row and the separator row under it.
std::string table_head(std::initializer_list<const char*> columns);

}  // namespace rocksph
