#pragma once
// One result.json as the report reads it: typed access to its fields, each failure an InputError
// naming the result and the field.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/params.hpp"
#include "verification/documents/format.hpp"
#include "verification/golden/golden.hpp"
#include "verification/report/report.hpp"

namespace rocksph {

// One run of the report: its scheme, shape m, result and where it came from.
struct ReportRun {
  int scheme = 0;
  double m = 0;
  const nlohmann::json* j = nullptr;
  std::filesystem::path file;
  std::string who;  // "scheme 2 result" for error messages

  // The number, the array of numbers, the array of exactly n numbers at a dotted path.
  double number(const std::string& path) const;
  std::vector<double> array(const std::string& path) const;
  std::vector<double> sized(const std::string& path, std::size_t n) const;
  int nx() const { return static_cast<int>(number("lattice.nx")); }
  int ny() const { return static_cast<int>(number("lattice.ny")); }
  double dx() const { return number("lattice.dx_mm"); }
  std::size_t n() const { return static_cast<std::size_t>(nx()) * static_cast<std::size_t>(ny()); }
  std::string label() const { return "scheme " + std::to_string(scheme) + ", m = " + format_number(m, "%g"); }
};

// The given results with their schemes (inferred from weibull_m where not given), sorted by scheme;
// refuses a result of none of the paper's schemes and a second result for one scheme.
std::vector<ReportRun> collect_runs(const ReportInputs& in);

}  // namespace rocksph
