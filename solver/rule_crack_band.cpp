#include "solver/rule_crack_band.hpp"

#include <cmath>

#include "solver/parameter_table.hpp"

namespace rocksph {
namespace {

class CrackBand final : public FailureRule {
 public:
  explicit CrackBand(double scale) : scale_(scale) {}
  DropResult drop(const Stress2& s, const Strength& m, FailureState state) const override {
    return stress_drop_unchecked(s, scaled(m), state);
  }
  double yield_radius(FailureState state, double centre, const Strength& m) const override {
    return rocksph::yield_radius(state, centre, scaled(m));
  }
  // The paper's invariant: the drop is the paper's, on the scaled strength.
  bool keeps_invariant(const Stress2& before, const DropResult& after, double tolerance) const override {
    return after.capped || std::abs(mohr_of(after.stress).centre - mohr_of(before).centre) <= tolerance;
  }

 private:
  Strength scaled(const Strength& m) const { return scale_ == 1.0 ? m : m.with_cohesion(scale_ * m.cohesion()); }
  double scale_;
};

constexpr std::string_view kReads[] = {"material.phi0_deg", "material.phi1_deg", "material.k1", "material.k2",
                                       "material.band_h", "geometry.h_over_dx", "geometry.dx"};

}  // namespace

double crack_band_scale(const RunParams& p) {
  // rocksph drop builds the rule from its options alone, unvalidated: name a bad length, never NaN.
  for (const char* field : {"geometry.dx", "geometry.h_over_dx", "material.band_h"}) check_range(*find_parameter(field), p);
  const double lambda = std::sqrt(p.material.band_h / (p.geometry.h_over_dx * p.geometry.dx));
  return std::abs(lambda - 1.0) <= 1e-12 ? 1.0 : lambda;
}

FailureRuleInfo crack_band_rule() {
  return {"crack_band",
          "the paper's drop on a crack band's strength: the cohesion scaled by sqrt(band_h / h), so that the "
          "energy a band releases per unit crack length does not depend on h",
          "the mean stress (sx + sy)/2 is unchanged, except at the edge cap",
          "Bazant & Oh 1983, Materials and Structures 16:155-177; Bazant & Cedolin 1979 (docs/failure-rules.md)",
          kReads,
          [](const RunParams& p) -> std::unique_ptr<const FailureRule> {
            return std::make_unique<CrackBand>(crack_band_scale(p));
          }};
}

}  // namespace rocksph
