#pragma once
// The property suite every failure rule must pass, written once (as SPlisHSPlasH checks every
// kernel and LAMMPS's one test driver runs over every pair style): failure_rule_suite_test.cpp runs
// it over the whole registry, so a new rule meets it without a test of its own, and
// broken_rule_test.cpp shows that it catches deliberately wrong rules by name.
//
// Each property is a RapidCheck body over one generated case; the rule is built for each case from
// the default parameters (solver/failure_rule.hpp). RC_PARAMS from the environment (ctest sets
// "seed=20200077 max_success=1000").
#include <rapidcheck.h>

#include <cmath>
#include <numbers>
#include <span>
#include <string_view>

#include "rule_generators.hpp"
#include "solver/energy.hpp"
#include "solver/failure_rule.hpp"

namespace rocksph::rule_suite {

using namespace rule_gen;

struct RuleProperty {
  std::string_view name;  // the gtest suffix and the name a broken rule is expected to fail
  std::string_view says;
  void (*check)(const FailureRuleInfo& info);
};

inline DropResult apply(const FailureRuleInfo& info, const Stress2& s, const Strength& m, FailureState st) {
  return info.make(RunParams{})->drop(s, m, st);
}

// The stress of a case: half the time any_stress(m), half the time a circle just beyond the
// surface of state st (the drop branch, which the solver meets on every step of a failing band; and
// there, near the apex, the rules differ most).
inline Stress2 suite_stress(const FailureRuleInfo& info, const Strength& m, FailureState st) {
  if (*rc::gen::inRange(0, 2) == 0) return any_stress(m);
  const double rt = rt_of(m);
  const double centre = rt * (*rc::gen::inRange(0, 2) == 0 ? grid(-1000, 1000, 1e-3) : grid(-1000, 4000, 1e-3));
  const double surface = info.make(RunParams{})->yield_radius(st, centre, m);
  if (!(surface >= 0.0)) return any_stress(m);
  const double r = surface * (1.0 + grid(1, 300, 1e-3)) + rt * grid(0, 50, 1e-4), theta = grid(0, 1799, 0.1) * deg;
  return Stress2{-centre + r * std::cos(2 * theta), -centre - r * std::cos(2 * theta), r * std::sin(2 * theta)};
}

// The same input gives the same bits, from one instance or two.
inline void pure(const FailureRuleInfo& info) {
  const Strength m = any_strength();
  const FailureState st = any_state();
  const Stress2 s = suite_stress(info, m, st);
  const auto rule = info.make(RunParams{});
  const DropResult a = rule->drop(s, m, st), b = rule->drop(s, m, st), c = apply(info, s, m, st);
  for (const DropResult& x : {b, c}) {
    RC_ASSERT(bit_equal(x.stress, a.stress));
    RC_ASSERT(x.state == a.state && x.event == a.event && x.capped == a.capped);
    RC_ASSERT(bit_equal(x.k, a.k) && bit_equal(x.r0, a.r0) && bit_equal(x.r1, a.r1));
  }
}

// Every output finite, k in [0, 1], the Mohr radius never raised.
inline void finite_and_never_raises_the_radius(const FailureRuleInfo& info) {
  const Strength m = any_strength();
  const FailureState st = any_state();
  const Stress2 s = suite_stress(info, m, st);
  const DropResult r = apply(info, s, m, st);
  classify(r);
  RC_ASSERT(std::isfinite(r.stress.sx) && std::isfinite(r.stress.sy) && std::isfinite(r.stress.txy));
  RC_ASSERT(std::isfinite(r.k) && std::isfinite(r.r0) && std::isfinite(r.r1));
  RC_ASSERT(r.k >= 0.0 && r.k <= 1.0);
  RC_ASSERT(r.r1 <= r.r0);
  RC_ASSERT(mohr_of(r.stress).radius <= r.r0 + 1e-12 * scale(s, m));
}

// Applying the rule again to its output, in its new state, changes nothing (to 1e-12 S) and
// reports no event.
inline void idempotent(const FailureRuleInfo& info) {
  const Strength m = any_strength();
  const FailureState st = any_state();
  const Stress2 s = suite_stress(info, m, st);
  const DropResult first = apply(info, s, m, st);
  classify(first);
  const DropResult second = apply(info, first.stress, m, first.state);
  RC_ASSERT(max_diff(second.stress, first.stress) <= 1e-12 * scale(s, m));
  RC_ASSERT(second.state == first.state);
  RC_ASSERT(second.event == FailureEvent::none);
}

// Rotate, map, rotate back = map.
inline void frame_invariant(const FailureRuleInfo& info) {
  const Strength m = any_strength();
  const FailureState st = any_state();
  const Stress2 s = suite_stress(info, m, st);
  const double theta = grid(0, 3599, 0.1) * deg;
  const DropResult direct = apply(info, s, m, st), turned = apply(info, rotate(s, theta), m, st);
  RC_ASSERT(turned.event == direct.event);
  RC_ASSERT(turned.state == direct.state);
  RC_ASSERT(turned.capped == direct.capped);
  RC_ASSERT(max_diff(rotate(turned.stress, -theta), direct.stress) <= 1e-9 * scale(s, m));
}

// A circle strictly inside its state's yield radius is returned as the same doubles, unfailed.
inline void untouched_inside_the_yield_surface(const FailureRuleInfo& info) {
  const Strength m = any_strength();
  const FailureState st = any_state();
  const auto rule = info.make(RunParams{});
  const double centre = rt_of(m) * grid(-1000, 4000, 1e-3);
  const double surface = rule->yield_radius(st, centre, m);
  RC_CLASSIFY(surface <= 0.0, "no admissible circle at this centre");
  if (surface <= 0.0) return;
  const double r = grid(0, 999, 1e-3) * surface, theta = grid(0, 1799, 0.1) * deg;
  const Stress2 s{-centre + r * std::cos(2 * theta), -centre - r * std::cos(2 * theta), r * std::sin(2 * theta)};
  if (mohr_of(s).radius >= surface) return;  // rounding put the circle on the surface
  const DropResult out = rule->drop(s, m, st);
  RC_ASSERT(bit_equal(out.stress, s));
  RC_ASSERT(out.state == st);
  RC_ASSERT(out.event == FailureEvent::none);
  RC_ASSERT(out.k == 1.0 && !out.capped);
}

// Whenever an intact particle does not fail, nothing moves and its circle is inside the intact surface.
inline void unfailed_intact_is_untouched(const FailureRuleInfo& info) {
  const Strength m = any_strength();
  const FailureState st = any_state();
  const Stress2 s = suite_stress(info, m, st);
  const auto rule = info.make(RunParams{});
  const DropResult r = rule->drop(s, m, FailureState::intact);
  RC_CLASSIFY(r.event == FailureEvent::none, "not failed");
  if (r.event != FailureEvent::none) {
    RC_ASSERT(r.state != FailureState::intact);
    return;
  }
  RC_ASSERT(r.state == FailureState::intact);
  RC_ASSERT(bit_equal(r.stress, s));
  RC_ASSERT(mohr_of(s).radius <= rule->yield_radius(FailureState::intact, mohr_of(s).centre, m));
}

// After the call the stress is admissible in its new state: on or inside that state's surface.
inline void admissible_after_the_drop(const FailureRuleInfo& info) {
  const Strength m = any_strength();
  const FailureState st = any_state();
  const Stress2 s = suite_stress(info, m, st);
  const auto rule = info.make(RunParams{});
  const DropResult r = rule->drop(s, m, st);
  classify(r);
  const Mohr after = mohr_of(r.stress);
  RC_ASSERT(after.radius <= rule->yield_radius(r.state, after.centre, m) + 1e-12 * scale(s, m));
}

// The principal directions are those of the stress before (where the rule claims it).
inline void keeps_the_principal_axes(const FailureRuleInfo& info) {
  if (!info.keeps_principal_axes) return;
  const Strength m = any_strength();
  const FailureState st = any_state();
  const Stress2 s = suite_stress(info, m, st);
  const DropResult r = apply(info, s, m, st);
  const double radius_after = mohr_of(r.stress).radius, S = scale(s, m);
  if (r.capped || r.r0 <= 1e-3 * S || radius_after <= 1e-3 * S) return;  // no direction to keep
  const double before = 0.5 * std::atan2(2 * s.txy, s.sx - s.sy);
  const double after = 0.5 * std::atan2(2 * r.stress.txy, r.stress.sx - r.stress.sy);
  RC_ASSERT(std::abs(std::remainder(after - before, std::numbers::pi)) <= 1e-9);  // axes are modulo pi
}

// Homogeneous of degree 1 in stress and cohesion: scaling both by a power of two scales the output
// by the same power, bit for bit (every operation of a homogeneous map then rounds the same way).
inline void homogeneous_of_degree_one(const FailureRuleInfo& info) {
  const Strength m = any_strength();
  const FailureState st = any_state();
  const Stress2 s = suite_stress(info, m, st);
  const double lambda = std::ldexp(1.0, *rc::gen::inRange(-20, 21));
  const Stress2 scaled{lambda * s.sx, lambda * s.sy, lambda * s.txy};
  const DropResult a = apply(info, s, m, st), b = apply(info, scaled, m.with_cohesion(lambda * m.cohesion()), st);
  RC_ASSERT(b.state == a.state && b.event == a.event && b.capped == a.capped);
  RC_ASSERT(bit_equal(b.stress, Stress2{lambda * a.stress.sx, lambda * a.stress.sy, lambda * a.stress.txy}));
  RC_ASSERT(bit_equal(b.k, a.k));
}

// The second law for an instantaneous drop: the strain is unchanged, so the elastic energy density
// (SPEC.md §11) after never exceeds that before, for any Poisson's ratio in the table's range.
inline void dissipation_never_negative(const FailureRuleInfo& info) {
  const Strength m = any_strength();
  const FailureState st = any_state();
  const Stress2 s = suite_stress(info, m, st);
  const double nu = grid(-900, 499, 1e-3);
  const DropResult r = apply(info, s, m, st);
  classify(r);
  const double S = scale(s, m);
  const double before = elastic_energy_density(s, 1.0, nu), after = elastic_energy_density(r.stress, 1.0, nu);
  RC_ASSERT(after <= before + 1e-11 * S * S);
}

// What the rule itself promises (FailureRuleInfo::invariant).
inline void keeps_its_own_invariant(const FailureRuleInfo& info) {
  const Strength m = any_strength();
  const FailureState st = any_state();
  const Stress2 s = suite_stress(info, m, st);
  const auto rule = info.make(RunParams{});
  const DropResult r = rule->drop(s, m, st);
  classify(r);
  RC_ASSERT(rule->keeps_invariant(s, r, 1e-12 * scale(s, m)));
}

// Given an average equal to its own stress (a uniform field, or no neighbour within the length),
// a rule with a nonlocal onset is its local map, bit for bit; a local rule ignores the average.
inline void local_when_the_average_is_the_stress(const FailureRuleInfo& info) {
  const Strength m = any_strength();
  const FailureState st = any_state();
  const Stress2 s = suite_stress(info, m, st);
  const auto rule = info.make(RunParams{});
  const DropResult a = rule->drop_nonlocal(s, s, m, st), b = rule->drop(s, m, st);
  classify(a);
  RC_ASSERT(bit_equal(a.stress, b.stress));
  RC_ASSERT(a.state == b.state && a.event == b.event && a.capped == b.capped);
  RC_ASSERT(bit_equal(a.k, b.k) && bit_equal(a.r0, b.r0) && bit_equal(a.r1, b.r1));
}

inline std::span<const RuleProperty> rule_properties() {
  static const RuleProperty properties[] = {
      {"pure", "the same input gives the same bits", &pure},
      {"finite", "finite output, k in [0, 1], the radius never raised", &finite_and_never_raises_the_radius},
      {"idempotent", "a second application changes nothing", &idempotent},
      {"frame_invariant", "rotate, map, rotate back = map", &frame_invariant},
      {"untouched_inside", "inside the yield surface nothing moves", &untouched_inside_the_yield_surface},
      {"unfailed_intact_untouched", "an intact particle that does not fail does not move", &unfailed_intact_is_untouched},
      {"admissible_after", "after the call the stress lies on or inside its state's surface", &admissible_after_the_drop},
      {"principal_axes", "the principal directions are kept", &keeps_the_principal_axes},
      {"homogeneous", "homogeneous of degree 1 in stress and cohesion", &homogeneous_of_degree_one},
      {"dissipative", "the elastic energy never rises", &dissipation_never_negative},
      {"own_invariant", "the rule's own invariant holds", &keeps_its_own_invariant},
      {"local_when_uniform", "with the average equal to the stress, the local map", &local_when_the_average_is_the_stress},
  };
  return properties;
}

// Runs one property of one rule under RapidCheck (RC_PARAMS's seed and trials, at least min_trials
// of them); true when it held on every case. The broken rules' tests ask for many trials: a broken
// rule must be caught whatever the seed, and some are caught rarely (hold_sigma3_everywhere's
// counterexamples are about 1 case in 300: 100 trials missed it for 43 of 60 seeds).
inline bool property_holds(const RuleProperty& property, const FailureRuleInfo& info, int min_trials = 0) {
  const std::string description = std::string(info.name) + " " + std::string(property.name);
  rc::detail::TestParams params = rc::detail::configuration().testParams;
  params.maxSuccess = std::max(params.maxSuccess, min_trials);
  rc::detail::TestMetadata metadata;
  metadata.id = metadata.description = description;
  std::cerr << "\n- " << description << "\n";
  const auto result = rc::detail::checkTestable([&] { property.check(info); }, metadata, params);
  rc::detail::printResultMessage(result, std::cerr);
  std::cerr << "\n";
  return result.template is<rc::detail::SuccessResult>();
}

}  // namespace rocksph::rule_suite
