// Hand cases of the stress-drop map (SPEC.md §5). Stresses in MPa (the map is homogeneous).
#include "solver/stress_drop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "solver/params.hpp"

namespace rocksph {
namespace {

constexpr double deg_stress_drop = std::numbers::pi / 180.0;
// The paper's material with c = 30 MPa: the angles the closed forms read, and the Strength the map reads.
const double phi0 = 30.0 * deg_stress_drop, phi1 = 5.0 * deg_stress_drop, k1 = 1.0 / 1.8, k2 = 0.5;
const Strength paper_stress_drop{30.0, phi0, phi1, k1, k2};
// Rounded exactly as the map rounds them, so that equality tests are meaningful.
const double rt_stress_drop = 30.0 / std::tan(30.0 * deg_stress_drop), rt0 = k1 * rt_stress_drop, rt1 = k2 * rt0;

bool bit_equal_stress_drop(const Stress2& a, const Stress2& b) {
  return std::bit_cast<std::uint64_t>(a.sx) == std::bit_cast<std::uint64_t>(b.sx) &&
         std::bit_cast<std::uint64_t>(a.sy) == std::bit_cast<std::uint64_t>(b.sy) &&
         std::bit_cast<std::uint64_t>(a.txy) == std::bit_cast<std::uint64_t>(b.txy);
}

// Uniaxial σ1 (compression-positive, along y) just past the initial line; every strength here has
// φ0 = 30 degrees.
Stress2 uniaxial_at_failure(const Strength& m) {
  const double sigma1 = 2.0 * m.cohesion() * std::cos(phi0) / (1.0 - std::sin(phi0));
  Stress2 s{0.0, -sigma1, 0.0};
  while (stress_drop(s, m, FailureState::intact).event == FailureEvent::none)
    s.sy = std::nextafter(s.sy, -std::numeric_limits<double>::infinity());
  return s;
}

TEST(StressDrop, WorkedUniaxialCaseSpecNumbers) {
  const double c = paper_stress_drop.cohesion();
  const Stress2 in = uniaxial_at_failure(paper_stress_drop);
  EXPECT_NEAR(-in.sy / c, 3.464, 3.464e-3);  // SPEC.md §5, to its printed precision
  const DropResult r = stress_drop(in, paper_stress_drop, FailureState::intact);
  EXPECT_EQ(r.event, FailureEvent::shear);
  EXPECT_EQ(r.state, FailureState::shear);
  EXPECT_FALSE(r.capped);
  const Mohr after = mohr_of(r.stress);
  EXPECT_NEAR(after.sigma1() / c, 2.034, 2.034e-3);
  EXPECT_NEAR(after.sigma3() / c, 1.430, 1.430e-3);
  EXPECT_NEAR(after.centre / c, 1.732, 1.732e-3);
  EXPECT_NEAR(r.k, 0.1743, 0.1743e-3);
}

TEST(StressDrop, WorkedUniaxialCaseClosedForms) {
  const double c = paper_stress_drop.cohesion(), s0 = std::sin(phi0), s1 = std::sin(phi1);
  const double sigma1 = 2.0 * c * std::cos(phi0) / (1.0 - s0), centre = sigma1 / 2;
  const Stress2 in = uniaxial_at_failure(paper_stress_drop);
  EXPECT_NEAR(-in.sy, sigma1, 1e-12 * sigma1);  // the map's threshold is the closed form
  const DropResult r = stress_drop(in, paper_stress_drop, FailureState::intact);
  const double r1 = (rt_stress_drop + centre) * s1;  // Eq. 6
  const Mohr after = mohr_of(r.stress);
  EXPECT_NEAR(r.k, s1 / s0, 1e-12);
  EXPECT_NEAR(r.r0, centre, 1e-12 * sigma1);
  EXPECT_NEAR(r.r1, r1, 1e-12 * sigma1);
  EXPECT_NEAR(after.sigma1(), centre + r1, 1e-12 * sigma1);
  EXPECT_NEAR(after.sigma3(), centre - r1, 1e-12 * sigma1);
  EXPECT_NEAR(after.centre, centre, 1e-12 * sigma1);
  EXPECT_EQ(r.stress.txy, 0.0);
}

TEST(StressDrop, TensileFailureLandsOnResidualCutOff) {
  const DropResult r = stress_drop({-0.1 * rt_stress_drop, 0.6 * rt_stress_drop, 0.0}, paper_stress_drop, FailureState::intact);
  EXPECT_EQ(r.event, FailureEvent::tensile);
  EXPECT_EQ(r.state, FailureState::tensile);
  EXPECT_NEAR(mohr_of(r.stress).sigma3(), -rt1, 1e-12 * rt_stress_drop);
  EXPECT_NEAR(mohr_of(r.stress).centre, -0.25 * rt_stress_drop, 1e-12 * rt_stress_drop);
  EXPECT_NEAR(r.r1, -0.25 * rt_stress_drop + rt1, 1e-12 * rt_stress_drop);  // corrected Eq. 11: r1 = C + Rt1
}

TEST(StressDrop, TensileTakesPrecedenceOverShear) {
  // Uniaxial tension 0.7 Rt: σ3 = -0.7 Rt < -Rt0 and r0 = 0.35 Rt >= (Rt - 0.35 Rt) sinφ0 = 0.325 Rt.
  const DropResult r = stress_drop({0.0, 0.7 * rt_stress_drop, 0.0}, paper_stress_drop, FailureState::intact);
  EXPECT_EQ(r.event, FailureEvent::tensile);  // the AE event is tensile ...
  EXPECT_EQ(r.state, FailureState::shear);    // ... and steps 1-2 run in sequence: shear-failed too
  // Mean tension 0.35 Rt > Rt1 = 0.278 Rt: the residual radius is negative, so it is capped.
  EXPECT_TRUE(r.capped);
}

TEST(StressDrop, TensileAndShearInOneCallDropsOntoShearSurface) {
  // Strong compression plus tension: C = 0.5 Rt, r0 = 1.2 Rt: σ3 = -0.7 Rt < -Rt0; line 0.75 Rt.
  const Stress2 in{0.7 * rt_stress_drop, -1.7 * rt_stress_drop, 0.0};
  const DropResult r = stress_drop(in, paper_stress_drop, FailureState::intact);
  EXPECT_EQ(r.event, FailureEvent::tensile);
  EXPECT_EQ(r.state, FailureState::shear);
  EXPECT_FALSE(r.capped);
  EXPECT_NEAR(r.r1, yield_radius(FailureState::shear, 0.5 * rt_stress_drop, paper_stress_drop), 1e-12 * rt_stress_drop);
  const DropResult again = stress_drop(r.stress, paper_stress_drop, r.state);
  EXPECT_EQ(again.event, FailureEvent::none);
  EXPECT_EQ(again.state, FailureState::shear);
}

TEST(StressDrop, ModeChangeOfTensileFailedParticle) {
  const Stress2 in{0.0, -110.0, 0.0};  // C = r0 = 55 >= (Rt + 55) sinφ0 = 53.5
  const DropResult r = stress_drop(in, paper_stress_drop, FailureState::tensile);
  EXPECT_EQ(r.event, FailureEvent::mode_change);
  EXPECT_EQ(r.state, FailureState::shear);
  EXPECT_NEAR(r.r1, (rt_stress_drop + 55.0) * std::sin(phi1), 1e-12 * 110);
  EXPECT_NEAR(mohr_of(r.stress).radius, r.r1, 1e-12 * 110);
}

TEST(StressDrop, FailedParticleReturnsToResidualSurface) {
  // Shear-failed, C = 60, r0 = 20 > (Rt + 60) sinφ1 = 9.76: back to the residual line, no event.
  const Stress2 in{-40.0, -80.0, 0.0};
  const DropResult r = stress_drop(in, paper_stress_drop, FailureState::shear);
  EXPECT_EQ(r.event, FailureEvent::none);
  EXPECT_EQ(r.state, FailureState::shear);
  EXPECT_NEAR(mohr_of(r.stress).radius, (rt_stress_drop + 60.0) * std::sin(phi1), 1e-12 * 80);
  EXPECT_NEAR(mohr_of(r.stress).centre, 60.0, 1e-12 * 80);
  // Tensile-failed, C = -5, r0 = 20 > C + Rt1 = 9.43 (and below the line 23.5): back to the cut-off.
  const DropResult t = stress_drop({25.0, -15.0, 0.0}, paper_stress_drop, FailureState::tensile);
  EXPECT_EQ(t.event, FailureEvent::none);
  EXPECT_EQ(t.state, FailureState::tensile);
  EXPECT_NEAR(mohr_of(t.stress).sigma3(), -rt1, 1e-12 * 25);
}

TEST(StressDrop, EdgeCapAndItsCounts) {
  // Three failed particles under growing mean tension; count cap applications and distinct particles.
  Stress2 s[3] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {-115.0, -115.0, 0.0}};
  FailureState st[3] = {FailureState::tensile, FailureState::shear, FailureState::shear};
  int applications = 0;
  bool ever[3] = {false, false, false};
  for (int step = 0; step < 5; ++step) {
    for (int i = 0; i < 3; ++i) {
      Stress2 loaded{s[i].sx + 2 * rt1, s[i].sy + 2 * rt1, s[i].txy + 0.5};  // pull on both axes
      const DropResult r = stress_drop(loaded, paper_stress_drop, st[i]);
      if (r.capped) {
        ++applications;
        ever[i] = true;
        EXPECT_EQ(r.stress.sx, rt1);
        EXPECT_EQ(r.stress.sy, rt1);
        EXPECT_EQ(r.stress.txy, 0.0);
        EXPECT_EQ(r.k, 0.0);
        EXPECT_EQ(r.r1, 0.0);
        EXPECT_EQ(r.event, FailureEvent::none);
      }
      s[i] = r.stress;
      st[i] = r.state;
    }
  }
  // Particles 0 and 1: capped every step (each pull puts the mean tension at >= 2 Rt1 > Rt1).
  // Particle 2 starts at C = 115 and loses 2 Rt1 = 28.9 per step: C = -0.5 after four pulls (still
  // inside, r0 = 2 < 4.5), C = -29.3 < -Rt1 after the fifth: capped once.
  EXPECT_EQ(applications, 5 + 5 + 1);
  EXPECT_EQ(ever[0] + ever[1] + ever[2], 3);
  // The capped stress is a fixed point: on the surface, R(-Rt1) = 0 = r0, not capped again.
  const DropResult again = stress_drop({rt1, rt1, 0.0}, paper_stress_drop, FailureState::tensile);
  EXPECT_FALSE(again.capped);
  EXPECT_TRUE(bit_equal_stress_drop(again.stress, {rt1, rt1, 0.0}));
  EXPECT_EQ(yield_radius(FailureState::tensile, -rt1, paper_stress_drop), 0.0);
  EXPECT_EQ(yield_radius(FailureState::shear, -rt1, paper_stress_drop), 0.0);
}

TEST(StressDrop, IntactInMeanTensionFailsInTensionAndIsCapped) {
  const DropResult r = stress_drop({40.0, 40.0, 0.0}, paper_stress_drop, FailureState::intact);  // C = -40 < -Rt0
  EXPECT_EQ(r.event, FailureEvent::tensile);
  EXPECT_TRUE(r.capped);
  EXPECT_EQ(r.r0, 0.0);
}

TEST(StressDrop, CapAtTheApexIsShearFailedWhenK1K2AreOne) {
  // k1 = k2 = 1: Rt1 = Rt, the cap point is the apex, on the initial line. A tensile particle is
  // capped only beyond the apex, where the initial line is negative: it is shear-failed in the same
  // call (mode change), so that a second application changes nothing.
  const Strength m{30.0, 30.0 * deg_stress_drop, 5.0 * deg_stress_drop, 1.0, 1.0};
  const DropResult r = stress_drop({2 * rt_stress_drop, 2 * rt_stress_drop, 0.0}, m, FailureState::tensile);
  EXPECT_TRUE(r.capped);
  EXPECT_EQ(r.state, FailureState::shear);
  EXPECT_EQ(r.event, FailureEvent::mode_change);
  const DropResult again = stress_drop(r.stress, m, r.state);
  EXPECT_TRUE(bit_equal_stress_drop(again.stress, r.stress));
  EXPECT_EQ(again.event, FailureEvent::none);
  EXPECT_EQ(again.state, FailureState::shear);
}

TEST(StressDrop, ZeroRadiusNeverDivides) {
  for (FailureState st : {FailureState::intact, FailureState::tensile, FailureState::shear}) {
    const DropResult r = stress_drop({-50.0, -50.0, 0.0}, paper_stress_drop, st);  // hydrostatic compression
    EXPECT_EQ(r.r0, 0.0);
    EXPECT_EQ(r.k, 1.0);
    EXPECT_EQ(r.r1, 0.0);
    EXPECT_EQ(r.event, FailureEvent::none);
    EXPECT_TRUE(bit_equal_stress_drop(r.stress, {-50.0, -50.0, 0.0}));
  }
  const DropResult t = stress_drop({30.0, 30.0, 0.0}, paper_stress_drop, FailureState::shear);  // beyond Rt1
  EXPECT_TRUE(t.capped);
  EXPECT_TRUE(std::isfinite(t.k) && std::isfinite(t.r1));
}

TEST(StressDrop, InsideIsBitUntouched) {
  // C = 40.1, r0 = 28.0: inside the intact (46.0) and tensile (46.0) radii; a small circle for shear.
  const Stress2 wide{-12.345678901234567, -67.89012345678901, 3.3333333333333335};
  const Stress2 small{-40.1, -42.3, 0.7};  // C = 41.2, r0 = 1.3 < (Rt + C) sin(phi1) = 8.1
  for (auto [in, st] : {std::pair{wide, FailureState::intact}, {wide, FailureState::tensile},
                        {small, FailureState::shear}}) {
    const DropResult r = stress_drop(in, paper_stress_drop, st);
    EXPECT_TRUE(bit_equal_stress_drop(r.stress, in));
    EXPECT_EQ(r.k, 1.0);
    EXPECT_EQ(r.r1, r.r0);
    EXPECT_EQ(r.event, FailureEvent::none);
    EXPECT_EQ(r.state, st);
    EXPECT_FALSE(r.capped);
  }
}

// Exactly on the tension cut-off (sigma3 + Rt0 = 0 to the bit, evaluated as C + Rt0 = r0) an
// intact particle stays intact and untouched: the criterion is strict (SPEC.md §5, "sigma3 + Rt0 <
// 0"), and the intact radius there is C + Rt0 = r0. One ulp further out it fails in tension.
TEST(StressDrop, ExactlyOnTheTensionCutOffStaysIntact) {
  const double centre = -10.0;  // mean in-plane tension 10 MPa: sx = sy = 10, C = -0.5 (sx + sy) exactly
  const double on = centre + rt0;  // 18.87 MPa, below the initial line (Rt + C) sin(phi0) = 20.98
  const Stress2 at{10.0, 10.0, on};
  const Mohr mc = mohr_of(at);
  ASSERT_EQ(mc.centre, centre);
  ASSERT_EQ(mc.radius, on);  // sqrt(t^2) = |t| in IEEE arithmetic
  ASSERT_LT(on, (rt_stress_drop + centre) * std::sin(phi0));
  const DropResult r = stress_drop(at, paper_stress_drop, FailureState::intact);
  EXPECT_EQ(r.event, FailureEvent::none);
  EXPECT_EQ(r.state, FailureState::intact);
  EXPECT_TRUE(bit_equal_stress_drop(r.stress, at));
  EXPECT_EQ(r.k, 1.0);
  const Stress2 beyond{10.0, 10.0, std::nextafter(on, 100.0)};
  const DropResult t = stress_drop(beyond, paper_stress_drop, FailureState::intact);
  EXPECT_EQ(t.event, FailureEvent::tensile);
  EXPECT_EQ(t.state, FailureState::tensile);
  EXPECT_NEAR(mohr_of(t.stress).radius, centre + rt1, 1e-12);  // onto the residual cut-off
}

// Exactly on the initial line (r0 = (Rt + C) sin(phi0) to the bit, below the cut-offs): an intact
// particle fails in shear and a tensile-failed one changes mode (SPEC.md §5: "r0 >= the line").
TEST(StressDrop, ExactlyOnTheInitialLineFailsInShear) {
  const double centre = 40.0;                           // compression 40 MPa: sx = sy = -40
  const double line = (rt_stress_drop + centre) * std::sin(phi0);  // 45.98, below C + Rt1 = 54.43
  const Stress2 at{-40.0, -40.0, line};
  ASSERT_EQ(mohr_of(at).centre, centre);
  ASSERT_EQ(mohr_of(at).radius, line);
  ASSERT_LT(line, centre + rt1);
  const DropResult intact = stress_drop(at, paper_stress_drop, FailureState::intact);
  EXPECT_EQ(intact.event, FailureEvent::shear);
  EXPECT_EQ(intact.state, FailureState::shear);
  const DropResult tensile = stress_drop(at, paper_stress_drop, FailureState::tensile);
  EXPECT_EQ(tensile.event, FailureEvent::mode_change);
  EXPECT_EQ(tensile.state, FailureState::shear);
  EXPECT_NEAR(mohr_of(tensile.stress).radius, (rt_stress_drop + centre) * std::sin(phi1), 1e-12);
  const Stress2 inside{-40.0, -40.0, std::nextafter(line, 0.0)};
  EXPECT_EQ(stress_drop(inside, paper_stress_drop, FailureState::intact).event, FailureEvent::none);
  EXPECT_EQ(stress_drop(inside, paper_stress_drop, FailureState::tensile).event, FailureEvent::none);
}

// A shear-failed particle whose target radius is exactly 0 (C = -Rt1: the residual cut-off's apex)
// is scaled to k = 0, not capped: the cap is for a target below 0 (SPEC.md §5.5).
TEST(StressDrop, TargetExactlyZeroIsNotCapped) {
  const double centre = -rt1;  // mean in-plane tension Rt1
  const Stress2 at{rt1, rt1, 0.5};  // r0 = 0.5
  ASSERT_EQ(mohr_of(at).centre, centre);
  ASSERT_EQ(yield_radius(FailureState::shear, centre, paper_stress_drop), 0.0);
  const DropResult r = stress_drop(at, paper_stress_drop, FailureState::shear);
  EXPECT_FALSE(r.capped);
  EXPECT_EQ(r.k, 0.0);
  EXPECT_EQ(r.r1, 0.0);
  const double more = std::nextafter(rt1, 100.0);  // C one ulp below -Rt1: the target is negative
  const Stress2 beyond{more, more, 0.5};
  EXPECT_TRUE(stress_drop(beyond, paper_stress_drop, FailureState::shear).capped);
}

TEST(StressDrop, KClampsToOneWhenNewRadiusIsNotSmaller) {
  // φ1 = φ0 and a circle exactly on the initial line (cut-off not binding): the particle fails
  // (AE event, state shear) but its shear radius equals r0, so the stress is untouched.
  const Strength m{30.0, 30.0 * deg_stress_drop, 30.0 * deg_stress_drop, 1.0 / 1.8, 0.5};
  // Search the uniaxial states near the closed form for one whose rounded r0 equals the rounded
  // line exactly (each ulp of σy moves r0 by about twice what it moves the line, so one is near).
  Stress2 in = uniaxial_at_failure(m);
  bool found = false;
  for (int i = 0; i < 4000 && !found; ++i) {
    const Mohr mc = mohr_of(in);
    found = mc.radius == yield_radius(FailureState::shear, mc.centre, m);
    if (!found) in.sy = std::nextafter(in.sy, i < 2000 ? 0.0 : -1e9);
    if (i == 1999) in = uniaxial_at_failure(m);
  }
  ASSERT_TRUE(found) << "no uniaxial state exactly on the line within 2000 ulps";
  const DropResult r = stress_drop(in, m, FailureState::intact);
  EXPECT_EQ(r.event, FailureEvent::shear);
  EXPECT_EQ(r.state, FailureState::shear);
  EXPECT_EQ(r.k, 1.0);
  EXPECT_TRUE(bit_equal_stress_drop(r.stress, in));
}

template <class F>
void expect_field_stress_drop(F&& call, const char* field) {
  try {
    call();
    ADD_FAILURE() << "accepted bad " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, field);
  }
}

