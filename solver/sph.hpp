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
#include "solver/nonlocal_average.hpp"
#include "solver/params.hpp"
#include "solver/particles.hpp"
#include "solver/stress_drop.hpp"

namespace rocksph {

// What the failure check of one step produced.
struct StepEvents {
  std::vector<std::int32_t> ae_particles;  // particles with an AE event this step, ascending
  std::vector<FailureState> ae_modes;      // the mode of each of those events (tensile or shear)
  std::vector<double> ae_energies;         // the energy each of those events released, J/m (below)
  int mode_changes = 0;
  std::vector<std::int32_t> capped_particles;  // particles where the edge cap applied this step
};

// The energy bookkeeping of one step, J per metre of thickness (SPEC.md §11; docs/energy.md). The
// semi-discrete SPH equations conserve energy pair by pair: the stress forces of the real pairs do,
// on the particles' velocities, minus the work the same stresses do on the particles' strain rates.
// So what enters the specimen enters through the mirror walls alone, and it goes into the kinetic
// energy, the elastic energy, the drops of the failure rule and the artificial viscosity:
//   wall_work = ΔK + ΔW_el + drops + viscous + residual,
// the residual being the leap-frog's time discretisation (forces at x(n), σ(n); rates at v(n+1/2)).
struct StepEnergy {
  // Work done on the real particles by their ghost links (the platen and the roller): the ghosts'
  // forces on v̄ = (v(n-1/2) + v(n+1/2))/2, plus the stress power of the ghosts' share of each
  // particle's strain rate, Δt V_i σ̄_i : ε̇_i,ghost with σ̄ the mean of σ(n) and the trial σ(n+1).
  double wall_work = 0;
  double viscous = 0;  // dissipated by the real pairs' artificial viscosity (>= 0 up to round-off)
  double drops = 0;    // released by every application of the failure rule (events, returns, caps)
  // The leap-frog's share of the drops: the map acts at the end of a step, but the forces see the
  // dropped stress σ' over half of the kick that straddles it (the force of step n + 1 works on
  // v̄(n + 1), half of which is v(n + 1/2)). Summed by parts, the forces' work equals the stress power
  // with σ̄ = (σ(n) + σ')/2, not (σ(n) + σ_trial)/2: the difference, −(Δt/2) V ε̇ : (σ_trial − σ'), is
  // this term. It vanishes with Δt (O(Δt) per brittle drop, O(Δt²) per return of a plastic flow);
  // measured: −20.6 J/m against 162.6 J/m of drops for scheme 4 (docs/energy.md).
  double drop_lag = 0;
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
  // The energy bookkeeping of the last step (StepEnergy), and the two stored energies of the state.
  const StepEnergy& step_energy() const { return energy_; }
  double kinetic_energy() const;  // ½ Σ m v², v at n + 1/2 (leap-frog), J/m
  double elastic_energy() const;  // Σ (m / ρ_i) w(σ_i), w of solver/energy.hpp, J/m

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
  // Pair evaluations per step: unique real pairs plus ghost links of the current list (the bench's
  // pair evaluations per second, as DualSPHysics and SPHinXsys report them).
  std::size_t pair_evaluations() const { return pairs_.i.size() + ghosts_.i.size(); }
  // Under a nonlocal onset, per particle the effective stress sx, sy, txy whose average the onset
  // reads (3 per particle; empty for a local rule).
  const std::vector<double>& effective_stress() const { return effective_; }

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
  // The ghosts' share of particle i's stress power over the step (StepEnergy::wall_work), from the
  // ghost links' rate terms; sxx..sxy the trial sigma(n + 1).
  double ghost_stress_power(std::int32_t i, const double* volume, double sxx, double syy, double sxy) const;
  void sum_work();  // energy_'s wall work and viscous terms from the per-particle shares, in particle order
  void sweep_events(StepEvents& events);  // the step's failure bookkeeping and drop energy, in particle order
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
  // update_stress()'s per-particle parts, always inlined into its loop.
  struct VelocityGradient {
    double xx, xy, yx, yy;  // L^{ab} = d v^a / d x^b
  };
  VelocityGradient velocity_gradient(std::int32_t i, const double* volume, const PairView& pv, const PairView& gv,
                                     bool correct) const;
  unsigned char apply_failure_rule(std::int32_t i, double exx, double eyy, double exy, const double* volume,
                                   bool paper_rule, const Stress2* onset, Stress2& sigma);
  void failure_pass();  // update_stress()'s second pass under a nonlocal onset
  // A rule with a nonlocal onset (solver/rule_nonlocal_onset.hpp): the average its onset reads, of
  // the effective stresses effective_; the strain rates rate_ of the first pass for the drop's
  // energy (the trial stresses wait in the particles). Empty for a local rule.
  NonlocalAverage onset_;
  bool nonlocal_ = false;
  std::vector<double> rate_;  // per particle exx, eyy, exy of the first pass
  // Per particle the effective stress sx, sy, txy: the stress its strain would carry had it never
  // dropped (continuum damage mechanics' effective stress, C : epsilon), integrated by the same
  // Hooke rate as the stress and never dropped. Bit for bit the stress while a particle is intact.
  std::vector<double> effective_;
  std::vector<double> row_sums_;      // the average's first sums (NonlocalAverage::row_sum)
  PairGeometry pairs_;   // real-real pairs
  PairGeometry ghosts_;  // real-ghost links: i the real particle, j the ghost's entry code
  // Particle k gathers pairs [first_[k], first_[k+1]) as i, second_ref_[second_[k]..second_[k+1])
  // as j, and ghost links [ghost_[k], ghost_[k+1]).
  std::vector<std::int32_t> first_, second_, second_ref_, ghost_;
  std::vector<double> correction_;  // inverse kernel-gradient moment matrix per particle (option)
  std::vector<double> volume_, inv_rho_;  // m/rho_j and 1/rho_j at the start of a pass
  std::vector<unsigned char> ae_flag_;
  // Per particle, its shares of the step's energy bookkeeping (StepEnergy), summed in particle order
  // after the step so that the sums do not depend on the thread count.
  std::vector<double> wall_work_, viscous_work_, drop_energy_, drop_lag_;
  StepEnergy energy_;
  double youngs_, poisson_;
  // Unilateral walls: per particle, which walls it has let go (bit 1 the platen, bit 2 the bottom),
  // its distance from that wall when it let go, and the wall force applied in the last step.
  std::vector<unsigned char> released_;
  std::vector<double> release_gap_top_, release_gap_bottom_, wall_force_y_;
};

}  // namespace rocksph
