#include "solver/sph.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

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


// Unilateral walls (loading.contact, issue 12).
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
