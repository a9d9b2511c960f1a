#include "verification/report/check_report.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <sstream>

#include "verification/documents/format.hpp"

namespace rocksph {

std::string format_check_table(const std::vector<Check>& checks) {
  constexpr std::size_t ncol = 6;
  using Row = std::array<std::string, ncol>;
  std::vector<Row> rows;
  rows.push_back({"check", "expected", "measured", "tolerance", "unit", "verdict"});
  std::size_t failed = 0;
  for (const Check& c : checks) {
    rows.push_back({c.name, printf_text("%.10g", c.expected), printf_text("%.10g", c.measured), printf_text("%.10g", c.tolerance), c.unit,
                    c.pass ? "PASS" : "FAIL"});
    failed += c.pass ? 0 : 1;
  }
  std::array<std::size_t, ncol> width{};
  for (const Row& r : rows)
    for (std::size_t i = 0; i < ncol; ++i) width[i] = std::max(width[i], r[i].size());
  std::ostringstream out;
  for (const Row& r : rows) {
    for (std::size_t i = 0; i < ncol; ++i) {
      out << r[i];
      if (i + 1 < ncol) out << std::string(width[i] - r[i].size() + 2, ' ');
    }
    out << '\n';
  }
  out << checks.size() << " checks, " << failed << " failed\n";
  return out.str();
}

nlohmann::json checks_to_json(const std::vector<Check>& checks) {
  nlohmann::json list = nlohmann::json::array();
  for (const Check& c : checks) {
    list.push_back({{"name", c.name},
                    {"expected", c.expected},
                    {"measured", c.measured},
                    {"tolerance", c.tolerance},
                    {"unit", c.unit},
                    {"pass", c.pass},
                    {"note", c.note}});
  }
  return nlohmann::json{{"checks", std::move(list)}};
}

bool all_pass(const std::vector<Check>& checks) {
  return std::all_of(checks.begin(), checks.end(), [](const Check& c) { return c.pass; });
}

}  // namespace rocksph
