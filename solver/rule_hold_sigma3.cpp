#include "solver/rule_hold_sigma3.hpp"

#include <algorithm>
#include <cmath>

namespace rocksph {
namespace {

class HoldSigma3 final : public FailureRule {
 public:
  DropResult drop(const Stress2& s, const Strength& m, FailureState state) const override {
    // The paper's map decides the onset, the new state and whether the circle must shrink.
    DropResult out = stress_drop_unchecked(s, m, state);
    const Mohr before = mohr_of(s);
    const double sigma3 = before.sigma3();
    if (out.capped || out.k == 1.0 || sigma3 < 0.0) return out;
    // Here the circle exceeds the shear-failed surface on its residual line: a tensile-failed or
    // cut-off excess needs σ3 < −Rt1 < 0, and an intact particle that fails with σ3 >= 0 fails in shear.
    const double rt = m.cohesion() / m.tan_phi0();
    const double radius = (rt + sigma3) * m.sin_phi1() / (1.0 - m.sin_phi1());
    const double k = std::clamp(radius / before.radius, 0.0, 1.0);  // radius < r0: the circle was outside
    out.stress = scaled_deviator(s, -(sigma3 + radius), k);  // the mean after, tension-positive: -C'
    out.k = k;
    out.r1 = radius;
    return out;
  }
  double yield_radius(FailureState state, double centre, const Strength& m) const override {
    return rocksph::yield_radius(state, centre, m);
  }
  // σ3 held where it is compressive; elsewhere the paper's mean stress held (unless capped).
  bool keeps_invariant(const Stress2& before, const DropResult& after, double tolerance) const override {
    const Mohr b = mohr_of(before), a = mohr_of(after.stress);
    if (b.sigma3() >= 0.0) return std::abs(a.sigma3() - b.sigma3()) <= tolerance;
    return after.capped || std::abs(a.centre - b.centre) <= tolerance;
  }
};

constexpr std::string_view kReads[] = {"material.phi0_deg", "material.phi1_deg", "material.k1", "material.k2"};

}  // namespace

FailureRuleInfo hold_sigma3_rule() {
  return {"hold_sigma3",
          "the classical elastic-brittle-plastic drop: sigma3 held where it is compressive, sigma1 down "
          "to the paper's residual line; with a tensile sigma3, the paper's drop",
          "sigma3 is unchanged where it was compressive (>= 0); elsewhere the mean stress is, except at the edge cap",
          "Brown, Bray, Ladanyi & Hoek 1983, J. Geotech. Eng. 109(1):15-39 (docs/failure-rules.md)",
          kReads,
          [](const RunParams&) -> std::unique_ptr<const FailureRule> { return std::make_unique<HoldSigma3>(); }};
}

}  // namespace rocksph
