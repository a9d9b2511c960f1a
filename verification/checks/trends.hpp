#pragma once
// The paper's results (SPEC.md §9) checked on the results of its four schemes, and the physical
// sanity of each run. Works on result.json documents (schema rocksph.result/1).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "verification/checks/check.hpp"

namespace rocksph {

// The main shear band of one run: the largest 8-connected cluster of failed particles on the
// lattice, whether it reaches two faces of the specimen, and the angle of its principal axis.
struct ShearBand {
  int particles = 0;          // in the largest cluster
  int failed = 0;             // all failed particles
  bool spans = false;         // touches two opposite faces, or two adjacent faces
  std::string faces;          // e.g. "left+right", "top+left"
  double angle_deg = 0;       // principal axis from the horizontal, in (-90, 90]
  double outside_share = 0;   // failed particles outside the band / failed
  // sqrt(12 var + 1), var the variance across the principal axis in lattice spacings squared: a
  // straight band k rows thick has var (k^2 - 1) / 12, so this is its thickness k in spacings.
  double width_spacings = 0;
};

ShearBand main_shear_band(const nlohmann::json& result);

// Checks per run: AE total = failed particles = events listed <= particle count; the pre-peak
// slope against the discretisation's elastic modulus; the bound sigma_c < 0.945 E' eps_c; a
// through-going main band.
std::vector<Check> run_sanity_checks(const nlohmann::json& result, const std::string& label);

// The trends over results ordered by ascending Weibull m (normally schemes 1-4), side by side with
// the paper's numbers in each check's note. A trend is measured as the share of consecutive scheme
// pairs that follow it (expected 1).
std::vector<Check> trend_checks(const std::vector<nlohmann::json>& results);

// A trend check ("trend." + name): a paper trend that one cohesion field does not show is a finding
// about the paper, not a failure of the software (the sanity checks, named otherwise, must pass).
bool is_paper_trend(const Check& c);

// AE counts move by about +-30% between cohesion fields (README, Weibull-seed ensembles): a single-field difference of
// two schemes smaller than this share of their mean is within that noise.
inline constexpr double ae_seed_noise = 0.30;

}  // namespace rocksph
