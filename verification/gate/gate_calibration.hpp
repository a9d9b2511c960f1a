#pragma once
// Calibration of the statistical gate: its error rates measured over independent realisations, not
// assumed nominal and not resampled from one pool (issue 23; what is run is in
// verification/gate/calibration_design.hpp).
//   - null: each null gate is a fresh harmless realisation on every seed, judged against the golden
//     by judge_gate, the function the gate itself uses, at 16 seeds, on each half of its seeds (two
//     8-seed gates) and sequentially (looks of 8). A "changed" is a false alarm. The rates are counted
//     over the gates, with exact (Clopper-Pearson) intervals and the number of gates beside them. All
//     gates share the golden, so the rates are those of this golden (the gate as it is used);
//   - power: each realisation of a real change judged the same way; its outcome rates are counted
//     over its realisations, and per cell the change's effect and paired SD against the null's;
//   - the margins are not set here: they are frozen in reference/gate.json (its sha256 is recorded)
//     and were set from Young's modulus realisations that no null gate uses.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "verification/ensemble/golden_ensemble.hpp"
#include "verification/gate/calibration_design.hpp"
#include "verification/gate/gate.hpp"

namespace rocksph {

inline constexpr const char* gate_calibration_schema = "rocksph.gate_calibration/2";

// One candidate realisation on the golden's first seeds, in every scheme.
struct Realisation {
  std::string name;        // its folder under the pool
  std::size_t index = 0;   // into the pool's families (null gates, scan) or changes (ladder)
  double eps = 0;          // the family's relative change; the ladder's harmless eps of E
  std::vector<std::vector<EnsembleMember>> runs;  // [scheme][seed]
};

struct CalibrationPool {
  const GoldenEnsemble* golden = nullptr;
  std::vector<HarmlessFamily> families;
  std::vector<CalibrationChange> changes;
  std::vector<Realisation> nulls, scan, ladder;  // complete parts only
};

struct CalibrationSettings {
  std::size_t seeds = 16;  // the gate calibrated; its halves are the 8-seed gates
  std::size_t batch = 8;   // the sequential gate's looks
};

// The whole calibration document: the pool and its decorrelation per family, the chaos against the
// field's heterogeneity, the null gates' outcome rates, the ladder's, the minimal detectable effects.
// std::invalid_argument when the pool holds no null gate.
nlohmann::ordered_json calibrate_gate(const CalibrationPool& pool, const GateSettings& settings,
                                      const CalibrationSettings& cs);

}  // namespace rocksph