void expect_stress_field(const Stress2& s, const char* field) {
  expect_field_stress_drop([&] { stress_drop(s, paper_stress_drop, FailureState::intact); }, field);
}

void expect_strength_field(double c, double p0, double p1, double r1, double r2, const char* field) {
  expect_field_stress_drop([&] { Strength(c, p0, p1, r1, r2); }, field);
}

TEST(StressDrop, InvalidInputNamesTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const Stress2 ok{-1.0, -2.0, 0.5};
  expect_stress_field({nan, -2.0, 0.5}, "sx");
  expect_stress_field({-1.0, inf, 0.5}, "sy");
  expect_stress_field({-1.0, -2.0, -inf}, "txy");
  expect_stress_field({1e300, -2.0, 0.5}, "sx");
  for (double c : {0.0, -1.0, nan, inf}) expect_strength_field(c, phi0, phi1, k1, k2, "c");
  for (double p : {0.0, -0.1, std::numbers::pi / 2, 2.0, nan})
    expect_strength_field(30.0, p, std::min(phi1, 0.01), k1, k2, "phi0");
  for (double p : {0.0, -0.1, 31.0 * deg_stress_drop, nan}) expect_strength_field(30.0, phi0, p, k1, k2, "phi1");
  for (double k : {0.0, -0.5, 1.0000001, nan}) {
    expect_strength_field(30.0, phi0, phi1, k, k2, "k1");
    expect_strength_field(30.0, phi0, phi1, k1, k, "k2");
  }
  // Two bad strength fields: the first in the order c, phi0, phi1, k1, k2 is named.
  expect_strength_field(-1.0, 2.0, phi1, k1, k2, "c");
  expect_strength_field(30.0, phi0, nan, 0.0, k2, "phi1");
  expect_strength_field(30.0, phi0, phi1, 2.0, 0.0, "k1");
  EXPECT_NO_THROW(stress_drop(ok, Strength(30.0, phi0, phi0, 1.0, 1.0), FailureState::intact));
  EXPECT_NO_THROW(stress_drop(ok, paper_stress_drop, FailureState::intact));
}

