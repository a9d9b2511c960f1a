#include "solver/run.hpp"

#include <algorithm>
#include <chrono>

#include "solver/fingerprint.hpp"
#include "solver/specimen.hpp"
#include "solver/sph.hpp"

namespace rocksph {

namespace {
// sigma_a: minus the mean sigma_yy of the top two layers (compression-positive, signed), summed
// serially in particle order so that it is the same on any thread count.
double axial_stress(const Particles& p) {
  double sum = 0;
  int count = 0;
  for (std::size_t i = static_cast<std::size_t>(p.ny - 2) * p.nx; i < p.size(); ++i) {  // rows ny-2, ny-1
    sum += p.syy[i];
    ++count;
  }
  return -sum / count;
}

// What the steps add up to: the energy terms (J/m, summed step by step in order), the AE counts of
// the run and of the current bin, and the particles ever capped.
struct StepTally {
  double wall_work = 0, drops = 0, drop_lag = 0, viscous = 0;
  int ae_total = 0, bin_events = 0;
  double bin_energy = 0;
  std::vector<unsigned char> capped;
};

// One step's events, energies and samples into the run's records (the curve and the energy budget
// every curve_every steps, the AE rate every ae_bin steps).
void record_step(int step, double strain, double sigma, const StepEvents& ev, const SphSolver& solver,
                 StepTally& t, RunResult& out) {
  const Numerics& nm = out.params.numerics;
  auto& s = out.summary;
  const Particles& p = solver.particles();
  for (std::size_t k = 0; k < ev.ae_particles.size(); ++k) {
    const std::int32_t i = ev.ae_particles[k];
    out.events.push_back({i, step, strain, ev.ae_modes[k], p.cohesion[i], ev.ae_energies[k], p.x[i], p.y[i], sigma});
  }
  const StepEnergy& se = solver.step_energy();
  t.wall_work += se.wall_work, t.drops += se.drops, t.drop_lag += se.drop_lag, t.viscous += se.viscous;
  for (double e : ev.ae_energies) t.bin_energy += e;
  t.ae_total += static_cast<int>(ev.ae_particles.size());
  t.bin_events += static_cast<int>(ev.ae_particles.size());
  s.mode_changes += ev.mode_changes;
  s.capped_events += static_cast<long>(ev.capped_particles.size());
  for (std::int32_t i : ev.capped_particles) t.capped[i] = 1;
  if (sigma > s.peak_stress) {
    s.peak_stress = sigma;
    s.peak_strain = strain;
    s.peak_step = step;
  }
  if (step % nm.curve_every == 0 || step == nm.steps) {
    out.curve.push_back({step, strain, sigma});
    out.energy.push_back(
        {step, t.wall_work, solver.kinetic_energy(), solver.elastic_energy(), t.drops, t.drop_lag, t.viscous});
  }
  if (step % nm.ae_bin == 0 || step == nm.steps) {
    out.ae.push_back({step, strain, t.bin_events, t.ae_total, t.bin_energy});
    if (t.bin_events > s.ae_rate_max) {
      s.ae_rate_max = t.bin_events;
      s.ae_rate_max_strain = strain;
    }
    t.bin_events = 0;
    t.bin_energy = 0;
  }
}

// The summary's totals from the final state and the records, once the steps are done.
void finish_summary(const SphSolver& solver, const StepTally& t, double strain_rate, RunResult& out) {
  auto& s = out.summary;
  out.final_state = solver.particles();
  s.ae_total = t.ae_total;
  s.ae_before_peak = static_cast<int>(
      std::count_if(out.events.begin(), out.events.end(), [&](const AeRecord& e) { return e.step <= s.peak_step; }));
  for (auto st : out.final_state.state) {
    if (st == FailureState::shear) ++s.failed_shear;
    if (st == FailureState::tensile) ++s.failed_tensile;
  }
  s.capped_particles = static_cast<int>(std::count(t.capped.begin(), t.capped.end(), 1));
  s.final_strain = solver.time() * strain_rate;
  s.fingerprint = fingerprint(out.final_state);
  for (const AeRecord& e : out.events) s.ae_energy += e.energy;
  s.drop_energy = t.drops;
  s.wall_work = t.wall_work;
  s.energy_residual = t.wall_work > 0 ? out.energy.back().residual() / t.wall_work : 0.0;
  out.catalogue = ae_catalogue(out.events, out.params, s.peak_step, s.peak_stress);
  s.ae_clusters = static_cast<int>(out.catalogue.clusters.size());
}
}  // namespace

RunResult run_specimen(const RunParams& params, int threads, const RunObserver& observer) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  RunResult out;
  out.params = params;
  SphSolver solver(params, make_specimen(params), BoundaryConfig{true, true, params.geometry.lateral_roller},
                   threads);
  out.threads = solver.threads();
  const auto& nm = params.numerics;
  const double strain_rate = params.loading.platen_velocity / params.geometry.height;  // eps_a = t v / H
  const auto n = solver.particles().size();

  StepEvents ev;
  StepTally tally;
  tally.capped.assign(n, 0);
  out.energy.push_back({0, 0.0, solver.kinetic_energy(), solver.elastic_energy(), 0.0, 0.0, 0.0});
  out.summary.peak_stress = axial_stress(solver.particles());
  out.curve.push_back({0, 0.0, out.summary.peak_stress});
  for (int step = 1; step <= nm.steps; ++step) {
    solver.step(ev);
    const double strain = solver.time() * strain_rate;
    const double sigma = axial_stress(solver.particles());
    record_step(step, strain, sigma, ev, solver, tally, out);
    if (observer.progress && (step % std::max(1, observer.progress_every) == 0 || step == nm.steps)) {
      const double elapsed = std::chrono::duration<double>(clock::now() - start).count();
      observer.progress({step, nm.steps, strain, sigma, tally.ae_total, elapsed});
    }
    if (observer.snapshot && observer.snapshot_every > 0 && step % observer.snapshot_every == 0)
      observer.snapshot(step, solver.particles());
  }
  finish_summary(solver, tally, strain_rate, out);
  out.wall_seconds = std::chrono::duration<double>(clock::now() - start).count();
  out.particle_steps_per_second =
      out.wall_seconds > 0 ? static_cast<double>(n) * nm.steps / out.wall_seconds : 0.0;
  return out;
}

}  // namespace rocksph
