// The crack band (solver/rule_crack_band.cpp): the paper's map on the strength scaled by
// sqrt(band_h / h). What it must do: be the paper's rule bit for bit where h is band_h (the
// paper's lattice), and release per unit crack length, energy density times h, the same energy at
// every h: (w(λσ) − w(λσ')) h = (w(σ) − w(σ')) band_h, σ' the paper's drop of σ.
#include "solver/rule_crack_band.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "refused_field.hpp"
#include "rule_generators.hpp"
#include "solver/energy.hpp"

namespace rocksph {
namespace {

using namespace rule_gen;

RunParams at(double dx, double h_over_dx) {
  RunParams p;
  p.material.rule = parse_failure_rule("crack_band");
  p.geometry.dx = dx;
  p.geometry.h_over_dx = h_over_dx;
  return p;
}

TEST(RuleCrackBand, TheScaleIsTheSquareRootOfBandHOverH) {
  EXPECT_EQ(crack_band_scale(at(1e-3, 1.2)), 1.0);          // the paper's lattice: exactly 1
  EXPECT_EQ(crack_band_scale(at(0.5e-3, 2.4)), 1.0);        // h = 1.2 mm on the fixed-h path
  EXPECT_DOUBLE_EQ(crack_band_scale(at(0.5e-3, 1.2)), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(crack_band_scale(at(2e-3, 1.2)), std::sqrt(0.5));
  RunParams p = at(1e-3, 1.2);
  p.material.band_h = 4.8e-3;
  EXPECT_DOUBLE_EQ(crack_band_scale(p), 2.0);
}

// rocksph drop builds the rule from its options unvalidated: a bad length is named, not a NaN.
TEST(RuleCrackBand, ABadLengthIsNamed) {
  RunParams p = at(1e-3, 1.2);
  p.material.band_h = -1e-3;
  EXPECT_EQ(refused_field([&] { crack_band_scale(p); }), "material.band_h");
  p = at(0.0, 1.2);
  EXPECT_EQ(refused_field([&] { crack_band_rule().make(p); }), "geometry.dx");
  p = at(1e-3, std::nan(""));
  EXPECT_EQ(refused_field([&] { crack_band_rule().make(p); }), "geometry.h_over_dx");
}

RC_GTEST_PROP(RuleCrackBand, AtBandHItIsThePaperMapBitForBit, ()) {
  const Strength m = any_strength();
  const FailureState st = any_state();
  const Stress2 s = any_stress(m);
  const DropResult a = crack_band_rule().make(at(1e-3, 1.2))->drop(s, m, st), b = stress_drop_unchecked(s, m, st);
  RC_ASSERT(bit_equal(a.stress, b.stress));
  RC_ASSERT(a.state == b.state && a.event == b.event && a.capped == b.capped && bit_equal(a.k, b.k));
}

// The crack band's point: the energy released per unit crack length (the density times the band's
// width h) is the paper's at band_h, for a stress scaled as the strength is, at any h.
RC_GTEST_PROP(RuleCrackBand, TheEnergyPerUnitCrackLengthIsTheSameAtEveryH, ()) {
  const Strength m = any_strength();
  const FailureState st = any_state();
  const Stress2 s = any_stress(m);
  const double dx = 1e-3 * std::ldexp(1.0, *rc::gen::inRange(-3, 3)), h_over_dx = 1.2 * std::ldexp(1.0, *rc::gen::inRange(0, 3));
  const RunParams p = at(dx, h_over_dx);
  const double lambda = crack_band_scale(p), h = h_over_dx * dx;
  const Stress2 scaled{lambda * s.sx, lambda * s.sy, lambda * s.txy};
  const DropResult band = crack_band_rule().make(p)->drop(scaled, m, st), paper = stress_drop_unchecked(s, m, st);
  RC_ASSERT(band.state == paper.state && band.event == paper.event);
  const double E = p.material.youngs, nu = p.material.poisson;
  const double per_length_band = released_energy(scaled, band.stress, E, nu, 1.0) * h;
  const double per_length_paper = released_energy(s, paper.stress, E, nu, 1.0) * p.material.band_h;
  // The energy is a difference of two densities of size w(σ) band_h: compare to that size.
  const double size = elastic_energy_density(s, E, nu) * p.material.band_h + 1e-300;
  RC_ASSERT(std::abs(per_length_band - per_length_paper) <= 1e-9 * size);
}

// A worked case: uniaxial compression at the onset of shear on the intact line, c = 30 MPa. The
// paper's onset is σ1 = 2c cos φ0 / (1 − sin φ0) = 103.92 MPa; at h = band_h / 2 the crack band's
// strength is sqrt(2) times higher, so the paper's onset stress is inside it and nothing happens,
// and sqrt(2) times that stress fails in shear.
TEST(RuleCrackBand, UniaxialOnsetRisesBySqrtTwoAtHalfTheBand) {
  const RunParams p = at(0.5e-3, 1.2);
  const Strength m = particle_strength(p.material, 30e6);
  const double onset = 2 * 30e6 * std::cos(M_PI / 6) / (1 - std::sin(M_PI / 6));
  const auto rule = crack_band_rule().make(p);
  const Stress2 just_beyond{0, -onset * 1.01, 0};
  EXPECT_EQ(stress_drop_unchecked(just_beyond, m, FailureState::intact).event, FailureEvent::shear);
  EXPECT_EQ(rule->drop(just_beyond, m, FailureState::intact).event, FailureEvent::none);
  const Stress2 scaled_beyond{0, -std::sqrt(2.0) * onset * 1.01, 0};
  EXPECT_EQ(rule->drop(scaled_beyond, m, FailureState::intact).event, FailureEvent::shear);
}

}  // namespace
}  // namespace rocksph
