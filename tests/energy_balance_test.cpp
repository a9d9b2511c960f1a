// The energy balance of a run (StepEnergy in solver/sph.hpp, EnergySample in solver/run.hpp):
// wall work = ΔK + ΔW_el + drops + drop lag + viscous + residual, checked on a run that fails, and
// shown to fail when a term is left out, as a bookkeeping error would.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solver/run.hpp"
#include "small_specimen.hpp"

namespace rocksph {
namespace {

// 12 x 24 mm at 2.5 times the paper's platen speed: past its peak (step 637) within 1500 steps, with
// shear and tensile failures, returns on the residual surface and caps (the paper's m = 2.5).
RunParams failing_run() {
  RunParams p = small_specimen(Heterogeneity{}.seed, 2.5);
  p.numerics.steps = 1500;
  p.loading.platen_velocity = 0.5;
  return p;
}

// The largest |residual| / wall work over the samples once the walls have done 20% of their final
// work, with `leave_out` subtracted back in. Before that the start-up dominates: the platen starts
// at full speed on a specimen at rest, a shock the leap-frog and the viscosity resolve over a few
// particles (the residual is then up to 5e-3 of a small work).
double worst_residual(const RunResult& r, double EnergySample::*leave_out = nullptr) {
  const double final_work = r.energy.back().wall_work;
  double worst = 0;
  for (const EnergySample& e : r.energy) {
    if (e.wall_work < 0.2 * final_work) continue;
    const double residual = e.residual() + (leave_out ? e.*leave_out : 0.0);
    worst = std::max(worst, std::abs(residual) / e.wall_work);
  }
  return worst;
}

// Measured 2026-12-18 (docs/energy.md): worst 1.9e-3 on this run, whose strain reaches 3.1e-3 (the
// stored energy's volume m/ρ moves with the strain, which the small-deformation stress power does
// not see); on the paper's scheme 4, 1.0e-3 at worst and 1.1e-5 at the end.
constexpr double kTolerance = 3e-3;

TEST(EnergyBalance, ClosesOnARunThatFails) {
  const RunResult r = run_specimen(failing_run(), 2);
  ASSERT_GT(r.summary.ae_total, 20) << "the test needs failures";
  ASSERT_GT(r.summary.peak_step, 0);
  ASSERT_LT(r.summary.peak_step, 1000) << "and a run past its peak";
  const EnergySample& last = r.energy.back();
  EXPECT_GT(last.wall_work, 0);
  EXPECT_GT(last.drops, 0.05 * last.wall_work) << "the drops must matter for the test to mean anything";
  EXPECT_GT(last.viscous, 0);
  EXPECT_LT(worst_residual(r), kTolerance);
  EXPECT_NEAR(r.summary.energy_residual, last.residual() / last.wall_work, 1e-15);
  EXPECT_EQ(r.energy.size(), r.curve.size()) << "one sample per curve point";
}

TEST(EnergyBalance, FailsWhenATermIsLeftOut) {
  const RunResult r = run_specimen(failing_run(), 2);
  ASSERT_LT(worst_residual(r), kTolerance);
  EXPECT_GT(worst_residual(r, &EnergySample::drops), 10 * kTolerance) << "drops not counted";
  EXPECT_GT(worst_residual(r, &EnergySample::viscous), 10 * kTolerance) << "viscosity not counted";
  EXPECT_GT(worst_residual(r, &EnergySample::elastic), 10 * kTolerance) << "elastic energy not counted";
  EXPECT_GT(worst_residual(r, &EnergySample::drop_lag), 5 * kTolerance) << "the leap-frog's share not counted";
}

TEST(EnergyBalance, AnElasticRunHasNoDropsAndCloses) {
  RunParams p = failing_run();
  p.material.failure = false;
  const RunResult r = run_specimen(p, 1);
  EXPECT_EQ(r.energy.back().drops, 0);
  EXPECT_EQ(r.energy.back().drop_lag, 0);
  EXPECT_LT(worst_residual(r), kTolerance);
}

TEST(EnergyBalance, EveryEventReleasesEnergyAndTheEventsAreAPartOfTheDrops) {
  const RunResult r = run_specimen(failing_run(), 2);
  double events = 0;
  for (const AeRecord& e : r.events) {
    EXPECT_GT(e.energy, 0) << "particle " << e.particle << " step " << e.step;
    events += e.energy;
  }
  EXPECT_DOUBLE_EQ(r.summary.ae_energy, events);
  EXPECT_LE(r.summary.ae_energy, r.summary.drop_energy);
  double bins = 0;
  for (const AeBin& b : r.ae) bins += b.energy;
  EXPECT_NEAR(bins, events, 1e-12 * events);
}

TEST(EnergyBalance, TheBookkeepingIsTheSameOnOneAndTwoThreads) {
  const RunResult a = run_specimen(failing_run(), 1), b = run_specimen(failing_run(), 2);
  ASSERT_EQ(a.energy.size(), b.energy.size());
  for (std::size_t i = 0; i < a.energy.size(); ++i) {
    EXPECT_EQ(a.energy[i].wall_work, b.energy[i].wall_work);
    EXPECT_EQ(a.energy[i].drops, b.energy[i].drops);
    EXPECT_EQ(a.energy[i].viscous, b.energy[i].viscous);
  }
}

}  // namespace
}  // namespace rocksph
