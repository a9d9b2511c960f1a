#pragma once
// Calibration of the statistical gate: its error rates measured, not assumed nominal.
//
// The pool: per scheme and seed, the golden run and K harmless realisations (Young's modulus times
// 1 + eps_k, |eps_k| in [5e-6, 1e-5], seeded: physically nothing, the elastic response moves by
// parts in 1e5, yet the failure history past its threshold decorrelates), and runs of real changes.
// Harmless realisations of one field are exchangeable, so a null trial draws n seeds and, per seed,
// an ordered pair of distinct realisations as (reference, candidate); a power trial draws n seeds,
// a realisation as the reference and the change's run as the candidate. Every trial goes through
// judge_gate, the function the gate itself uses. The trials share runs (a finite pool resampled),
// so their binomial intervals describe the resampling, and the pool's size is stated beside them.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/parameter_table.hpp"
#include "verification/gate/gate.hpp"
#include "verification/ensemble/golden_ensemble.hpp"

namespace rocksph {

inline constexpr const char* gate_calibration_schema = "rocksph.gate_calibration/1";

// The K harmless perturbations: eps_k = sign * (5e-6 + 5e-6 u) from GSL's mt19937 seeded with
// `seed` (u, then a uniform draw for the sign, per k); youngs_k = youngs * (1 + eps_k).
std::vector<double> harmless_perturbations(std::size_t k, std::uint64_t seed);

// A real change of the study: a name, the parameter it sets (a number of the parameter table), its
// value, and the reference value: the table's default, the parameters the golden is blessed with.
struct CalibrationChange {
  std::string name;
  const Parameter* parameter = nullptr;
  double value = 0, reference = 0;
  std::size_t seeds = 16;  // runs on the golden's first seeds
  double relative_change() const { return (value - reference) / reference; }
};
// phi1 6 and 5.5 deg, k2 0.6 and 0.55, x0 33.3 MPa (against the defaults 5 deg, 0.5, 33 MPa); phi1 = 6 deg
// (the change the gate must catch) on 16 seeds, the others on 8.
std::vector<CalibrationChange> default_changes();
// The --config document of a change: {"group": {"key": value}}.
nlohmann::json change_config(const CalibrationChange& c);

// Per scheme, per seed of the golden: the golden's run first, then the harmless realisations (the
// pool may perturb only the first seeds: null trials draw from the seeds with two or more).
struct CalibrationPool {
  const GoldenEnsemble* golden = nullptr;
  std::vector<std::vector<std::vector<EnsembleMember>>> realisations;  // [scheme][seed][realisation]
  std::vector<std::vector<std::vector<EnsembleMember>>> changes;       // [change][scheme][seed] (first seeds)
  std::vector<CalibrationChange> change_list;
};

struct CalibrationSettings {
  std::vector<std::size_t> sizes{8, 16};  // seeds per gate
  std::size_t trials = 400;
  std::uint64_t trial_seed = 20201215;
  std::size_t sequential_batch = 8;       // the sequential gate: looks of 8, up to the largest size
};

// The golden seeds (indices) with at least one harmless realisation besides the golden run in every
// scheme: the seeds a null trial can draw.
std::vector<std::size_t> perturbed_seeds(const CalibrationPool& pool);

// The whole calibration document: chaos against heterogeneity, null trials (fixed sizes and the
// sequential gate), power per change and size, the minimal detectable effects, the OC data.
nlohmann::ordered_json calibrate_gate(const CalibrationPool& pool, const GateSettings& settings,
                                      const CalibrationSettings& cs);

}  // namespace rocksph
