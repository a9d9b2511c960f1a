// The nonlocal onset (solver/rule_nonlocal_onset.cpp): the paper's map with the onset of an intact
// particle judged on its average. What it must do: an average inside the intact surface leaves the
// particle intact and untouched whatever its own stress; an average beyond it fails the particle
// with the onset's event and puts its own stress on the new state's surface, the mean held; a failed
// particle is the paper's, whatever the average. In a run: the paper's run bit for bit where l is
// below one spacing, the same bits on 1 and 2 threads, the average read from the effective stress
// (the stress while intact, still loading after failure), and a failure that spreads past the peak.
#include "solver/rule_nonlocal_onset.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "refused_field.hpp"
#include "rule_generators.hpp"
#include "small_specimen.hpp"
#include "solver/run.hpp"
#include "solver/specimen.hpp"
#include "solver/sph.hpp"

namespace rocksph {
namespace {

using namespace rule_gen;

const FailureRule& rule() {
  static const auto r = nonlocal_onset_rule().make(RunParams{});
  return *r;
}

// A stress of centre C (compression-positive) and Mohr radius r, principal axes at theta.
Stress2 circle(double centre, double r, double theta) {
  return Stress2{-centre + r * std::cos(2 * theta), -centre - r * std::cos(2 * theta), r * std::sin(2 * theta)};
}

// An average strictly inside the intact surface of m: a centre where the surface is open, a radius
// up to 99.9% of it.
Stress2 inside_intact(const Strength& m) {
  const double rt = rt_of(m);
  const double centre = -m.k1() * rt + rt * grid(1, 4000, 1e-3);  // beyond the cut-off's apex
  const double surface = yield_radius(FailureState::intact, centre, m);
  return circle(centre, surface * grid(0, 999, 1e-3), grid(0, 1799, 0.1) * deg);
}

RC_GTEST_PROP(RuleNonlocalOnset, AnAverageInsideTheIntactSurfaceLeavesTheParticleUntouched, ()) {
  const Strength m = any_strength();
  const Stress2 s = any_stress(m), average = inside_intact(m);
  const DropResult r = rule().drop_nonlocal(s, average, m, FailureState::intact);
  RC_ASSERT(r.state == FailureState::intact && r.event == FailureEvent::none && !r.capped);
  RC_ASSERT(bit_equal(r.stress, s) && r.k == 1.0);
}

RC_GTEST_PROP(RuleNonlocalOnset, AnAverageBeyondTheSurfaceFailsTheParticleOnItsOwnStress, ()) {
  const Strength m = any_strength();
  const Stress2 s = any_stress(m);
  const double rt = rt_of(m), centre = rt * grid(-1000, 4000, 1e-3);
  const double surface = yield_radius(FailureState::intact, centre, m);
  const Stress2 average = circle(centre, std::max(surface, 0.0) * (1.0 + grid(1, 300, 1e-3)) + rt * 1e-3,
                                 grid(0, 1799, 0.1) * deg);
  const DropResult r = rule().drop_nonlocal(s, average, m, FailureState::intact);
  const Onset o = failure_onset(mohr_of(average), m, FailureState::intact);
  RC_ASSERT(o.state != FailureState::intact);
  RC_ASSERT(r.state != FailureState::intact && r.event == o.event);
  // Its own stress on or inside the new state's surface, the mean held (but at the edge cap).
  const Mohr after = mohr_of(r.stress);
  RC_ASSERT(after.radius <= std::max(yield_radius(r.state, after.centre, m), 0.0) + 1e-12 * scale(s, m));
  RC_ASSERT(r.capped || std::abs(after.centre - mohr_of(s).centre) <= 1e-12 * scale(s, m));
}

RC_GTEST_PROP(RuleNonlocalOnset, AFailedParticleIsThePaperWhateverTheAverage, ()) {
  const Strength m = any_strength();
  const FailureState st = *rc::gen::inRange(0, 2) == 0 ? FailureState::tensile : FailureState::shear;
  const Stress2 s = any_stress(m), average = any_stress(m);
  const DropResult a = rule().drop_nonlocal(s, average, m, st), b = stress_drop_unchecked(s, m, st);
  RC_ASSERT(bit_equal(a.stress, b.stress) && a.state == b.state && a.event == b.event && a.capped == b.capped);
}

// A worked case, uniaxial compression, c = 30 MPa: the paper's onset is σ1 = 2c cos φ0 / (1 − sin φ0)
// = 103.92 MPa. A particle at 1.2 times that whose neighbourhood averages 0.9 times it stays intact
// and keeps its stress; at 1.01 times it on average it fails in shear and drops onto the residual
// line with its own mean.
TEST(RuleNonlocalOnset, AConcentrationNarrowerThanLDoesNotStartAFailure) {
  const Strength m = particle_strength(Material{}, 30e6);
  const double onset = 2 * 30e6 * std::cos(M_PI / 6) / (1 - std::sin(M_PI / 6));
  const Stress2 own{0, -1.2 * onset, 0};
  const DropResult held = rule().drop_nonlocal(own, Stress2{0, -0.9 * onset, 0}, m, FailureState::intact);
  EXPECT_EQ(held.event, FailureEvent::none);
  EXPECT_EQ(held.stress.sy, own.sy);
  EXPECT_EQ(stress_drop_unchecked(own, m, FailureState::intact).event, FailureEvent::shear);  // the paper's fails
  const DropResult failed = rule().drop_nonlocal(own, Stress2{0, -1.01 * onset, 0}, m, FailureState::intact);
  EXPECT_EQ(failed.event, FailureEvent::shear);
  EXPECT_EQ(failed.state, FailureState::shear);
  EXPECT_NEAR(mohr_of(failed.stress).centre, 0.6 * onset, 1e-6);
  EXPECT_NEAR(mohr_of(failed.stress).radius, yield_radius(FailureState::shear, 0.6 * onset, m), 1e-6);
}

TEST(RuleNonlocalOnset, ABadLengthIsNamed) {
  RunParams p;
  p.material.onset_length = 0.0;
  EXPECT_EQ(refused_field([&] { nonlocal_onset_rule().onset_length(p); }), "material.onset_length");
  p.material.onset_length = std::nan("");
  EXPECT_EQ(refused_field([&] { nonlocal_onset_rule().onset_length(p); }), "material.onset_length");
  p.material.onset_length = 2e-3;
  EXPECT_EQ(nonlocal_onset_rule().onset_length(p), 2e-3);
}

RunParams nonlocal(RunParams p, double length) {
  p.material.rule = parse_failure_rule("nonlocal_onset");
  p.material.onset_length = length;
  return p;
}

// Below one spacing the average is the particle's own stress, exactly: the paper's run.
TEST(RuleNonlocalOnset, BelowOneSpacingTheRunIsThePapersBitForBit) {
  const RunParams paper = small_specimen(7);
  const RunResult a = run_specimen(paper, 1), b = run_specimen(nonlocal(paper, 0.9e-3), 1);
  ASSERT_GT(a.summary.ae_total, 0);
  EXPECT_EQ(a.summary.fingerprint, b.summary.fingerprint);
  EXPECT_EQ(a.summary.ae_total, b.summary.ae_total);
}

TEST(RuleNonlocalOnset, TheRunIsTheSameBitsOnOneAndTwoThreads) {
  const RunParams p = nonlocal(small_specimen(7), 3e-3);
  const RunResult one = run_specimen(p, 1), two = run_specimen(p, 2);
  ASSERT_GT(one.summary.ae_total, 0);
  EXPECT_EQ(one.summary.fingerprint, two.summary.fingerprint);
}

// The onset reads the effective stress (C : epsilon, the stress the particle's strain would carry
// had it never dropped). While a particle is intact it is the particle's stress, bit for bit (the
// same Hooke rate from the same start); once it has failed, its strain goes on loading its
// neighbours' averages while its stress sits on the residual surface: the failed particles'
// effective Mohr radius exceeds their stress's.
TEST(RuleNonlocalOnset, TheOnsetReadsTheEffectiveStressOfTheStrain) {
  const RunParams p = nonlocal(small_specimen(7), 3e-3);
  SphSolver solver(p, make_specimen(p), BoundaryConfig{}, 2);
  StepEvents ev;
  for (int k = 0; k < p.numerics.steps; ++k) solver.step(ev);
  const Particles& q = solver.particles();
  const std::vector<double>& f = solver.effective_stress();
  ASSERT_EQ(f.size(), 3 * q.size());
  std::size_t intact = 0, failed = 0;
  double effective_radius = 0, radius = 0;  // summed over the failed particles
  for (std::size_t i = 0; i < q.size(); ++i) {
    const Stress2 e{f[3 * i], f[3 * i + 1], f[3 * i + 2]}, s{q.sxx[i], q.syy[i], q.sxy[i]};
    if (q.state[i] == FailureState::intact) {
      ++intact;
      EXPECT_TRUE(e.sx == s.sx && e.sy == s.sy && e.txy == s.txy) << "intact particle " << i;
    } else {
      ++failed, effective_radius += mohr_of(e).radius, radius += mohr_of(s).radius;
    }
  }
  ASSERT_GT(intact, 0u);
  ASSERT_GT(failed, 20u);
  EXPECT_GT(effective_radius, 1.5 * radius) << failed << " failed particles";
}

// Why the effective stress and not the stress: averaging the stress, a failed particle lowers its
// neighbours' averages (its stress dropped) and the failures shield each other; in the objectivity
// study every such run at dx <= 1 mm was still loading at the end of the paper's loading. Averaging
// the effective stress the failure spreads as in the paper's rule, at the scale l: past the peak the
// specimen's stress falls to below half of it within the loading (measured: the peak 42.0 MPa, the lowest stress after it 5.3 MPa;
// averaging the stress instead, 71.2 and 58.6 MPa).
TEST(RuleNonlocalOnset, PastThePeakTheFailureSpreadsAndTheStressFalls) {
  RunParams p = nonlocal(small_specimen(7), 3e-3);
  p.numerics.steps = 600;
  const RunResult r = run_specimen(p, 2);
  ASSERT_FALSE(r.curve.empty());
  double peak = 0;
  std::size_t at = 0;
  for (std::size_t k = 0; k < r.curve.size(); ++k)
    if (r.curve[k].stress > peak) peak = r.curve[k].stress, at = k;
  double after = peak;
  for (std::size_t k = at; k < r.curve.size(); ++k) after = std::min(after, r.curve[k].stress);
  EXPECT_LT(at + 1, r.curve.size()) << "the peak is the last sample: still loading";
  EXPECT_LT(after, 0.5 * peak);
}

}  // namespace
}  // namespace rocksph
