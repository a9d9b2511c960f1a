// The property suite catches wrong rules: each rule here, registered only in this test, breaks one
// thing on purpose, and the suite must name the property it breaks (a check that cannot fail is no
// check). RapidCheck prints each counterexample it finds; that output is expected here.
#include "failure_rule_suite.hpp"

#include <gtest/gtest.h>

#include <atomic>

namespace rocksph::rule_suite {
namespace {

// The paper's rule with one wrong step after it.
template <class Wrong>
class Broken final : public FailureRule {
 public:
  DropResult drop(const Stress2& s, const Strength& m, FailureState state) const override {
    DropResult r = stress_drop_unchecked(s, m, state);
    Wrong{}(s, m, r);
    return r;
  }
  double yield_radius(FailureState state, double centre, const Strength& m) const override {
    return rocksph::yield_radius(state, centre, m);
  }
  bool keeps_invariant(const Stress2& before, const DropResult& after, double tolerance) const override {
    return after.capped || std::abs(mohr_of(after.stress).centre - mohr_of(before).centre) <= tolerance;
  }
};

// A nonlocal onset judged on a stress 1% above the average: with the average equal to the stress
// it fails before the paper's rule does.
class EarlyOnset final : public FailureRule {
 public:
  DropResult drop(const Stress2& s, const Strength& m, FailureState state) const override {
    return stress_drop_unchecked(s, m, state);
  }
  DropResult drop_nonlocal(const Stress2& s, const Stress2& onset, const Strength& m,
                           FailureState state) const override {
    const Stress2 high{1.01 * onset.sx, 1.01 * onset.sy, 1.01 * onset.txy};
    const Onset o = failure_onset(mohr_of(high), m, state);
    DropResult r = stress_drop_unchecked(s, m, o.state);
    if (o.event != FailureEvent::none) r.event = o.event;
    return r;
  }
  double yield_radius(FailureState state, double centre, const Strength& m) const override {
    return rocksph::yield_radius(state, centre, m);
  }
  bool keeps_invariant(const Stress2& before, const DropResult& after, double tolerance) const override {
    return after.capped || std::abs(mohr_of(after.stress).centre - mohr_of(before).centre) <= tolerance;
  }
};

template <class Wrong>
FailureRuleInfo broken(std::string_view name) {
  return {name, "a broken rule", "the mean stress held", "this test", {},
          [](const RunParams&) -> std::unique_ptr<const FailureRule> { return std::make_unique<Broken<Wrong>>(); }};
}

// Goes only half way to the surface: outside it after the drop, and a second call drops again.
struct HalfWay {
  void operator()(const Stress2& s, const Strength&, DropResult& r) const {
    if (r.k == 1.0 || r.capped) return;
    const double k = 0.5 * (1.0 + r.k), mean = 0.5 * (s.sx + s.sy), half = 0.5 * (s.sx - s.sy);
    r.stress = {mean + k * half, mean - k * half, k * s.txy};
  }
};

// Drops σx alone: depends on the axes it is given.
struct AxisBound {
  void operator()(const Stress2& s, const Strength&, DropResult& r) const {
    if (r.k == 1.0 || r.capped) return;
    r.stress = {r.stress.sx, s.sy, s.txy};
  }
};

// Lands on the surface but squeezes the mean stress by what the radius lost: energy from nowhere.
struct Squeezing {
  void operator()(const Stress2& s, const Strength&, DropResult& r) const {
    if (r.k == 1.0 || r.capped || r.state != FailureState::shear) return;
    const double extra = r.r0 - r.r1;  // more compression (tension-positive: more negative)
    (void)s;
    r.stress = {r.stress.sx - extra, r.stress.sy - extra, r.stress.txy};
  }
};

// Remembers how often it was called: the same input stops giving the same output.
struct Impure {
  void operator()(const Stress2&, const Strength&, DropResult& r) const {
    static std::atomic<unsigned> calls{0};
    if (++calls % 2 == 0) r.k = std::nextafter(r.k, 0.0);
  }
};

// Adds 1 Pa to σx on every drop: a constant has no degree.
struct Offset {
  void operator()(const Stress2&, const Strength&, DropResult& r) const {
    if (r.k == 1.0 || r.capped) return;
    r.stress.sx += 1.0;
  }
};

// hold_sigma3 as first written: σ3 held on every shear drop the cut-off allows (σ3 >= −Rt1), also
// where σ3 is tensile. Near the apex that raises the elastic energy (docs/failure-rules.md), which
// is why the registered rule holds σ3 only where it is compressive.
struct HoldSigma3Everywhere {
  void operator()(const Stress2& s, const Strength& m, DropResult& r) const {
    const Mohr before = mohr_of(s);
    const double rt = m.cohesion() / m.tan_phi0(), rt1 = m.k2() * m.k1() * rt, sigma3 = before.sigma3();
    if (r.k == 1.0 || r.capped || r.state != FailureState::shear || sigma3 < -rt1) return;
    const double radius = (rt + sigma3) * m.sin_phi1() / (1.0 - m.sin_phi1());
    if (radius >= before.radius) return;
    const double k = radius / before.radius, mean = -(sigma3 + radius), half = 0.5 * (s.sx - s.sy);
    r.stress = {mean + k * half, mean - k * half, k * s.txy};
    r.k = k;
    r.r1 = radius;
  }
};

// Trials per broken rule's property: with counterexamples 1 case in 300, 10,000 trials miss one
// with probability e^-33 (tests/failure_rule_suite.hpp, property_holds).
constexpr int caught = 10000;

const RuleProperty& named(std::string_view name) {
  for (const RuleProperty& p : rule_properties())
    if (p.name == name) return p;
  throw std::logic_error("no property " + std::string(name));
}

TEST(BrokenRules, HalfWayFailsAdmissibilityAndIdempotence) {
  const FailureRuleInfo info = broken<HalfWay>("half_way");
  EXPECT_FALSE(property_holds(named("admissible_after"), info, caught));
  EXPECT_FALSE(property_holds(named("idempotent"), info, caught));
}

TEST(BrokenRules, AxisBoundFailsFrameInvariance) {
  EXPECT_FALSE(property_holds(named("frame_invariant"), broken<AxisBound>("axis_bound"), caught));
}

TEST(BrokenRules, SqueezingFailsDissipationAndItsOwnInvariant) {
  const FailureRuleInfo info = broken<Squeezing>("squeezing");
  EXPECT_FALSE(property_holds(named("dissipative"), info, caught));
  EXPECT_FALSE(property_holds(named("own_invariant"), info, caught));
}

TEST(BrokenRules, HoldingATensileSigma3FailsDissipation) {
  EXPECT_FALSE(property_holds(named("dissipative"), broken<HoldSigma3Everywhere>("hold_sigma3_everywhere"), caught));
}

TEST(BrokenRules, ImpureFailsPurity) { EXPECT_FALSE(property_holds(named("pure"), broken<Impure>("impure"), caught)); }

TEST(BrokenRules, AnEarlyNonlocalOnsetFailsLocalWhenUniform) {
  const FailureRuleInfo info{"early_onset", "a broken rule", "the mean stress held", "this test", {},
                             [](const RunParams&) -> std::unique_ptr<const FailureRule> {
                               return std::make_unique<EarlyOnset>();
                             }};
  EXPECT_FALSE(property_holds(named("local_when_uniform"), info, caught));
}

TEST(BrokenRules, OffsetFailsHomogeneity) {
  EXPECT_FALSE(property_holds(named("homogeneous"), broken<Offset>("offset"), caught));
}

}  // namespace
}  // namespace rocksph::rule_suite
