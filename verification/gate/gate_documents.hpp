#pragma once
// What the gate writes: a table for the terminal, gate.json (every verdict, interval and p-value),
// gate.md (a summary fit for a pull-request comment) and a JUnit XML file (one test case per scheme
// and metric) that CI systems display.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "verification/gate/gate.hpp"

namespace rocksph {

inline constexpr const char* gate_result_schema = "rocksph.gate_result/2";

struct GateRecord {
  GateLook final_look;
  std::vector<GateLook> looks;        // every look made, the last one included
  std::size_t looks_planned = 1;
  GateSettings settings;
  bool expect_changed = false;
  int exit_status = 0;
  std::string change;                 // the --config file, "" for none
  std::vector<std::string> changed_parameters;  // "material.phi1_deg: 5 -> 6"
  nlohmann::json golden;              // {file, sha256, seeds, blessed_utc, reason}
  std::string margins_file, work_dir;
  double wall_seconds = 0;
  long runs_done = 0, runs_kept = 0;
};

nlohmann::ordered_json gate_json(const GateRecord& r);
std::string gate_markdown(const GateRecord& r);
std::string gate_junit(const GateRecord& r);
std::string gate_table(const GateRecord& r);

// "2 beyond_margin, 1 changed, 25 equivalent": the look's non-zero verdict counts, worst first.
std::string verdict_counts_text(const GateLook& look);

// "+4.06% [+3.51, +4.61]" style text of a cell's effect, in the metric's unit and in %.
std::string effect_text(const GateCell& c);

}  // namespace rocksph
