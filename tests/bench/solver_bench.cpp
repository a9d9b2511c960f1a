// Throughput of the SPH step on the paper's elastic specimen scaled in size: particle-steps per
// second on 1 and 2 threads, and the solver's memory per particle (time and memory should both be
// linear in the particle count).
#include <benchmark/benchmark.h>

#include <cmath>

#include "solver/specimen.hpp"
#include "solver/sph.hpp"

namespace {

void BM_Step(benchmark::State& state) {
  const int particles = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  rocksph::RunParams p;
  // Keep the paper's 1:2 aspect: nx * (2 nx) = particles.
  const int nx = static_cast<int>(std::lround(std::sqrt(particles / 2.0)));
  p.geometry.width = nx * p.geometry.dx;
  p.geometry.height = 2 * nx * p.geometry.dx;
  rocksph::SphSolver solver(p, rocksph::make_specimen(p), rocksph::BoundaryConfig{}, threads);
  rocksph::StepEvents ev;
  for (int k = 0; k < 200; ++k) solver.step(ev);  // past the start-up, failure active
  for (auto _ : state) solver.step(ev);
  const double n = static_cast<double>(solver.particles().size());
  state.counters["particles"] = n;
  state.counters["threads"] = threads;
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(n * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["bytes_per_particle"] = static_cast<double>(solver.memory_bytes()) / n;
}

BENCHMARK(BM_Step)
    ->ArgsProduct({{5000, 20000, 80000}, {1, 2}})
    ->ArgNames({"particles", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
