#include "solver/sph.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "solver/fingerprint.hpp"
#include "solver/run.hpp"
#include "solver/specimen.hpp"

namespace rocksph {

namespace {
RunParams small_failure_run() {
  RunParams p;
  p.geometry.width = 12e-3;
  p.geometry.height = 24e-3;
  p.numerics.steps = 1500;
  p.loading.platen_velocity = 2.0;  // ten times the paper's, to fail particles within the short run
  p.heterogeneity.weibull_m = 2.5;
  return p;
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}
}  // namespace

TEST(Sph, BitIdenticalOnOneAndTwoThreads) {
  const RunParams p = small_failure_run();
  const RunResult one = run_specimen(p, 1), two = run_specimen(p, 2);
  ASSERT_GT(one.summary.ae_total, 0) << "the test must exercise the failure map";
  const Particles &a = one.final_state, &b = two.final_state;
  for (auto field : {&Particles::x, &Particles::y, &Particles::vx, &Particles::vy, &Particles::rho, &Particles::sxx,
                     &Particles::syy, &Particles::sxy})
    EXPECT_TRUE(same_bytes(a.*field, b.*field));
  EXPECT_TRUE(same_bytes(a.state, b.state));
  EXPECT_TRUE(same_bytes(a.fail_step, b.fail_step));
  EXPECT_EQ(one.summary.fingerprint, two.summary.fingerprint);
  EXPECT_EQ(one.events.size(), two.events.size());
}

// The skin only decides how many candidates beyond the support the list carries; those add exact
// zeros, and the list is sorted by partner, so any skin gives the same bits (the default is chosen
// for speed on that basis). The small skin must rebuild during the run for this to test anything.
TEST(Sph, SkinChangesNoBit) {
  RunParams p = small_failure_run();
  std::uint64_t reference = 0;
  for (double skin : {1.0, 0.5, 0.4}) {
    p.geometry.skin_over_dx = skin;
    SphSolver solver(p, make_specimen(p), BoundaryConfig{}, 2);
    StepEvents ev;
    long events = 0;
    for (int k = 0; k < p.numerics.steps; ++k) solver.step(ev), events += static_cast<long>(ev.ae_particles.size());
    ASSERT_GT(events, 0) << "the test must exercise the failure map";
    if (skin == 0.4) {
      EXPECT_GE(solver.rebuilds(), 2) << "skin 0.4 dx";
    }
    if (skin == 1.0) reference = fingerprint(solver.particles());
    EXPECT_EQ(fingerprint(solver.particles()), reference) << "skin " << skin << " dx, " << solver.rebuilds() << " rebuilds";
  }
}

TEST(Sph, FingerprintSeesOneBit) {
  const Particles p = make_specimen(small_failure_run());
  Particles q = p;
  q.sxx[7] = std::nextafter(q.sxx[7], 1.0);
  EXPECT_NE(fingerprint(p), fingerprint(q));
  EXPECT_EQ(fingerprint_hex(0x1234abcdull), "000000001234abcd");
}

TEST(Sph, RestStaysAtRest) {
  // No load, no stress: nothing moves (the mirror boundaries add no spurious force).
  RunParams p = small_failure_run();
  p.loading.platen_velocity = 0;
  p.numerics.steps = 200;
  const RunResult r = run_specimen(p, 1);
  for (std::size_t i = 0; i < r.final_state.size(); ++i) {
    ASSERT_EQ(r.final_state.vx[i], 0.0);
    ASSERT_EQ(r.final_state.vy[i], 0.0);
    ASSERT_EQ(r.final_state.syy[i], 0.0);
  }
}

TEST(Sph, UniformCompressionOfTheLatticeGivesTheLatticeFactor) {
  // A linear velocity field v_y = -e y with mirrored ghosts: the SPH strain rate of every particle
  // not at a lateral face is 0.9452 e (SPEC.md §4), and exactly e with the gradient correction.
  for (bool corrected : {false, true}) {
    RunParams p = small_failure_run();
    p.material.failure = false;
    p.numerics.gradient_correction = corrected;
    Particles part = make_specimen(p);
    const double e = 1.0;  // 1/s
    const double v = e * p.geometry.height;
    p.loading.platen_velocity = v;
    for (std::size_t i = 0; i < part.size(); ++i) part.vy[i] = -e * part.y[i];
    // Solver at v(n-1/2) = field; one step's stress increment is dt * (lambda+2G) * strain rate.
    SphSolver s(p, part, BoundaryConfig{}, 1);
    StepEvents ev;
    s.step(ev);
    const Elastic el(p.material);
    const Particles& q = s.particles();
    const std::size_t i = static_cast<std::size_t>(q.ny / 2) * q.nx + q.nx / 2;
    const double rate = -q.syy[i] / ((el.lambda + 2 * el.shear) * p.numerics.dt);
    EXPECT_NEAR(rate / e, corrected ? 1.0 : 0.9452, 2e-3) << (corrected ? "corrected" : "plain");
  }
}

// Continuity (SPEC.md §3): d rho/dt = -rho div v. Under the compression above an interior particle's
// SPH divergence is -0.9452 e, so its density rises by rho0 0.9452 e dt in the one step.
// The solver takes the friction's trigonometry once, through the checked Strength: parameters that
// never went through validate() cannot reach the map with an angle it refuses.
TEST(Sph, AStrengthTheMapRefusesIsRefusedByTheSolver) {
  const RunParams ok = small_failure_run();
  const Particles part = make_specimen(ok);
  EXPECT_NO_THROW(SphSolver(ok, part, BoundaryConfig{}, 1));
  const auto field_of = [&](RunParams p) {
    try {
      SphSolver s(p, part, BoundaryConfig{}, 1);
    } catch (const InputError& e) {
      return e.field;
    }
    return std::string("accepted");
  };
  RunParams p = ok;
  p.material.phi1_deg = 40.0;  // above phi0 = 30
  EXPECT_EQ(field_of(p), "phi1");
  p = ok;
  p.material.phi0_deg = 90.0;
  EXPECT_EQ(field_of(p), "phi0");
  p = ok;
  p.material.k2 = 0.0;
  EXPECT_EQ(field_of(p), "k2");
}

TEST(Sph, CompressionRaisesTheDensityByTheContinuityEquation) {
  RunParams p = small_failure_run();
  p.material.failure = false;
  Particles part = make_specimen(p);
  const double e = 1.0;  // 1/s
  p.loading.platen_velocity = e * p.geometry.height;
  for (std::size_t i = 0; i < part.size(); ++i) part.vy[i] = -e * part.y[i];
  SphSolver s(p, part, BoundaryConfig{}, 1);
  StepEvents ev;
  s.step(ev);
  const Particles& q = s.particles();
  const std::size_t i = static_cast<std::size_t>(q.ny / 2) * q.nx + q.nx / 2;
  const double rho0 = p.material.density;
  EXPECT_NEAR((q.rho[i] - rho0) / (rho0 * e * p.numerics.dt), 0.9452, 2e-3);
}

// Each AE event carries the mode the particle failed in: a particle whose final state is tensile
// failed once, in tension (a later shear failure would have made it shear-failed), and a particle
// whose first event was in shear ends shear-failed (shear is the last state).
TEST(Sph, AeEventsCarryTheModeOfTheFailure) {
  const RunResult r = run_specimen(small_failure_run(), 1);
  ASSERT_GT(r.summary.failed_tensile, 0) << "the test needs tensile failures";
  ASSERT_GT(r.summary.failed_shear, 0) << "and shear failures";
  std::vector<int> first(r.final_state.size(), -1);
  for (const AeRecord& a : r.events)
    if (first[static_cast<std::size_t>(a.particle)] < 0) first[static_cast<std::size_t>(a.particle)] = static_cast<int>(a.mode);
  for (std::size_t i = 0; i < first.size(); ++i) {
    if (r.final_state.state[i] == FailureState::tensile) {
      EXPECT_EQ(first[i], static_cast<int>(FailureState::tensile)) << i;
    }
    if (first[i] == static_cast<int>(FailureState::shear)) {
      EXPECT_EQ(r.final_state.state[i], FailureState::shear) << i;
    }
  }
}

// Simple shear v = e (y, x): the strain rate e_xy = 0.9452 e at an interior particle (the lattice
// factor), so one step gives sxy = 2 G e_xy dt, and sxx, syy stay 0 (no normal strain rate).
TEST(Sph, PureShearGivesTheShearModulus) {
  RunParams p = small_failure_run();
  p.material.failure = false;
  p.loading.platen_velocity = 0;
  Particles part = make_specimen(p);
  const double e = 1.0;  // 1/s
  const double xc = 0.5 * p.geometry.width, yc = 0.5 * p.geometry.height;
  for (std::size_t i = 0; i < part.size(); ++i) part.vx[i] = e * (part.y[i] - yc), part.vy[i] = e * (part.x[i] - xc);
  SphSolver s(p, part, BoundaryConfig{}, 1);
  StepEvents ev;
  s.step(ev);
  const Elastic el(p.material);
  const Particles& q = s.particles();
  const std::size_t i = static_cast<std::size_t>(q.ny / 2) * q.nx + q.nx / 2;
  EXPECT_NEAR(q.sxy[i] / (2 * el.shear * 0.9452 * e * p.numerics.dt), 1.0, 2e-3);
  EXPECT_NEAR(q.sxx[i], 0.0, 1e-6 * std::abs(q.sxy[i]));
  EXPECT_NEAR(q.syy[i], 0.0, 1e-6 * std::abs(q.sxy[i]));
}

// The first step is a half kick (SPEC.md §3: v(1/2) = v(0) + dt/2 a(0)), and the stress divergence
// has the lattice factor with the right sign for every component: from rest under sxx = sxy =
// g (x - xc), an interior particle has a = 0.9452 g / rho in x (d sxx / dx) and in y (d sxy / dx),
// so x(1) - x(0) = dt^2 a / 2 in both.
TEST(Sph, FirstStepIsAHalfKickOfTheStressDivergence) {
  RunParams p = small_failure_run();
  p.material.failure = false;
  p.loading.platen_velocity = 0;
  Particles part = make_specimen(p);
  const double g = 1e9;  // Pa/m: 1 MPa per mm
  const double xc = 0.5 * p.geometry.width;
  for (std::size_t i = 0; i < part.size(); ++i) part.sxx[i] = part.sxy[i] = g * (part.x[i] - xc);
  SphSolver s(p, part, BoundaryConfig{}, 1);
  StepEvents ev;
  s.step(ev);
  const Particles& q = s.particles();
  const std::size_t i = static_cast<std::size_t>(q.ny / 2) * q.nx + q.nx / 2;
  const double dt = p.numerics.dt, a = 0.9452 * g / p.material.density;
  EXPECT_NEAR((q.x[i] - part.x[i]) / (0.5 * dt * dt * a), 1.0, 2e-3);
  EXPECT_NEAR((q.y[i] - part.y[i]) / (0.5 * dt * dt * a), 1.0, 2e-3);
  EXPECT_NEAR(q.vx[i] / (0.5 * dt * a), 1.0, 2e-3);
}

// The artificial viscosity acts on approaching pairs only (SPEC.md §3): under a uniform expansion
// without walls every pair separates, and alpha = beta = 1 gives the same bits as alpha = beta = 0;
// under compression it does not.
TEST(Sph, ViscosityActsOnApproachingPairsOnly) {
  RunParams p = small_failure_run();
  p.material.failure = false;
  p.loading.platen_velocity = 0;
  const double xc = 0.5 * p.geometry.width, yc = 0.5 * p.geometry.height;
  for (double e : {1.0, -1.0}) {  // 1/s: expansion, then compression
    Particles part = make_specimen(p);
    for (std::size_t i = 0; i < part.size(); ++i) part.vx[i] = e * (part.x[i] - xc), part.vy[i] = e * (part.y[i] - yc);
    auto run = [&](double av) {
      RunParams q = p;
      q.numerics.av_alpha = q.numerics.av_beta = av;
      SphSolver s(q, part, BoundaryConfig{false, false, false}, 1);
      StepEvents ev;
      for (int k = 0; k < 3; ++k) s.step(ev);
      return s.particles();
    };
    const Particles with = run(1.0), without = run(0.0);
    if (e > 0) {
      EXPECT_TRUE(same_bytes(with.vx, without.vx) && same_bytes(with.vy, without.vy)) << "expansion";
    } else {
      EXPECT_FALSE(same_bytes(with.vx, without.vx)) << "compression";
      // Viscosity resists the approach: the corner particle (0, 0) moves inward less with it.
      EXPECT_LT(with.vx[0], without.vx[0]);
    }
  }
}

// The Jaumann terms (numerics.jaumann, off by default): a rigid rotation v = omega x (r - r_c) of a
// uniformly pre-stressed specimen has no strain rate, only the spin Omega_xy = (dvx/dy - dvy/dx)/2 =
// -omega, which the SPH gradient sees times the lattice factor 0.9452 (SPEC.md §4). One step with
// the terms on minus one with them off is then exactly the objective-rate correction at an interior
// particle: d sxx = 2 sxy w dt, d syy = -2 sxy w dt, d sxy = w (syy - sxx) dt, w = -0.9452 omega.
TEST(Sph, JaumannTermsRotateTheStress) {
  RunParams p = small_failure_run();
  p.material.failure = false;
  p.loading.platen_velocity = 0;
  const double omega = 100.0, s0xx = -1e6, s0yy = -0.2e6, s0xy = 0.3e6;  // rad/s, Pa
  Particles part = make_specimen(p);
  const double xc = 0.5 * p.geometry.width, yc = 0.5 * p.geometry.height;
  for (std::size_t i = 0; i < part.size(); ++i) {
    part.vx[i] = -omega * (part.y[i] - yc), part.vy[i] = omega * (part.x[i] - xc);
    part.sxx[i] = s0xx, part.syy[i] = s0yy, part.sxy[i] = s0xy;
  }
  auto one_step = [&](bool jaumann) {
    RunParams q = p;
    q.numerics.jaumann = jaumann;
    SphSolver s(q, part, BoundaryConfig{}, 1);
    StepEvents ev;
    s.step(ev);
    return s.particles();
  };
  const Particles on = one_step(true), off = one_step(false);
  const std::size_t i = static_cast<std::size_t>(on.ny / 2) * on.nx + on.nx / 2;
  const double dt = p.numerics.dt, w = -0.9452 * omega;
  // The force pass changes v before the rates are taken only by the rounding of a uniform stress's
  // divergence at an interior particle; the spin is measured to the lattice factor's 4 digits.
  EXPECT_NEAR((on.sxx[i] - off.sxx[i]) / (2 * s0xy * w * dt), 1.0, 2e-3);
  EXPECT_NEAR((on.syy[i] - off.syy[i]) / (-2 * s0xy * w * dt), 1.0, 2e-3);
  EXPECT_NEAR((on.sxy[i] - off.sxy[i]) / (w * (s0yy - s0xx) * dt), 1.0, 2e-3);
  // Without the terms a rigid rotation leaves the stress as it was, to rounding.
  EXPECT_NEAR(off.sxy[i], s0xy, 1e-6 * std::abs(s0xy));
}

namespace {
// Steps a solver built from `p` (not validated: the constructor takes what it is given, which is
// how a test injects what validate() refuses) on a specimen from the valid `base`; returns the
// step at which NumericalInstability was thrown (0 if none within max_steps), its message, and the
// solver's memory at the start and at the throw.
struct Blowup {
  int step = 0;
  std::string what;
  std::size_t memory_start = 0, memory_end = 0;
};
Blowup step_until_unstable(const RunParams& base, const RunParams& p, int max_steps) {
  SphSolver s(p, make_specimen(base), BoundaryConfig{}, 2);
  Blowup b;
  b.memory_start = s.memory_bytes();
  StepEvents ev;
  try {
    for (int k = 0; k < max_steps; ++k) s.step(ev);
  } catch (const NumericalInstability& e) {
    b.step = s.steps_done();
    b.what = e.what();
  }
  b.memory_end = s.memory_bytes();
  return b;
}
}  // namespace

// A time step ten times the Courant limit h / c_p (validate() refuses it; the solver is given it
// directly): the leap-frog amplifies the shortest modes by about (dt c_p / h)^2 per step, so the
// specimen leaves the bounds within a few steps (step 4 here). The run must stop there, with one line.
TEST(Sph, TimeStepBeyondTheCourantLimitStopsWithinAFewSteps) {
  const RunParams base = small_failure_run();
  RunParams p = base;
  p.numerics.dt = 10 * base.geometry.h_over_dx * base.geometry.dx / Elastic(base.material).p_wave;
  const Blowup b = step_until_unstable(base, p, 200);
  ASSERT_GT(b.step, 0) << "no NumericalInstability within 200 steps";
  EXPECT_LE(b.step, 10) << b.what;
  EXPECT_EQ(b.what.find('\n'), std::string::npos) << b.what;
  EXPECT_NE(b.what.find("numerical instability at step " + std::to_string(b.step) + ": particle "), std::string::npos)
      << b.what;
  EXPECT_LE(b.memory_end, 2 * b.memory_start) << b.what;
}

// A one-character slip: the linear term of the artificial viscosity with the wrong sign, i.e. a
// negative alpha (validate() refuses it). Approaching pairs are then pushed together: before these
// checks the run went on clumping, 50 times slower, the neighbour list growing to 20 GB. It must
// stop within a bounded number of steps, its memory bounded (at step 57 here: a density of 1318
// kg/m^3 below rho0 / 2, after 29 neighbour rebuilds; at step 42 on the paper's specimen).
TEST(Sph, NegativeViscosityStopsWithMemoryBounded) {
  const RunParams base = small_failure_run();
  RunParams p = base;
  p.numerics.av_alpha = -1.0;
  const Blowup b = step_until_unstable(base, p, 1500);
  ASSERT_GT(b.step, 0) << "no NumericalInstability within 1500 steps";
  EXPECT_LE(b.step, 100) << b.what;  // step 57 here, on the density bound
  EXPECT_NE(b.what.find("numerical instability at step"), std::string::npos) << b.what;
  EXPECT_LE(b.memory_end, 2 * b.memory_start) << b.what;
}

// Under a nonlocal onset the stress is set in the second pass (failure_pass), which checks the bounds
// again: the same slip stops there too, on the density bound, at the same step.
TEST(Sph, NegativeViscosityStopsUnderTheNonlocalOnsetToo) {
  RunParams base = small_failure_run();
  base.material.rule = parse_failure_rule("nonlocal_onset");
  RunParams p = base;
  p.numerics.av_alpha = -1.0;
  const Blowup b = step_until_unstable(base, p, 1500);
  ASSERT_GT(b.step, 0) << "no NumericalInstability within 1500 steps";
  EXPECT_LE(b.step, 100) << b.what;
  EXPECT_NE(b.what.find("density"), std::string::npos) << b.what;
}

// The stability checks change no bit: a failing run gives the same fingerprint as before them
// (the golden gate checks the four schemes; this is the quick version on the small run).
TEST(Sph, StableRunIsNotFlagged) {
  RunParams p = small_failure_run();
  p.loading.platen_velocity = 20.0;  // a hundred times the paper's: still far below c_p
  p.numerics.steps = 300;
  EXPECT_NO_THROW(run_specimen(p, 1));
}

// Unilateral walls (loading.contact).
namespace {
RunParams small_elastic_run(Contact top, Contact bottom) {
  RunParams p = small_failure_run();
  p.material.failure = false;
  p.loading.contact = top;
  p.loading.bottom_contact = bottom;
  return p;
}
// Mean sigma_yy (tension-positive) of the top two rows, or of the bottom two.
double rows_syy(const Particles& q, bool top) {
  double s = 0;
  const std::size_t first = top ? static_cast<std::size_t>(q.ny - 2) * q.nx : 0;
  for (std::size_t i = first; i < first + 2 * static_cast<std::size_t>(q.nx); ++i) s += q.syy[i];
  return s / (2 * q.nx);
}
}  // namespace

// While every wall only pushes, a unilateral wall is the bilateral mirror term for term: the same
// bits. The specimen starts under a uniform uniaxial compression of 20 MPa (an equilibrium of the
// mirror walls) and the platen then loads it further, failure on.
TEST(Sph, UnilateralWallsUnderCompressionAreBitIdentical) {
  std::uint64_t reference = 0;
  for (Contact c : {Contact::bilateral, Contact::unilateral}) {
    RunParams p = small_failure_run();
    p.loading.contact = c, p.loading.bottom_contact = c;
    p.loading.platen_velocity = 0.2;  // 600 steps: 0.75e-3 of strain, well before the peak
    p.numerics.steps = 600;
    Particles q = make_specimen(p);
    for (auto& s : q.syy) s = -20e6;
    SphSolver solver(p, std::move(q), BoundaryConfig{true, true, false}, 1);
    StepEvents ev;
    long events = 0;
    for (int k = 0; k < p.numerics.steps; ++k) {
      solver.step(ev), events += static_cast<long>(ev.ae_particles.size());
      if (c == Contact::unilateral)
        for (std::size_t i = 0; i < solver.particles().size(); ++i) {
          const double f = solver.wall_force_y()[i];
          ASSERT_TRUE(solver.particles().y[i] > 0.5 * p.geometry.height ? f <= 0 : f >= 0) << "step " << k;
        }
    }
    ASSERT_GT(events, 0) << "the test must exercise the failure map";
    EXPECT_EQ(solver.releases(), 0);
    if (c == Contact::bilateral) reference = fingerprint(solver.particles());
    EXPECT_EQ(fingerprint(solver.particles()), reference);
  }
}

// Releases and re-engagements are per particle, decided by each particle's own gather: the same bits
// on any thread count. Ten times the paper's speed fails the specimen and rings it within 600 steps.
TEST(Sph, UnilateralWallsBitIdenticalOnOneAndTwoThreads) {
  RunParams p = small_failure_run();
  p.loading.contact = Contact::unilateral, p.loading.bottom_contact = Contact::unilateral;
  p.numerics.steps = 600;
  std::uint64_t fp[2];
  long releases[2];
  for (int t : {1, 2}) {
    SphSolver solver(p, make_specimen(p), BoundaryConfig{true, true, false}, t);
    StepEvents ev;
    for (int k = 0; k < p.numerics.steps; ++k) solver.step(ev);
    fp[t - 1] = fingerprint(solver.particles()), releases[t - 1] = solver.releases();
  }
  EXPECT_GT(releases[0], 0) << "the test must exercise the release";
  EXPECT_EQ(releases[0], releases[1]);
  EXPECT_EQ(fp[0], fp[1]);
}

// A specimen held in uniform uniaxial tension (5 MPa) between the platen and the bottom: the
// bilateral mirror holds it there (the walls pull); a unilateral wall lets go at once, never pulls,
// and the rows at it unload, as at a free face; the specimen recoils (about 4 um), the platen
// closes the gap, and the wall takes hold again (pushes).
TEST(Sph, PulledUnilateralWallTransmitsNoTension) {
  for (bool top : {true, false}) {
    double bilateral_tension = 0, unilateral_tension = 0;
    for (Contact c : {Contact::bilateral, Contact::unilateral}) {
      RunParams p = top ? small_elastic_run(c, Contact::bilateral) : small_elastic_run(Contact::bilateral, c);
      p.loading.platen_velocity = 0.2;  // closes the gap the recoil opens: 12 um in 400 steps
      Particles q = make_specimen(p);
      for (auto& s : q.syy) s = 5e6;
      SphSolver solver(p, std::move(q), BoundaryConfig{true, true, false}, 1);
      StepEvents ev;
      double tension = 0;
      bool pushed = false;
      for (int k = 0; k < 400; ++k) {
        solver.step(ev);
        // After the unloading wave has crossed the rows at the wall, before the recoil returns.
        if (k >= 20 && k < 100) tension = std::max(tension, rows_syy(solver.particles(), top));
        if (c != Contact::unilateral) continue;
        for (std::size_t i = 0; i < solver.particles().size(); ++i) {
          if ((solver.particles().y[i] > 0.5 * p.geometry.height) != top) continue;  // the other wall
          const double f = solver.wall_force_y()[i];
          ASSERT_TRUE(top ? f <= 0 : f >= 0) << (top ? "platen" : "bottom") << " pulls particle " << i << " at step " << k;
          pushed |= f != 0;
        }
      }
      if (c == Contact::bilateral) bilateral_tension = tension;
      else {
        unilateral_tension = tension;
        EXPECT_GT(solver.releases(), 0);
        EXPECT_TRUE(pushed) << "the specimen comes back and the wall takes hold again";
      }
    }
    // 5 MPa held (less the platen's loading wave, rho c v = 1.8 MPa, in the rows it strikes first).
    EXPECT_GT(bilateral_tension, 3e6) << (top ? "platen" : "bottom");
    EXPECT_LT(unilateral_tension, 0.2 * bilateral_tension) << (top ? "platen" : "bottom");
  }
}

}  // namespace rocksph
