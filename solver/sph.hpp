#pragma once
// The SPH time step (paper Eqs. 3-4, SPEC.md §3): staggered leap-frog with the plane-strain Hooke
// rate, Monaghan artificial viscosity, mirror boundaries and, after each stress update, the
// stress-drop map (SPEC.md §5). Every loop over particles is a gather: particle i sums its own
// neighbours in the list's fixed order and writes only its own fields, so the result does not
// depend on the thread count.
#include <cstdint>
#include <vector>

#include "solver/boundary.hpp"
#include "solver/kernel.hpp"
#include "solver/neighbours.hpp"
#include "solver/params.hpp"
#include "solver/particles.hpp"
#include "solver/stress_drop.hpp"

namespace rocksph {

// What the failure check of one step produced.
struct StepEvents {
  std::vector<std::int32_t> ae_particles;  // particles with an AE event this step, ascending
  std::vector<FailureState> ae_modes;      // the mode of each of those events (tensile or shear)
  int mode_changes = 0;
  std::vector<std::int32_t> capped_particles;  // particles where the edge cap applied this step
};

class SphSolver {
 public:
  SphSolver(const RunParams& params, Particles particles, BoundaryConfig boundaries, int threads);

  // Advances one time step; `events` receives the failure bookkeeping of the step.
  void step(StepEvents& events);

  const Particles& particles() const { return p_; }
  Particles& particles() { return p_; }
  int steps_done() const { return step_; }
  double time() const { return step_ * dt_; }
  double platen_y() const { return walls_.platen_y; }
  int rebuilds() const { return rebuilds_; }
  const NeighbourList& neighbours() const { return list_; }
  int threads() const { return threads_; }
  std::size_t memory_bytes() const;  // the solver's arrays: particles, list, pair data

 private:
  void refresh_density_terms();   // volume_ and inv_rho_ from the current densities
  void update_geometry();         // active pairs and kernel gradients at the current positions
  void compute_acceleration();    // a(n) from sigma(n), viscosity with v(n - 1/2)
  void update_stress(StepEvents& events);  // rates from v(n + 1/2), sigma(n + 1), rho(n + 1), failure

  RunParams params_;
  Particles p_;
  BoundaryConfig boundaries_;
  Walls walls_;
  HyperbolicKernel kernel_;
  NeighbourList list_;
  int threads_;
  int step_ = 0;
  int rebuilds_ = 0;
  double dt_, lambda_, shear_, c_sound_, h_, height_;
  double phi0_, phi1_;
  FrictionTrig trig_;

  // Active pairs (r < 2h) of each particle, stored in the candidate slots [offset[i], offset[i]+count[i]).
  std::vector<std::int32_t> count_;
  std::vector<std::int32_t> pair_entry_;
  std::vector<double> pair_gx_, pair_gy_, pair_rx_, pair_ry_;
  std::vector<double> pair_mu_;  // h / (r^2 + eta^2 h^2) of the viscosity
  // Inverse of the kernel-gradient moment matrix (gradient correction), per particle, row-major 2x2.
  std::vector<double> correction_;
  std::vector<double> ax_, ay_;
  std::vector<double> volume_, inv_rho_;  // m/rho_j and 1/rho_j at the start of a pass
  std::vector<unsigned char> ae_flag_;
};

}  // namespace rocksph
