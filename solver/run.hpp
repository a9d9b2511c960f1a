#pragma once
// One run of the plane-strain uniaxial compression test: build the specimen, step it, and collect
// what SPEC.md §7 says the run reports. No I/O: the caller gets a RunResult and optional callbacks.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "solver/ae_statistics.hpp"
#include "solver/params.hpp"
#include "solver/particles.hpp"

namespace rocksph {

struct CurvePoint {
  int step;
  double strain;     // ε_a = t v / H
  double stress;     // σ_a, Pa, compression-positive (−mean σyy of the top two layers), signed
};

struct AeBin {
  int step_end;      // last step of the bin (bins of numerics.ae_bin steps)
  double strain;     // ε_a at step_end
  int events;        // AE events in the bin (the paper's AE rate)
  int cumulative;    // AE events up to step_end
  double energy;     // J/m released by the bin's AE events (AeRecord::energy)
};

struct AeRecord {
  int particle;
  int step;
  double strain;
  FailureState mode;  // tensile or shear: the mode of the AE event
  double cohesion;    // Pa
  double energy;      // J/m: the elastic energy its drop released, (w before − w after) m/ρ (SPEC.md §11)
  double x, y;        // m, the particle's position at the failure
  double stress;      // σ_a at the step, Pa (compression-positive)
};

// The energy balance of the run up to a step, J/m (StepEnergy in solver/sph.hpp):
// wall_work = kinetic + elastic + drops + drop_lag + viscous + residual.
struct EnergySample {
  int step;
  double wall_work;  // done on the specimen through the mirror walls (platen and roller)
  double kinetic;    // ½ Σ m v² at n + 1/2
  double elastic;    // Σ V w(σ)
  double drops;      // released by the failure rule, every application
  double drop_lag;   // the leap-frog's share of the drops (StepEnergy::drop_lag), <= 0 mostly
  double viscous;    // dissipated by the artificial viscosity
  double residual() const { return wall_work - kinetic - elastic - drops - drop_lag - viscous; }
};

struct Summary {
  double peak_stress = 0;  // Pa, max σ_a over every step
  double peak_strain = 0;
  int peak_step = 0;
  int ae_before_peak = 0;  // AE events at steps <= peak_step
  int ae_total = 0;
  int ae_rate_max = 0;     // max events in one bin
  double ae_rate_max_strain = 0;
  int failed_shear = 0;    // particles whose final state is shear-failed
  int failed_tensile = 0;  // particles whose final state is tensile-failed
  int mode_changes = 0;    // tensile-failed particles that later failed in shear
  long capped_events = 0;  // applications of the edge cap (SPEC.md §5.5)
  int capped_particles = 0;
  double final_strain = 0;
  std::uint64_t fingerprint = 0;  // hash of the final state (fingerprint.hpp)
  // Energy (J per metre of thickness) and the AE catalogue (solver/ae_statistics.hpp).
  double ae_energy = 0;        // released by the AE events' drops
  double drop_energy = 0;      // released by every drop (events, later returns, caps)
  double wall_work = 0;        // done through the walls over the run
  double energy_residual = 0;  // the balance's residual at the last step over the wall work
  int ae_clusters = 0;         // clustered AE events
};

struct RunResult {
  RunParams params;
  Particles final_state;
  std::vector<CurvePoint> curve;
  std::vector<AeBin> ae;
  std::vector<AeRecord> events;
  std::vector<EnergySample> energy;  // at the curve's steps
  AeCatalogue catalogue;             // clustered events, magnitudes, b-values
  Summary summary;
  int threads = 1;
  double wall_seconds = 0;
  double particle_steps_per_second = 0;
};

struct Progress {
  int step, steps;
  double strain, stress;  // ε_a, σ_a (Pa)
  int ae;
  double elapsed_seconds;
};

struct RunObserver {
  std::function<void(const Progress&)> progress;  // called every progress_every steps
  int progress_every = 100;
  std::function<void(int step, const Particles&)> snapshot;  // called every snapshot_every steps
  int snapshot_every = 0;                                    // 0: never
};

// threads <= 0: OpenMP's default. Results are bit-identical for any thread count.
RunResult run_specimen(const RunParams& params, int threads = 0, const RunObserver& observer = {});

}  // namespace rocksph
