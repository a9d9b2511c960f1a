#pragma once
// What the gate's calibration runs, fixed before any of it is run (issue 23; the statistics are in
// verification/gate/gate_calibration.hpp):
//   - harmless families: a parameter moved by a relative eps just above the size that bifurcates the
//     failure histories, so that each realisation is a fresh draw of the chaos on the same cohesion
//     field while the physics moves by parts in 1e5 (the elastic layer checks that). None of them is
//     Young's modulus, whose two realisations set the margins in reference/gate.json: the null gates
//     are held out from the margins;
//   - independent null gates: per family, gates of fresh realisations on every seed, each judged
//     against the golden as `rocksph gate` judges a change;
//   - a dose ladder of real changes, each in independent realisations (the change plus a harmless
//     eps of Young's modulus, drawn per realisation), so that power is counted over realisations;
//   - a bifurcation scan: each family at 1/100 and 1/10 of its size on the first seeds, which shows
//     where its histories begin to decorrelate (the size itself is measured by the null gates).
// Each draw comes from its own seeded generator, so adding gates or realisations later keeps every
// run already made.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/parameter_table.hpp"
#include "solver/params.hpp"

namespace rocksph {

struct HarmlessFamily {
  std::string name;                    // "density": the folder names' part
  const Parameter* parameter = nullptr;
  double size = 0;                     // |eps| lies in [size, 2 size]
};
// density 2e-5, Poisson's ratio 4e-5, the viscosity's alpha 2e-4, the platen speed 2e-5.
std::vector<HarmlessFamily> harmless_families();

// n perturbations eps_k = sign_k * size * (1 + u_k) from GSL's mt19937 seeded with `seed` (per k: u,
// then a uniform draw for the sign).
std::vector<double> family_perturbations(double size, std::size_t n, std::uint64_t seed);
// The generator seed of family f's gates and of change c's realisations.
std::uint64_t family_seed(std::uint64_t perturbation_seed, std::size_t f);
std::uint64_t ladder_seed(std::uint64_t perturbation_seed, std::size_t c);

// `reference` with the family's parameter times (1 + eps).
RunParams perturbed(const RunParams& reference, const Parameter& parameter, double eps);

// A real change: the parameter it sets (a number of the parameter table), its value, and the
// reference value (the table's default, the parameters the golden is blessed with).
struct CalibrationChange {
  std::string name;
  const Parameter* parameter = nullptr;
  double value = 0, reference = 0;
  double relative_change() const { return (value - reference) / reference; }
};
// The dose ladder: phi1 5.25, 5.5 and 6 deg (default 5); k2 0.55 and 0.7 (default 0.5); the Weibull
// scale x0 +0.5, +1 and +2 % (default 33 MPa).
std::vector<CalibrationChange> dose_ladder();
// The --config document of a change: {"group": {"key": value}}.
nlohmann::json change_config(const CalibrationChange& c);

// The harmless layer under every realisation of a real change: Young's modulus times (1 + eps),
// |eps| in [5e-6, 1e-5] (the family the margins were set with; what a realisation needs is only a
// fresh draw of the chaos).
inline constexpr double ladder_youngs_size = 5e-6;
// The fractions of its size at which the scan runs each family.
inline constexpr double scan_fractions[] = {0.01, 0.1};

}  // namespace rocksph
