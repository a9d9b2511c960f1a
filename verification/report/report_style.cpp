#include "verification/report/report_style.hpp"

#include <cmath>

#include "verification/documents/format.hpp"

namespace rocksph {

using nlohmann::json;

std::string fmt(double v, const char* f) { return format_number(v, f, "–"); }

double num(const json& v) { return v.is_number() ? v.get<double>() : std::nan(""); }

// The scheme colours of the report (colour-blind safe); shapes beyond four cycle through more.
const char* colour(const json& scheme, std::size_t k) {
  static const char* by_scheme[5] = {"", "#0072b2", "#e69f00", "#009e73", "#cc0000"};
  static const char* cycle[] = {"#0072b2", "#e69f00", "#009e73", "#cc0000", "#7f3c8d", "#56b4e9", "#8c564b", "#000000"};
  if (scheme.is_number_integer()) {
    const int s = scheme.get<int>();
    if (s >= 1 && s <= 4) return by_scheme[s];
  }
  return cycle[k % 8];
}

std::string scheme_name(const json& s) {
  std::string m = fmt(num(s.at("weibull_m")), "%g");
  return s.at("scheme").is_number_integer() ? "scheme " + std::to_string(s.at("scheme").get<int>()) + " (m = " + m + ")"
                                            : "m = " + m;
}

const json& metric(const json& e, const std::string& label, const char* name) {
  return e.at("per_scheme").at(label).at("metrics").at(name);
}

// "mean ± sd [lo, hi]" with printf format f for each number (scale multiplies them).
std::string stat_cell(const json& m, const char* f, double scale) {
  std::string s = fmt(num(m.at("mean")) * scale, f);
  if (m.at("sd").is_number()) s += " ± " + fmt(num(m.at("sd")) * scale, f);
  if (m.at("ci95").is_array())
    s += " [" + fmt(num(m.at("ci95")[0]) * scale, f) + ", " + fmt(num(m.at("ci95")[1]) * scale, f) + "]";
  return s;
}

// A Markdown table's header row and the separator row under it.
std::string table_head(std::initializer_list<const char*> columns) {
  std::string head = "|", rule = "|";
  for (const char* c : columns) head += std::string(" ") + c + " |", rule += "---|";
  return head + "\n" + rule + "\n";
}

}  // namespace rocksph
