#include "verification/checks/elastic_checks.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "solver/run.hpp"
#include "solver/specimen.hpp"
#include "solver/sph.hpp"
#include "verification/documents/format.hpp"

namespace rocksph {

namespace {

// SPEC.md §4: on the square lattice at h = 1.2 dx the uncorrected kernel gradient reproduces a
// linear field with the factor sum_j V_j (x_j - x_i) dW/dx_i = 0.9452. Both the strain rate and
// the stress divergence carry it, so the discrete wave speed is 0.9452 c (c^2 scales with their
// product) and the quasi-static modulus 0.9452 E'. The corrected gradient (velocity gradient
// only) removes the strain-rate factor: speeds then scale with sqrt(0.9452), the modulus with 1.
constexpr double lattice_factor = 0.9452;

double speed_factor(const RunParams& p) {
  return p.numerics.gradient_correction ? std::sqrt(lattice_factor) : lattice_factor;
}
double modulus_factor(const RunParams& p) { return p.numerics.gradient_correction ? 1.0 : lattice_factor; }

// Least-squares slope of y against x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) sx += x[k], sy += y[k], sxx += x[k] * x[k], sxy += x[k] * y[k];
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// A column struck at the top by the platen (a velocity step of v): the front's arrival at each
// station is the first time the station's particle moves down faster than v/2; the speed is the
// slope of station distance against arrival time (the start-up offset drops out).
double front_speed(RunParams p, bool confined, double width, double height, double first_station, int threads) {
  p.material.failure = false;
  p.geometry.width = width;
  p.geometry.height = height;
  p.geometry.lateral_roller = confined;
  p.heterogeneity.uniform_cohesion = 1e6;  // unused with failure off; skips nothing, keeps c finite
  Particles part = make_specimen(p);
  const int nx = part.nx;
  SphSolver solver(p, std::move(part), BoundaryConfig{true, true, confined}, threads);
  std::vector<double> distance, arrival;
  std::vector<int> station;
  for (int k = 1; k <= 5; ++k) {
    const double d = first_station * k;  // from the platen
    const int row = static_cast<int>((height - d) / p.geometry.dx);
    distance.push_back(d);
    station.push_back(row * nx + nx / 2);
  }
  arrival.assign(station.size(), -1.0);
  const double threshold = -0.5 * p.loading.platen_velocity;
  const int max_steps = static_cast<int>(4.0 * height / (0.5 * Elastic(p.material).p_wave) / p.numerics.dt);
  StepEvents ev;
  for (int s = 0; s < max_steps; ++s) {
    solver.step(ev);
    bool done = true;
    for (std::size_t k = 0; k < station.size(); ++k) {
      if (arrival[k] < 0 && solver.particles().vy[station[k]] < threshold) arrival[k] = solver.time();
      done = done && arrival[k] >= 0;
    }
    if (done) break;
  }
  if (std::any_of(arrival.begin(), arrival.end(), [](double t) { return t < 0; })) return 0.0;
  return slope(arrival, distance);
}

// The slope over eps_a >= 0.3e-3: the first few transits of the start-up wave are left out.
double modulus_slope(const RunResult& r) {
  std::vector<double> strain, stress;
  for (const auto& c : r.curve) {
    if (c.strain < 0.3e-3) continue;
    strain.push_back(c.strain);
    stress.push_back(c.stress);
  }
  return slope(strain, stress);
}

// A measured wave speed against the continuum speed carried over to the lattice (speed_factor);
// the tolerance is relative to that expected speed.
Check wave_speed_check(const char* name, const RunParams& base, double continuum, double measured, double rel_tol,
                       std::string description) {
  const double expected = speed_factor(base) * continuum;
  return make_check(name, expected, measured, rel_tol * expected, "m/s", std::move(description));
}

}  // namespace

double p_wave_column_width(const RunParams& p) {
  // 1D strain whatever the width, as long as a particle's support reaches no further than the mirror
  // image across the far wall: the width at least twice the support 2h. With 4 particles across (h/dx
  // = 2, dx = 1 mm: the width one support) the front ran 18% slow, with 8 it is at f c_p (measured:
  // 2867 -> 3509 m/s, limit 3500); at h/dx = 4.8 with 8 (the width 0.83 support) 21.6% slow. So at
  // least 8 particles and 4h, in whole particles; the same 8 as before up to h/dx = 2.
  const double h = p.geometry.h_over_dx * p.geometry.dx;
  return std::max({4e-3, 8 * p.geometry.dx, std::ceil(4 * h / p.geometry.dx - 1e-9) * p.geometry.dx});
}

double measured_p_wave_speed(const RunParams& p, int threads) {
  return front_speed(p, true, p_wave_column_width(p), 0.2, 20e-3, threads);
}
double measured_bar_wave_speed(const RunParams& p, int threads) { return front_speed(p, false, 10e-3, 0.6, 80e-3, threads); }
double measured_modulus(const RunParams& p, int threads) {
  RunParams q = p;
  q.material.failure = false;
  return modulus_slope(run_specimen(q, threads));
}

std::vector<Check> elastic_checks(int threads, const RunParams& base, const RunParams* solver) {
  const RunParams& run = solver ? *solver : base;
  std::vector<Check> checks;
  const Elastic e(base.material);
  const double rho = base.material.density;

  // 1. P-wave speed: laterally confined column (mirror walls on both faces) = 1D strain.
  {
    const double continuum = e.p_wave;
    checks.push_back(wave_speed_check(
        "p_wave_speed", base, continuum, measured_p_wave_speed(run, threads), 0.01,
        printf_text("1D-strain front in a %.0f x 200 mm confined column, stations 20-100 mm below the platen; "
            "continuum sqrt((lambda+2G)/rho) = %.0f m/s times the lattice factor (%.4f) expected for "
            "this discretisation; tolerance 1%%: the half-amplitude pick on a 1 mm lattice",
            p_wave_column_width(run) * 1e3, continuum, speed_factor(base))));
  }
  // 2. Bar wave speed: the same with free lateral faces (plane-strain bar).
  {
    const double continuum = std::sqrt(e.bar_modulus / rho);
    checks.push_back(wave_speed_check(
        "bar_wave_speed", base, continuum, measured_bar_wave_speed(run, threads), 0.05,
        printf_text("front in a 10 x 600 mm bar with free faces, stations 80-400 mm below the platen; continuum "
            "sqrt(E/((1-nu^2) rho)) = %.0f m/s times the lattice factor %.4f; tolerance 5%%: the two "
            "outer layers of each free face have truncated kernel support and are softer (measured "
            "4.0%% low at 10 particles wide, 2.5%% at 20)",
            continuum, speed_factor(base))));
  }
  // 3. Elastic modulus: the paper's specimen and loading with failure off.
  {
    RunParams p = run;
    p.material.failure = false;
    const RunResult r = run_specimen(p, threads);
    const double continuum = e.bar_modulus;
    const double expected = modulus_factor(base) * continuum;
    const double measured = modulus_slope(r);
    checks.push_back(make_check(
        "elastic_modulus", expected / 1e9, measured / 1e9, 0.03 * expected / 1e9, "GPa",
        printf_text("slope of sigma_a-eps_a over eps_a in [0.3e-3, %.2g] of the 50 x 100 mm specimen, failure off; "
            "continuum E' = E/(1-nu^2) = %.2f GPa times the lattice factor %.4f; tolerance 3%%: the free "
            "lateral faces soften the outer layers (measured about 1.4%% low) and the loading wave "
            "oscillates about the quasi-static line",
            r.summary.final_strain, continuum / 1e9, modulus_factor(base))));

    // Uniformity at the end: interior particles (3 layers away from every face).
    const Particles& s = r.final_state;
    double sum = 0, sum2 = 0, tmax = 0;
    int count = 0;
    for (int row = 3; row < s.ny - 3; ++row) {
      for (int col = 3; col < s.nx - 3; ++col) {
        const std::size_t i = static_cast<std::size_t>(row) * s.nx + col;
        sum += s.syy[i];
        sum2 += s.syy[i] * s.syy[i];
        tmax = std::max(tmax, std::abs(s.sxy[i]));
        ++count;
      }
    }
    const double mean = sum / count;
    const double sd = std::sqrt(std::max(0.0, sum2 / count - mean * mean));
    checks.push_back(make_check(
        "sigma_yy_uniformity", 0.0, sd / std::abs(mean), 0.05, "1",
        "coefficient of variation of sigma_yy over the interior at eps_a = 2.7e-3 (uniaxial: uniform); "
        "tolerance 0.05: the loading wave (rho c_p v = 1.9 MPa) rides on a 69 MPa mean"));
    checks.push_back(make_check(
        "tau_xy_near_zero", 0.0, tmax / std::abs(mean), 0.05, "1",
        "max |tau_xy| / |mean sigma_yy| over the interior at the end (uniaxial, frictionless platen: zero); "
        "tolerance 0.05, as for the uniformity"));
  }
  return checks;
}

}  // namespace rocksph
