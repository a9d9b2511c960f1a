#pragma once
// The one table of per-run metrics: what the ensemble summarises per scheme, what the golden ensemble
// keeps per seed, what the gate's margins name and what the report shows. Every user loops over the
// table or looks a metric up by name; none knows a position. Adding a metric is one entry here (and a
// bless of the golden ensemble, whose runs then lack it: the gate refuses a margin on it until then).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "verification/checks/trends.hpp"

namespace rocksph {

// What a metric's value is computed from: one result.json document and what is derived from it once.
struct RunView {
  const nlohmann::json& result;
  double particles;  // the particles of the lattice (the cohesion field's size)
  ShearBand band;    // the main shear band of the final state (verification/checks/trends.hpp)
  // A number of result.json's summary, by key.
  double summary(const char* key) const;
};
RunView run_view(const nlohmann::json& result);

struct Metric {
  const char* name;     // the key in every document (ensemble.json, golden ensemble, gate.json)
  const char* meaning;  // one line for the reader
  const char* unit;     // as the report prints it after a number ("" for a count or a ratio)
  const char* format;   // printf pattern of a number shown in that unit
  double display_scale; // value x display_scale is shown in `unit` (1e3 for a strain in 1e-3)
  double (*value)(const RunView&);
};

// The table, in the order the documents list the metrics.
const std::vector<Metric>& metric_table();

// The position of `name` in metric_table(); std::logic_error for a name that is not there (a name
// written in the code, so a coding error; names read from a file go through find_metric).
std::size_t metric_index(std::string_view name);
// nullptr when the table has no metric of that name.
const Metric* find_metric(std::string_view name);
// "peak_stress_MPa, peak_strain, ...": for an error line that lists the known names.
std::string metric_names();

// Every metric of the table for one result.json document, in table order.
std::vector<double> metric_values(const nlohmann::json& result);

// For tests only: appends a metric to the table for the guard's lifetime, as a new table entry would.
class ExtraMetricForTesting {
 public:
  explicit ExtraMetricForTesting(const Metric& m);
  ~ExtraMetricForTesting();
  ExtraMetricForTesting(const ExtraMetricForTesting&) = delete;
  ExtraMetricForTesting& operator=(const ExtraMetricForTesting&) = delete;
};

}  // namespace rocksph
