#pragma once
// The SPH time step (paper Eqs. 3-4, SPEC.md §3): staggered leap-frog with the plane-strain Hooke
// rate, Monaghan artificial viscosity, mirror boundaries and, after each stress update, the
// stress-drop map (SPEC.md §5). Every loop over particles is a gather: particle i sums its own
// neighbours in the list's fixed order and writes only its own fields, so the result does not
// depend on the thread count.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "solver/boundary.hpp"
#include "solver/failure_rule.hpp"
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

  // Advances one time step; `events` receives the failure bookkeeping of the step. Throws
  // NumericalInstability (one line: what, which particle, which step) at the step where a particle
  // moves faster than the P-wave speed c_p, where a stress component reaches the P-wave modulus
  // lambda + 2G in magnitude, where a density leaves (rho0/2, 2 rho0), where any of these is not
  // finite, or where the neighbour list would exceed candidate_bound(). Each bound is a strain or
  // a particle speed of order one, far outside the small-deformation model of SPEC.md §3 (a run
  // there stays below strains of 1e-2 and speeds of 10 m/s); with the time step within the Courant
  // limit, |v| < c_p also keeps every particle's move per step below h. The checks ride on the
  // existing passes (a compare per particle) and change no bit of a result.
  void step(StepEvents& events);

  const Particles& particles() const { return p_; }
  Particles& particles() { return p_; }
  int steps_done() const { return step_; }
  double time() const { return step_ * dt_; }
  double platen_y() const { return walls_.platen_y; }
  int rebuilds() const { return rebuilds_; }
  // Unilateral walls (loading.contact, loading.bottom_contact): how often a particle let go of a
  // wall so far, and per particle the y-force the walls applied in the last step (the mass times the
  // gathered ghost terms; empty when both walls are bilateral).
  long releases() const { return releases_; }
  const std::vector<double>& wall_force_y() const { return wall_force_y_; }
  const NeighbourList& neighbours() const { return list_; }
  int threads() const { return threads_; }
  std::size_t memory_bytes() const;  // the solver's arrays: particles, list, pair data

 private:
  // The passes of a step. Each is an orphaned OpenMP worksharing loop, run by the team of the one
  // parallel region that step() opens (or by the calling thread alone outside a region); the
  // barriers between them are what orders the data flow.
  void rebuild_pairs();            // unique pairs and ghost links from the neighbour list
  void refresh_density_terms();    // volume_ and inv_rho_ from the current densities
  void pair_forces();              // per-pair terms of a(n): sigma(n), viscosity with v(n - 1/2)
  void kick_and_drift(double kick, double& d2max, long& releases);  // v(n + 1/2), x(n + 1); largest displacement^2
  // The ghost terms of particle i that its walls apply, added to (ax, ay) (unilateral walls only).
  void gather_unilateral_walls(std::int32_t i, double& ax, double& ay, long& releases);
  bool skips_ghost(std::int32_t i, std::int32_t code) const;  // link of a wall that i has let go
  void pair_geometry_and_rates();  // kernel gradients at x(n + 1) and (v_j - v_i) (x) grad W
  void moment_matrices();          // the gradient correction's inverse moment matrices (option)
  void update_stress();            // sigma(n + 1), rho(n + 1), then the stress-drop map
  void sweep_events(StepEvents& events);  // the step's failure bookkeeping, in particle order
  [[noreturn]] void throw_instability() const;  // names the first particle out of bounds (serial)

  RunParams params_;
  Particles p_;
  BoundaryConfig boundaries_;
  Walls walls_;
  HyperbolicKernel kernel_;
  NeighbourList list_;
  int threads_;
  int step_ = 0;
  int rebuilds_ = 0;
  long releases_ = 0;
  bool unilateral_ = false;
  double dt_, lambda_, shear_, c_sound_, h_, height_, eta2h2_;
  // The material's friction and tensile ratios; its cohesion (1 Pa) only holds the place of each
  // particle's own, which update_stress() puts in (with_cohesion).
  Strength strength_;
  std::shared_ptr<const FailureRule> rule_;  // material.rule (solver/failure_rule.hpp)
  // The stability bounds (step()): speed^2, stress magnitude, density interval, list candidates.
  double v2_limit_, stress_limit_, rho_lo_, rho_hi_;
  int max_candidates_;
  bool kick_bad_ = false, stress_bad_ = false;  // set by the passes (under a critical section)
  std::string list_failure_;                    // a neighbour-list rebuild that was refused

  // Each real pair (i < j) is evaluated once per pass, into per-pair terms that both particles
  // then gather: the force term is antisymmetric, the velocity-gradient term symmetric. Every
  // particle gathers its pairs in a fixed order, so no sum depends on the thread count.
  struct PairGeometry {
    std::vector<std::int32_t> i, j;        // the pair, i < j
    std::vector<double> gx, gy;            // grad_i W_ij (zero beyond the support)
    std::vector<double> tx, ty, txy, tyx;  // per-pair terms of the current pass
    void resize(std::size_t n);
  };
  // Raw views of one PairGeometry for the hot loops: restrict-qualified so that the compiler keeps
  // the array bases in registers across the stores of the per-pair terms.
  struct PairView {
    const std::int32_t *__restrict i, *__restrict j;
    double *__restrict gx, *__restrict gy;
    double *__restrict tx, *__restrict ty, *__restrict txy, *__restrict tyx;
    explicit PairView(PairGeometry& g)
        : i(g.i.data()), j(g.j.data()), gx(g.gx.data()), gy(g.gy.data()), tx(g.tx.data()), ty(g.ty.data()),
          txy(g.txy.data()), tyx(g.tyx.data()) {}
  };
  PairGeometry pairs_;   // real-real pairs
  PairGeometry ghosts_;  // real-ghost links: i the real particle, j the ghost's entry code
  // Particle k gathers pairs [first_[k], first_[k+1]) as i, second_ref_[second_[k]..second_[k+1])
  // as j, and ghost links [ghost_[k], ghost_[k+1]).
  std::vector<std::int32_t> first_, second_, second_ref_, ghost_;
  std::vector<double> correction_;  // inverse kernel-gradient moment matrix per particle (option)
  std::vector<double> volume_, inv_rho_;  // m/rho_j and 1/rho_j at the start of a pass
  std::vector<unsigned char> ae_flag_;
  // Unilateral walls: per particle, which walls it has let go (bit 1 the platen, bit 2 the bottom),
  // its distance from that wall when it let go, and the wall force applied in the last step.
  std::vector<unsigned char> released_;
  std::vector<double> release_gap_top_, release_gap_bottom_, wall_force_y_;
};

}  // namespace rocksph
