#include "verification/convergence/convergence.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "solver/kernel.hpp"
#include "verification/checks/elastic_checks.hpp"
#include "verification/documents/config.hpp"

namespace rocksph {
namespace {

TEST(Convergence, LatticeFactorIsSpecsValueAndTendsToOne) {
  EXPECT_NEAR(lattice_factor(1.2), 0.9452, 5e-5);  // SPEC.md §4
  // The lattice sum approaches the integral (1) as the support covers more spacings, not monotonically.
  EXPECT_NEAR(lattice_factor(1.5), 0.98327, 1e-5);
  EXPECT_NEAR(lattice_factor(2.0), 0.99159, 1e-5);
  EXPECT_LT(std::abs(1 - lattice_factor(4.0)), std::abs(1 - lattice_factor(2.0)));
  EXPECT_NEAR(speed_limit_factor(1.2, true), std::sqrt(lattice_factor(1.2)), 1e-15);
  EXPECT_EQ(modulus_limit_factor(1.2, true), 1.0);
}

TEST(Convergence, LatticeFactorAgreesWithTheSolversKernel) {
  // The same sum through the solver's kernel class: the two codes of SPEC.md's formula agree.
  for (double h : {1.2, 1.5, 2.0}) {
    const HyperbolicKernel k(h);
    double sum = 0;
    for (int i = -5; i <= 5; ++i)
      for (int j = -5; j <= 5; ++j) {
        const double r = std::hypot(i, j);
        if (r == 0 || r >= k.support()) continue;
        sum += static_cast<double>(i) * k.gradW_factor(r) * static_cast<double>(-i);
      }
    EXPECT_NEAR(sum, lattice_factor(h), 1e-12) << h;
  }
}

TEST(Convergence, RichardsonRecoversASecondOrderSequence) {
  auto f = [](double dx) { return 3.0 + 0.7 * dx * dx; };
  const Richardson r = richardson(f(0.25), f(0.5), f(1.0), 2.0);
  EXPECT_EQ(r.behaviour, "monotone");
  EXPECT_NEAR(r.order, 2.0, 1e-9);
  EXPECT_NEAR(r.extrapolated, 3.0, 1e-9);
  // GCI_fine = 1.25 |e21 / f1| / (r^p - 1) (Roache).
  EXPECT_NEAR(r.gci_fine, 1.25 * std::abs((f(0.25) - f(0.5)) / f(0.25)) / 3.0, 1e-12);
}

TEST(Convergence, RichardsonNamesOscillationDivergenceAndAConstant) {
  EXPECT_EQ(richardson(1.0, 2.0, 1.5, 2.0).behaviour, "oscillatory");
  EXPECT_TRUE(std::isnan(richardson(1.0, 2.0, 1.5, 2.0).order));
  EXPECT_EQ(richardson(0.0, 1.0, 1.5, 2.0).behaviour, "diverging");  // the changes grow with refinement
  EXPECT_EQ(richardson(5.0, 5.0, 5.0, 2.0).behaviour, "constant");
  EXPECT_NEAR(observed_order(0.04, 0.01, 2.0), 2.0, 1e-12);
}

// A level without a value (NaN: a b-value of too few events) is no sequence: neither monotone nor
// anything else.
TEST(Convergence, RichardsonOfAMissingValueIsIncomplete) {
  const Richardson r = richardson(1.0, std::nan(""), 3.0, 2.0);
  EXPECT_EQ(r.behaviour, "incomplete");
  EXPECT_TRUE(std::isnan(r.gci_fine));
}

TEST(Convergence, AtResolutionKeepsCourantStrainAndSampling) {
  const RunParams base;
  const RunParams p = at_resolution(base, 0.5e-3);
  EXPECT_EQ(p.geometry.dx, 0.5e-3);
  EXPECT_DOUBLE_EQ(p.numerics.dt, 0.75e-7);
  EXPECT_EQ(p.numerics.steps, 18000);
  EXPECT_EQ(p.numerics.curve_every, 40);
  EXPECT_EQ(p.numerics.ae_bin, 40);
  EXPECT_DOUBLE_EQ(p.numerics.dt * p.numerics.steps, base.numerics.dt * base.numerics.steps);
  const RunParams c = at_resolution(base, 2e-3);
  EXPECT_EQ(c.numerics.steps, 4500);
  EXPECT_EQ(c.numerics.ae_bin, 10);
  try {
    at_resolution(base, 3e-3);  // 20 / 3 steps per bin
    ADD_FAILURE() << "dx = 3 mm accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "--dx");
  }
}

// The fixed-h path: h stays, h/dx grows as dx halves; the time step is the Courant limit of h (the
// base's Courant number: 1.5e-7 s at h = 1.2 mm, so 3e-7 s at 2.4 mm) at every dx, and the steps
// and samples follow it (the same final strain, sampling in strain and AE bin in time).
TEST(Convergence, AtFixedHKeepsHAndTheCourantLimitOfH) {
  const RunParams base;
  for (const auto& [dx, h_over_dx] : {std::pair{2e-3, 1.2}, {1e-3, 2.4}, {0.5e-3, 4.8}}) {
    const RunParams p = at_fixed_h(base, dx, 2.4e-3);
    EXPECT_EQ(p.geometry.dx, dx);
    EXPECT_DOUBLE_EQ(p.geometry.h_over_dx, h_over_dx);
    EXPECT_DOUBLE_EQ(p.geometry.h_over_dx * p.geometry.dx, 2.4e-3);
    EXPECT_DOUBLE_EQ(p.numerics.dt, 3e-7);
    EXPECT_EQ(p.numerics.steps, 4500);
    EXPECT_EQ(p.numerics.curve_every, 10);
    EXPECT_EQ(p.numerics.ae_bin, 10);
  }
  // h = 1.2 mm is the base's h: at dx = 1 mm the paper's run itself.
  EXPECT_TRUE(params_equal(at_fixed_h(base, 1e-3, 1.2e-3), base));
  // h/dx beyond the table's range (1.2 mm at 0.2 mm is 6) and a step count that is not whole.
  for (const auto& [dx, h] : {std::pair{0.2e-3, 1.2e-3}, {1e-3, 1.3e-3}}) {
    try {
      at_fixed_h(base, dx, h);
      ADD_FAILURE() << "accepted h = " << h << " at dx = " << dx;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field, "--fixed-h");
    }
  }
}

TEST(Convergence, ElasticStudyReportsErrorsAgainstContinuumAndLimitWithTheirOrder) {
  RunParams base;
  const Elastic e(base.material);
  const double cp = e.p_wave, f = lattice_factor(1.2);
  ElasticSeries s;
  // A first-order approach to the limit f c from below: -4%, -2%, -1%.
  for (double dx : {2e-3, 1e-3, 0.5e-3}) s.levels.push_back({dx, f * cp * (1 - 0.02 * dx / 1e-3), 0, 0, 1.0});
  const auto j = elastic_study_json(base, {s});
  const auto& q = j[0]["quantities"][0];
  EXPECT_EQ(q["quantity"], "p_wave_speed");
  EXPECT_NEAR(q["levels"][2]["error_vs_limit"].get<double>(), -0.01, 1e-12);
  EXPECT_NEAR(q["levels"][2]["error_vs_continuum"].get<double>(), f * 0.99 - 1, 1e-12);
  EXPECT_NEAR(q["levels"][2]["observed_order_vs_limit"].get<double>(), 1.0, 1e-9);
  EXPECT_NE(q["statement"].get<std::string>().find("falls monotonically"), std::string::npos);
  EXPECT_EQ(j[0]["quantities"][1]["levels"].size(), 0u);  // not measured: left out
}

TEST(Convergence, FailureStudyExtrapolatesTheSeedMeansAndPairsTheSeeds) {
  FailureScheme s;
  s.scheme = 1;
  s.m = 2.5;
  // Peak stress 60 + 4 dx^2 (dx in mm) plus a per-seed offset: monotone, order 2, limit 60 + offset mean.
  const double offsets[3] = {-1.0, 0.0, 1.0};
  for (double dx : {2.0, 1.0, 0.5, 0.25}) {
    FailureLevel l;
    l.dx = dx * 1e-3;
    for (int k = 0; k < 3; ++k) {
      FailureValues v;
      v.peak_MPa = 60 + 4 * dx * dx + offsets[k];
      v.band_width_mm = 3 * dx;  // a band as wide as three spacings: tracks dx
      v.band_width_over_dx = 3;
      v.seconds = 1;
      l.seeds.push_back(static_cast<std::uint64_t>(k + 1));
      l.runs.push_back(v);
    }
    s.levels.push_back(l);
  }
  const auto j = failure_study_json({s});
  const auto& peak = j[0]["quantities"][0];
  EXPECT_EQ(peak["quantity"], "peak_stress");
  EXPECT_EQ(peak["richardson_finest"]["behaviour"], "monotone");
  EXPECT_NEAR(peak["richardson_finest"]["observed_order"].get<double>(), 2.0, 1e-9);
  EXPECT_NEAR(peak["richardson_finest"]["extrapolated"].get<double>(), 60.0, 1e-9);
  EXPECT_NEAR(peak["paper_resolution_error"].get<double>(), 4.0 / 60.0, 1e-9);
  // The seed offsets cancel in the pairing: the change from 1 mm to 0.25 mm is resolved.
  EXPECT_TRUE(peak["levels"][1]["change_to_finest"]["resolved"].get<bool>());
  EXPECT_NEAR(peak["levels"][1]["change_to_finest"]["mean"].get<double>(), 4 - 0.25, 1e-9);
  const auto& width = j[0]["quantities"][6];
  EXPECT_EQ(width["quantity"], "band_width");
  // Linear in dx: Richardson extrapolates a zero width at first order, and the statement says why.
  EXPECT_NEAR(width["richardson_finest"]["observed_order"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(width["richardson_finest"]["extrapolated"].get<double>(), 0.0, 1e-9);
  EXPECT_NE(width["statement"].get<std::string>().find("tracks dx"), std::string::npos) << width["statement"];
}

// The short elastic study of the default suite: the plain scheme at h/dx 1.2 on dx = 2 and 1 mm,
// measured, against SPEC.md §4's theory. The confined column has no free face: its front speed is
// at the limit f c_p at both resolutions (the half-amplitude pick resolves about 1%). The free bar's
// faces have truncated kernel support in a layer about 2h = 2.4 dx thick, a share of the width that
// halves with dx: its error against f c_b is first order in dx (measured -7.97% -> -4.02%, 0.99).
// A broken kernel gradient moves c_p off f c_p, f summed from SPEC.md's formula, not the solver's.
// The solver at the fixed-h path's h/dx (issue 22), on dx = 2 mm: the confined column's front at
// the limit f(h/dx) c_p (measured -0.37% at 2.4 and -0.54% at 4.8, once the column is at least 4h
// wide: 8 particles, 0.83 of a support, ran 21.6% slow at 4.8), and the corrected scheme's modulus at
// E' (+0.1%; the plain one carries the 2h-thick free-face layer, -3.9% and -8.2% here).
TEST(Convergence, ElasticChecksHoldAtTheNewHOverDx) {
  const Elastic e(RunParams{}.material);
  for (double h_over_dx : {2.4, 4.8}) {
    RunParams p = at_resolution(RunParams{}, 2e-3);
    p.geometry.h_over_dx = h_over_dx;
    EXPECT_GE(p_wave_column_width(p), 4 * h_over_dx * p.geometry.dx) << h_over_dx;
    EXPECT_NEAR(measured_p_wave_speed(p, 2) / (lattice_factor(h_over_dx) * e.p_wave), 1.0, 0.01) << h_over_dx;
    p.numerics.gradient_correction = true;
    EXPECT_NEAR(measured_modulus(p, 2) / e.bar_modulus, 1.0, 0.005) << h_over_dx;
  }
}

TEST(Convergence, ElasticOrderAtTwoResolutionsMatchesTheTheory) {
  const RunParams base;
  const Elastic e(base.material);
  const double f = lattice_factor(1.2), cp = e.p_wave, cb = std::sqrt(e.bar_modulus / base.material.density);
  double bar_error[2];
  int k = 0;
  for (double dx : {2e-3, 1e-3}) {
    const RunParams p = at_resolution(base, dx);
    EXPECT_NEAR(measured_p_wave_speed(p, 2) / (f * cp), 1.0, 0.01) << dx;
    bar_error[k++] = measured_bar_wave_speed(p, 2) / (f * cb) - 1.0;
  }
  EXPECT_LT(bar_error[1], 0.0);  // the faces soften: below the limit
  const double order = observed_order(bar_error[0], bar_error[1], 2.0);
  EXPECT_GT(order, 0.7) << bar_error[0] << " -> " << bar_error[1];
  EXPECT_LT(order, 1.3) << bar_error[0] << " -> " << bar_error[1];
}

}  // namespace
// The peak-stress document of a study of three seeds over dx = 2, 1, 0.5 mm, each run's value and
// whether it passed its peak given by (dx in mm, seed index).
static nlohmann::ordered_json peak_stress_study(double (*value)(double dx, int seed),
                                         bool (*reached)(double dx, int seed) = nullptr) {
  FailureScheme s;
  s.scheme = 4;
  for (double dx : {2.0, 1.0, 0.5}) {
    FailureLevel l;
    l.dx = dx * 1e-3;
    for (int k = 0; k < 3; ++k) {
      FailureValues v;
      v.peak_MPa = value(dx, k);
      v.peak_reached = !reached || reached(dx, k);
      l.seeds.push_back(static_cast<std::uint64_t>(k + 1));
      l.runs.push_back(v);
    }
    s.levels.push_back(l);
  }
  return failure_study_json({s}, false)[0]["quantities"][0];
}

// The verdict, from a quantity's document: objective needs a monotone sequence with the finest GCI
// below 10% and a last paired change not resolved beyond 10%. A quadratic approach to 60 is
// objective; a count that triples per halving (the paper's AE) is not, and says why; a sequence
// converging with the change over the last halving resolved at -20% is not either.
TEST(Convergence, ObjectivityVerdictNeedsASmallGciAndNoLargeResolvedChange) {
  auto study = [](double (*value)(double dx, int seed)) { return peak_stress_study(value); };
  const auto converging = study([](double dx, int k) { return 60 + 0.5 * dx * dx + 0.3 * (k - 1); });
  ObjectivityVerdict v = objectivity_verdict(converging);
  EXPECT_TRUE(v.objective) << v.why;
  EXPECT_EQ(converging["objectivity"]["objective"], true);
  const auto tripling = study([](double dx, int k) { return 100 / (dx * dx) * std::pow(3.0 / 4.0, std::log2(1 / dx)) + k; });
  v = objectivity_verdict(tripling);
  EXPECT_FALSE(v.objective);
  EXPECT_NE(v.why.find("diverging"), std::string::npos) << v.why;
  const auto slow = study([](double dx, int k) { return 60 + 40 * std::sqrt(dx) + 0.1 * k; });  // order 1/2: GCI large
  v = objectivity_verdict(slow);
  EXPECT_FALSE(v.objective);
  EXPECT_NE(v.why.find("GCI not below 10%"), std::string::npos) << v.why;
  const auto resolved = study([](double dx, int k) { return 100 - 40 * (dx == 0.5) - 5 * (dx == 1.0) + 0.1 * k; });
  v = objectivity_verdict(resolved);
  EXPECT_FALSE(v.objective);
  EXPECT_NE(v.why.find("resolved beyond 10%"), std::string::npos) << v.why;
}

// A run that never passed its peak gives only a lower bound of sigma_c: the converging sequence
// above is no longer objective when one finest run did not reach its peak, and the reason says where.
TEST(Convergence, APeakNotReachedIsNoValueOfTheObjectivityVerdict) {
  const auto q = peak_stress_study([](double dx, int k) { return 60 + 0.5 * dx * dx + 0.3 * (k - 1); },
                                   [](double dx, int k) { return !(dx == 0.5 && k == 2); });
  EXPECT_EQ(q["levels"][2]["peak_not_reached"], 1);
  EXPECT_FALSE(q["levels"][1].contains("peak_not_reached"));
  const ObjectivityVerdict v = objectivity_verdict(q);
  EXPECT_FALSE(v.objective);
  EXPECT_NE(v.why.find("the peak is not reached at dx = 0.5 mm (1 runs)"), std::string::npos) << v.why;
}

}  // namespace rocksph
