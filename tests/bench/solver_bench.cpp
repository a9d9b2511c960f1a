// Throughput of the SPH step on the paper's elastic specimen scaled in size: particle-steps per
// second and pair evaluations per second on 1 and 2 threads, and the solver's memory per particle
// (time and memory should both be linear in the particle count); and at h/dx = 1.2, 2.4 and 4.8
// (the fixed-h path of the objectivity study, issue 22), where each particle has about 4x and 16x
// the neighbours: pair evaluations per second is the rate that should then stay put.
#include <benchmark/benchmark.h>

#include <cmath>

#include "solver/failure_rule.hpp"
#include "solver/specimen.hpp"
#include "solver/sph.hpp"

namespace {

// The paper's elastic specimen of about `particles` particles at p's spacing, in the paper's 1:2
// aspect (nx * (2 nx) = particles), stepped past the start-up (failure active) and then timed.
void step_specimen(benchmark::State& state, rocksph::RunParams p, int particles, int threads) {
  const int nx = static_cast<int>(std::lround(std::sqrt(particles / 2.0)));
  p.geometry.width = nx * p.geometry.dx;
  p.geometry.height = 2 * nx * p.geometry.dx;
  rocksph::SphSolver solver(p, rocksph::make_specimen(p), rocksph::BoundaryConfig{}, threads);
  rocksph::StepEvents ev;
  for (int k = 0; k < 200; ++k) solver.step(ev);
  for (auto _ : state) solver.step(ev);
  const double n = static_cast<double>(solver.particles().size());
  state.counters["particles"] = n;
  state.counters["threads"] = threads;
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(n * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["pair_evaluations_per_s"] = benchmark::Counter(
      static_cast<double>(solver.pair_evaluations()) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["pairs_per_particle"] = static_cast<double>(solver.pair_evaluations()) / n;
  state.counters["bytes_per_particle"] = static_cast<double>(solver.memory_bytes()) / n;
}

void BM_Step(benchmark::State& state) {
  rocksph::RunParams p;
  p.geometry.h_over_dx = static_cast<double>(state.range(2)) / 10.0;
  step_specimen(state, p, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
}

BENCHMARK(BM_Step)
    ->ArgsProduct({{5000, 20000, 80000}, {1, 2}, {12}})
    ->ArgNames({"particles", "threads", "h_over_dx_x10"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
BENCHMARK(BM_Step)
    ->ArgsProduct({{20000}, {1, 2}, {24, 48}})
    ->ArgNames({"particles", "threads", "h_over_dx_x10"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

// The nonlocal onset's extra passes (solver/nonlocal_average.hpp): the paper's specimen's elastic
// step with material.rule = nonlocal_onset at l = 3 mm, on the paper's 1 mm lattice (3 offsets per
// axis) and at dx = 0.25 mm (12), against BM_Step's rate at the same particle count.
void BM_StepNonlocalOnset(benchmark::State& state) {
  rocksph::RunParams p;
  p.geometry.dx = static_cast<double>(state.range(2)) * 1e-6;
  p.material.rule = rocksph::parse_failure_rule("nonlocal_onset");
  p.numerics.dt *= p.geometry.dx / 1e-3;  // the Courant limit follows h
  step_specimen(state, p, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
}

BENCHMARK(BM_StepNonlocalOnset)
    ->ArgsProduct({{20000}, {1, 2}, {1000, 250}})
    ->ArgNames({"particles", "threads", "dx_um"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