// The map reads the friction only as the trigonometry the Strength took, once, of its angles: the
// same doubles the solver used when it took them itself, so the goldens did not move.
TEST(StressDrop, StrengthCarriesTheTrigonometryOfItsAngles) {
  for (const double degrees : {30.0, 5.0, 17.3, 44.999, 89.9}) {
    const double a = degrees * deg_stress_drop;
    const Strength m(12.5, a, a, 0.25, 0.75);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(m.tan_phi0()), std::bit_cast<std::uint64_t>(std::tan(a)));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(m.sin_phi0()), std::bit_cast<std::uint64_t>(std::sin(a)));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(m.sin_phi1()), std::bit_cast<std::uint64_t>(std::sin(a)));
    EXPECT_EQ(m.cohesion(), 12.5);
    EXPECT_EQ(m.k1(), 0.25);
    EXPECT_EQ(m.k2(), 0.75);
  }
  EXPECT_EQ(paper_stress_drop.sin_phi1(), std::sin(phi1));
  EXPECT_NE(paper_stress_drop.sin_phi0(), paper_stress_drop.sin_phi1());
}

// The solver's per-particle strength: another cohesion, everything else as it was, and the map on
// it equals the map on a Strength built with that cohesion from the start.
TEST(StressDrop, WithCohesionChangesOnlyTheCohesion) {
  const Strength twice = paper_stress_drop.with_cohesion(60.0), direct(60.0, phi0, phi1, k1, k2);
  EXPECT_EQ(twice.cohesion(), 60.0);
  EXPECT_EQ(paper_stress_drop.cohesion(), 30.0);
  EXPECT_EQ(twice.tan_phi0(), paper_stress_drop.tan_phi0());
  EXPECT_EQ(twice.sin_phi0(), paper_stress_drop.sin_phi0());
  EXPECT_EQ(twice.sin_phi1(), paper_stress_drop.sin_phi1());
  EXPECT_EQ(twice.k1(), paper_stress_drop.k1());
  EXPECT_EQ(twice.k2(), paper_stress_drop.k2());
  // C = 130, r0 = 120.1 > (Rt + C) sin φ0 = 116.96 at c = 60 MPa: a shear failure when intact.
  const Stress2 in{-10.0, -250.0, 5.0};
  EXPECT_EQ(stress_drop(in, twice, FailureState::intact).event, FailureEvent::shear);
  EXPECT_EQ(stress_drop(in, paper_stress_drop, FailureState::intact).event, FailureEvent::shear);
  for (FailureState st : {FailureState::intact, FailureState::tensile, FailureState::shear}) {
    const DropResult a = stress_drop(in, twice, st), b = stress_drop(in, direct, st);
    EXPECT_TRUE(bit_equal_stress_drop(a.stress, b.stress));
    EXPECT_EQ(a.state, b.state);
    EXPECT_EQ(a.event, b.event);
  }
}

TEST(StressDrop, StateNames) {
  for (FailureState s : {FailureState::intact, FailureState::tensile, FailureState::shear})
    EXPECT_EQ(parse_failure_state(to_string(s)), s);
  EXPECT_EQ(to_string(FailureEvent::none), "none");
  EXPECT_EQ(to_string(FailureEvent::mode_change), "mode_change");
  try {
    parse_failure_state("Shear");
    FAIL() << "accepted 'Shear'";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "state");
  }
}

TEST(StressDrop, MohrConvention) {
  const Mohr m = mohr_of({10.0, -30.0, 0.0});  // tension 10 on x, compression 30 on y
  EXPECT_EQ(m.centre, 10.0);
  EXPECT_EQ(m.radius, 20.0);
  EXPECT_EQ(m.sigma1(), 30.0);   // compression-positive major
  EXPECT_EQ(m.sigma3(), -10.0);  // the tension
}

}  // namespace
}  // namespace rocksph
