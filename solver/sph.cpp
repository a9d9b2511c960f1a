#include "solver/sph.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "solver/energy.hpp"
#include "solver/stress_drop.hpp"

namespace rocksph {

namespace {
// Per-particle outcome of one step's failure check; the AE mode comes from the event, not the
// state (a particle failing in tension and shear in one call is shear-failed with a tensile event).
constexpr unsigned char flag_ae_tensile = 1, flag_ae_shear = 2, flag_mode_change = 4, flag_capped = 8;
// The map changed the stress: the particle's drop_energy_ and drop_lag_ are this step's (else stale).
constexpr unsigned char flag_dropped = 16;
}  // namespace

// The per-pair lambdas run inside OpenMP-outlined loops; inlined, their captures stay in registers.
#define ROCKSPH_INLINE __attribute__((always_inline))
// The pair passes are compiled twice, for AVX2 and for the x86-64 baseline, and the loader picks one
// per CPU. Both give the same bits: packed IEEE operations round exactly as scalar ones, and the
// build contracts nothing into FMAs (-ffp-contract=off).
#if defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__) && !defined(ROCKSPH_NO_CPU_DISPATCH)
#define ROCKSPH_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define ROCKSPH_SIMD_CLONES
#endif

// Exactly n: after a rebuild the pair count may fall, and the memory should follow it.
void SphSolver::PairGeometry::resize(std::size_t n) {
  i.resize(n), j.resize(n), i.shrink_to_fit(), j.shrink_to_fit();
  for (auto* v : {&gx, &gy, &tx, &ty, &txy, &tyx}) v->resize(n), v->shrink_to_fit();
}

void SphSolver::rebuild_pairs() {
  const auto n = static_cast<std::int32_t>(p_.size());
  pairs_.i.clear(), pairs_.j.clear(), ghosts_.i.clear(), ghosts_.j.clear();
  first_.assign(n + 1, 0);
  ghost_.assign(n + 1, 0);
  std::vector<std::vector<std::int32_t>> seconds(n);
  for (std::int32_t i = 0; i < n; ++i) {
    for (std::int32_t e = list_.offset[i]; e < list_.offset[i + 1]; ++e) {
      const std::int32_t code = list_.entry[e];
      if (code >= n) continue;
      if (code > i) {  // ascending i, so each particle's second-side list is ascending too
        seconds[code].push_back(static_cast<std::int32_t>(pairs_.i.size()));
        pairs_.i.push_back(i);
        pairs_.j.push_back(code);
      }
    }
    first_[i + 1] = static_cast<std::int32_t>(pairs_.i.size());
    for (std::int32_t e = list_.offset[i]; e < list_.offset[i + 1]; ++e) {
      if (list_.entry[e] < n) continue;
      ghosts_.i.push_back(i);
      ghosts_.j.push_back(list_.entry[e]);
    }
    ghost_[i + 1] = static_cast<std::int32_t>(ghosts_.i.size());
  }
  second_.assign(n + 1, 0);
  second_ref_.clear();
  for (std::int32_t k = 0; k < n; ++k) {
    second_ref_.insert(second_ref_.end(), seconds[k].begin(), seconds[k].end());
    second_[k + 1] = static_cast<std::int32_t>(second_ref_.size());
  }
  pairs_.resize(pairs_.i.size());
  ghosts_.resize(ghosts_.i.size());
}

void SphSolver::refresh_density_terms() {
  const auto n = static_cast<std::int32_t>(p_.size());
#pragma omp for schedule(static)
  for (std::int32_t i = 0; i < n; ++i) {
    inv_rho_[i] = 1.0 / p_.rho[i];
    volume_[i] = p_.mass * inv_rho_[i];
  }
}

ROCKSPH_SIMD_CLONES void SphSolver::pair_forces() {
  const auto n = static_cast<std::int32_t>(p_.size());
  const double av_c = params_.numerics.av_alpha * c_sound_, beta = params_.numerics.av_beta;
  const double *x = p_.x.data(), *y = p_.y.data(), *vx = p_.vx.data(), *vy = p_.vy.data();
  const double *rho = p_.rho.data(), *inv_rho = inv_rho_.data();
  const double *sxx = p_.sxx.data(), *syy = p_.syy.data(), *sxy = p_.sxy.data();
  const double h = h_, eta2h2 = eta2h2_;
  // [(sigma_i + sigma_j)/(rho_i rho_j) - Pi_ij I] . grad_i W_ij (Eq. 4 without m_j): antisymmetric.
  // x_i - x_j is recomputed from the positions the gradient was computed at (the same bits as
  // storing it, and less memory traffic than reading it back).
  auto term = [&](const PairView& g, std::int32_t k, std::int32_t j, double xj, double yj, double vxj, double vyj,
                  double sign) ROCKSPH_INLINE {
    const std::int32_t i = g.i[k];
    const double rx = x[i] - xj, ry = y[i] - yj, r2 = rx * rx + ry * ry;
    const double vr = (vx[i] - vxj) * rx + (vy[i] - vyj) * ry;
    // Monaghan viscosity acts on approaching pairs only; a select, not a branch.
    const double mu = vr * (h / (r2 + eta2h2));
    const double pi_ij = (-av_c * mu + beta * mu * mu) * 2.0 / (rho[i] + rho[j]);
    const double visc = vr < 0 ? pi_ij : 0.0;
    const double inv = inv_rho[i] * inv_rho[j];
    const double txx = (sxx[i] + sxx[j]) * inv - visc;
    const double tyy = (syy[i] + syy[j]) * inv - visc;
    const double txy = (sxy[i] + sign * sxy[j]) * inv;
    g.tx[k] = txx * g.gx[k] + txy * g.gy[k];
    g.ty[k] = txy * g.gx[k] + tyy * g.gy[k];
    g.txy[k] = visc;  // free until the rates: the viscosity's share, for the energy bookkeeping
  };
  const PairView pv(pairs_), gv(ghosts_);
  const auto np = static_cast<std::int32_t>(pairs_.i.size());
  // Independent pairs: no thread waits for another between the two loops.
#pragma omp for simd schedule(simd : static) nowait
  for (std::int32_t k = 0; k < np; ++k) {
    const std::int32_t j = pv.j[k];
    term(pv, k, j, x[j], y[j], vx[j], vy[j], 1.0);
  }
  const auto ng = static_cast<std::int32_t>(ghosts_.i.size());
#pragma omp for schedule(static)
  for (std::int32_t k = 0; k < ng; ++k) {
    const std::int32_t code = gv.j[k], j = code % n;
    const Image im = mirror(code / n, x[j], y[j], vx[j], vy[j], walls_);
    term(gv, k, j, im.x, im.y, im.vx, im.vy, im.sxy_sign);
  }
}

// Unilateral walls (loading.contact / loading.bottom_contact = unilateral). A loading platen, or the
// plate under the specimen, can push but not pull. In the mirror treatment (SPEC.md §3) the wall
// *is* the ghosts: the only force it exerts on real particle i is the sum of i's ghost terms, and
// the only kinematic hold it has on i is the ghosts' share of i's velocity gradient. So contact is
// decided per real particle and per wall, from that force, and switching it off means dropping
// exactly those links, which turns i into a free-face particle like those of the lateral faces
// (no ghosts): the wall's traction on it is zero, and its strain rate no longer sees the wall
// either. Keeping the ghosts in the rate while dropping their force would let a receding wall
// keep stretching the top layer (and could fail it in tension), the very artefact in question.
//   - In contact, the wall acts as the bilateral mirror does, term for term and in the same order,
//     as long as the force it exerts on i (mass times the gathered ghost terms) pushes i into the
//     specimen (F_y <= 0 at the platen, >= 0 at the bottom). A compressed specimen never reaches
//     the other branch, so its results are the bilateral ones bit for bit.
//   - When that force would pull (tension across the interface), i lets go of that wall: the
//     wall's force on i is zero from this step on, and i's distance from the wall is recorded.
//   - i takes hold again when that distance has closed (the platen has caught up, or i has come
//     back), and from then on the first rule applies again, in the same step.
// Momentum: only real-ghost links are dropped; every real-real pair term is still applied to both
// particles with opposite signs, so the specimen's internal forces still sum to zero and its
// momentum changes only by the walls' forces, now compressive particle by particle. Energy: the
// rule never creates, scales or reverses a term, it only omits the wall's pull; and it re-engages
// only on contact (gap closed), so the wall never pushes a particle it is not touching — the
// complementarity of a unilateral contact (gap >= 0, pressure >= 0, gap x pressure = 0). The wall
// does work only by pushing, as the bilateral one does while pushing; what it no longer does is
// hold (and damp) the specimen through tension after a brittle drop.
void SphSolver::gather_unilateral_walls(std::int32_t i, double& ax, double& ay, long& releases) {
  const auto n = static_cast<std::int32_t>(p_.size());
  const PairView gv(ghosts_);
  unsigned char& rel = released_[i];
  const double gap_top = walls_.platen_y - p_.y[i], gap_bottom = p_.y[i];
  if ((rel & 1) && gap_top <= release_gap_top_[i]) rel &= static_cast<unsigned char>(~1u);
  if ((rel & 2) && gap_bottom <= release_gap_bottom_[i]) rel &= static_cast<unsigned char>(~2u);
  double f_top = 0, f_bottom = 0;  // the would-be force of each wall (over m^2)
  for (std::int32_t k = ghost_[i]; k < ghost_[i + 1]; ++k) {
    const int ym = (gv.j[k] / n) % 3;
    if (ym == my_top) f_top += gv.ty[k];
    if (ym == my_bottom) f_bottom += gv.ty[k];
  }
  if (walls_.unilateral_top && !(rel & 1) && f_top > 0) rel |= 1, release_gap_top_[i] = gap_top, ++releases;
  if (walls_.unilateral_bottom && !(rel & 2) && f_bottom < 0) rel |= 2, release_gap_bottom_[i] = gap_bottom, ++releases;
  double fy = 0;
  for (std::int32_t k = ghost_[i]; k < ghost_[i + 1]; ++k) {
    if (rel && skips_ghost(i, gv.j[k])) continue;
    ax += gv.tx[k], ay += gv.ty[k];
    fy += gv.ty[k];
  }
  wall_force_y_[i] = p_.mass * p_.mass * fy;
}

bool SphSolver::skips_ghost(std::int32_t i, std::int32_t code) const {
  const int ym = (code / static_cast<std::int32_t>(p_.size())) % 3;
  return (ym == my_top && (released_[i] & 1)) || (ym == my_bottom && (released_[i] & 2));
}

void SphSolver::kick_and_drift(double kick, double& d2max, long& releases) {
  const auto n = static_cast<std::int32_t>(p_.size());
  const PairView pv(pairs_), gv(ghosts_);
  const double m = p_.mass;
  double *vx = p_.vx.data(), *vy = p_.vy.data(), *x = p_.x.data(), *y = p_.y.data();
  const double *x_built = list_.x_built.data(), *y_built = list_.y_built.data();
  // Each thread's maximum and count, then the maximum and sum of those: exact in any order, so
  // deterministic. (A reduction clause on d2max, a reference, is refused by clang in an orphaned loop.)
  double local = 0;
  long local_releases = 0;
  const double v2_limit = v2_limit_;
  bool bad = false;  // a speed at or beyond c_p, or not finite (the comparison fails for NaN)
#pragma omp for schedule(static) nowait
  for (std::int32_t i = 0; i < n; ++i) {
    double ax = 0, ay = 0;
    double vis_x = 0, vis_y = 0;  // the viscosity's share of the real pairs' terms (energy only)
    for (std::int32_t k = first_[i]; k < first_[i + 1]; ++k) {
      ax += pv.tx[k], ay += pv.ty[k];
      vis_x -= pv.txy[k] * pv.gx[k], vis_y -= pv.txy[k] * pv.gy[k];
    }
    for (std::int32_t s = second_[i]; s < second_[i + 1]; ++s) {
      const std::int32_t k = second_ref_[s];
      ax -= pv.tx[k], ay -= pv.ty[k];
      vis_x += pv.txy[k] * pv.gx[k], vis_y += pv.txy[k] * pv.gy[k];
    }
    const double ax_pairs = ax, ay_pairs = ay;
    if (unilateral_) {
      gather_unilateral_walls(i, ax, ay, local_releases);
    } else {
      for (std::int32_t k = ghost_[i]; k < ghost_[i + 1]; ++k) ax += gv.tx[k], ay += gv.ty[k];
    }
    const double vx_old = vx[i], vy_old = vy[i];
    vx[i] += kick * (m * ax);
    vy[i] += kick * (m * ay);
    {  // A force F does kick F . v̄ on the kick from v(n - 1/2) to v(n + 1/2): exactly its share of ΔK.
      const double mean_vx = 0.5 * (vx_old + vx[i]), mean_vy = 0.5 * (vy_old + vy[i]);
      const double w = kick * m * m;  // force = m^2 x the gathered terms
      wall_work_[i] = w * ((ax - ax_pairs) * mean_vx + (ay - ay_pairs) * mean_vy);
      viscous_work_[i] = -w * (vis_x * mean_vx + vis_y * mean_vy);
    }
    bad |= !(vx[i] * vx[i] + vy[i] * vy[i] < v2_limit);
    x[i] += dt_ * vx[i];
    y[i] += dt_ * vy[i];
    const double dx = x[i] - x_built[i], dy = y[i] - y_built[i];
    local = std::max(local, dx * dx + dy * dy);
  }
#pragma omp critical(rocksph_d2max)
  {
    d2max = std::max(d2max, local);
    releases += local_releases;
    if (bad) kick_bad_ = true;
  }
#pragma omp barrier
}

ROCKSPH_SIMD_CLONES void SphSolver::pair_geometry_and_rates() {
  const auto n = static_cast<std::int32_t>(p_.size());
  const double *x = p_.x.data(), *y = p_.y.data(), *vx = p_.vx.data(), *vy = p_.vy.data();
  const HyperbolicKernel kernel = kernel_;  // a local copy: its constants stay in registers
  // A pair beyond the support gets a zero gradient (dphi = 0 for q >= 2), so every term it
  // feeds is zero: no branch, no compaction. The rate term (v_j - v_i) (x) grad_i W_ij is the
  // same for both particles of a pair (both factors flip sign).
  auto geometry = [&](const PairView& g, std::int32_t k, double xj, double yj, double dvx, double dvy) ROCKSPH_INLINE {
    const std::int32_t i = g.i[k];
    const double rx = x[i] - xj, ry = y[i] - yj, r2 = rx * rx + ry * ry;
    const double f = kernel.gradW_factor(std::sqrt(r2));
    const double gx = f * rx, gy = f * ry;
    g.gx[k] = gx, g.gy[k] = gy;
    g.tx[k] = dvx * gx, g.txy[k] = dvx * gy;
    g.tyx[k] = dvy * gx, g.ty[k] = dvy * gy;
  };
  const PairView pv(pairs_), gv(ghosts_);
  const auto np = static_cast<std::int32_t>(pairs_.i.size());
#pragma omp for simd schedule(simd : static) nowait
  for (std::int32_t k = 0; k < np; ++k) {
    const std::int32_t i = pv.i[k], j = pv.j[k];
    geometry(pv, k, x[j], y[j], vx[j] - vx[i], vy[j] - vy[i]);
  }
  const auto ng = static_cast<std::int32_t>(ghosts_.i.size());
#pragma omp for schedule(static)
  for (std::int32_t k = 0; k < ng; ++k) {
    const std::int32_t i = gv.i[k], code = gv.j[k], j = code % n;
    const Image im = mirror(code / n, x[j], y[j], vx[j], vy[j], walls_);
    geometry(gv, k, im.x, im.y, im.vx - vx[i], im.vy - vy[i]);
  }
}

void SphSolver::moment_matrices() {
  if (!params_.numerics.gradient_correction) return;
  const auto n = static_cast<std::int32_t>(p_.size());
  const double *x = p_.x.data(), *y = p_.y.data();
  // M^{ab} = sum_j V_j dW_ij/dx_i^a (x_j - x_i)^b = -sum_j V_j g^a r^b for either side of a pair
  // (g and r = x_i - x_j both flip sign with the side).
#pragma omp for schedule(static)
  for (std::int32_t i = 0; i < n; ++i) {
    double m[4] = {0, 0, 0, 0};
    auto add = [&](const PairGeometry& g, std::int32_t k, double vol, double rx, double ry) {
      m[0] -= vol * g.gx[k] * rx, m[1] -= vol * g.gx[k] * ry;
      m[2] -= vol * g.gy[k] * rx, m[3] -= vol * g.gy[k] * ry;
    };
    for (std::int32_t k = first_[i]; k < first_[i + 1]; ++k) {
      const std::int32_t j = pairs_.j[k];
      add(pairs_, k, volume_[j], x[i] - x[j], y[i] - y[j]);
    }
    for (std::int32_t s = second_[i]; s < second_[i + 1]; ++s) {
      const std::int32_t k = second_ref_[s], a = pairs_.i[k];
      add(pairs_, k, volume_[a], x[a] - x[i], y[a] - y[i]);
    }
    for (std::int32_t k = ghost_[i]; k < ghost_[i + 1]; ++k) {
      const std::int32_t code = ghosts_.j[k], j = code % n;
      if (unilateral_ && released_[i] && skips_ghost(i, code)) continue;  // a wall i has let go
      const Image im = mirror(code / n, x[j], y[j], 0.0, 0.0, walls_);
      add(ghosts_, k, volume_[j], x[i] - im.x, y[i] - im.y);
    }
    double* c = &correction_[4 * static_cast<std::size_t>(i)];
    const double det = m[0] * m[3] - m[1] * m[2];
    if (std::abs(det) > 1e-12) {
      c[0] = m[3] / det, c[1] = -m[1] / det, c[2] = -m[2] / det, c[3] = m[0] / det;
    } else {
      c[0] = 1, c[1] = 0, c[2] = 0, c[3] = 1;
    }
  }
}

// Defined after the pair passes it calls: clang refuses target_clones on a function already used.
SphSolver::SphSolver(const RunParams& params, Particles particles, BoundaryConfig boundaries, int threads)
    : params_(params),
      p_(std::move(particles)),
      boundaries_(boundaries),
      kernel_(params.geometry.h_over_dx * params.geometry.dx),
      threads_(threads > 0 ? threads : omp_get_max_threads()),
      strength_(particle_strength(params.material, 1.0)),
      rule_(make_failure_rule(params)) {
  const Elastic e(params.material);
  dt_ = params.numerics.dt;
  lambda_ = e.lambda;
  shear_ = e.shear;
  c_sound_ = e.p_wave;
  h_ = kernel_.h();
  eta2h2_ = params.numerics.av_eta * params.numerics.av_eta * h_ * h_;
  height_ = p_.ny * params.geometry.dx;
  walls_ = {p_.nx * params.geometry.dx, height_, params.loading.platen_velocity,
            params.loading.platen == Platen::bonded};
  walls_.unilateral_top = params.loading.contact == Contact::unilateral;
  walls_.unilateral_bottom = params.loading.bottom_contact == Contact::unilateral;
  unilateral_ = walls_.unilateral_top || walls_.unilateral_bottom;
  v2_limit_ = c_sound_ * c_sound_;
  stress_limit_ = lambda_ + 2 * shear_;
  rho_lo_ = 0.5 * params.material.density, rho_hi_ = 2.0 * params.material.density;
  max_candidates_ =
      candidate_bound(kernel_.support() + params.geometry.skin_over_dx * params.geometry.dx, params.geometry.dx);
  const std::size_t n = p_.size();
  if (unilateral_) {
    released_.assign(n, 0);
    release_gap_top_.assign(n, 0.0);
    release_gap_bottom_.assign(n, 0.0);
    wall_force_y_.assign(n, 0.0);
  }
  correction_.assign(4 * n, 0.0);
  ae_flag_.assign(n, 0);
  const FailureRuleInfo& rule_info = failure_rule_info(params.material.rule);
  if (params.material.failure && rule_info.onset_length) {
    onset_ = NonlocalAverage(p_.nx, p_.ny, params.geometry.dx, rule_info.onset_length(params));
    rate_.assign(3 * n, 0.0);
    effective_.assign(3 * n, 0.0);
    row_sums_.assign(3 * n, 0.0);
    nonlocal_ = true;
  }
  wall_work_.assign(n, 0.0), viscous_work_.assign(n, 0.0), drop_energy_.assign(n, 0.0), drop_lag_.assign(n, 0.0);
  youngs_ = params.material.youngs, poisson_ = params.material.poisson;
  volume_.assign(n, 0.0);
  inv_rho_.assign(n, 0.0);
  list_ = build_neighbours(p_, walls_, boundaries_, kernel_.support(), params.geometry.skin_over_dx * params.geometry.dx,
                           max_candidates_);
  rebuild_pairs();
#pragma omp parallel num_threads(threads_)
  {
    refresh_density_terms();
    pair_geometry_and_rates();
    moment_matrices();
  }
}

// Velocity gradient L^{ab} = sum_j V_j (v_j - v_i)^a dW/dx^b of particle i, gathered in the fixed
// order first, second, ghost links; with the gradient correction L <- L (M^-1)^T.
ROCKSPH_INLINE inline SphSolver::VelocityGradient SphSolver::velocity_gradient(std::int32_t i, const double* volume,
                                                                               const PairView& pv, const PairView& gv,
                                                                               bool correct) const {
  const auto n = static_cast<std::int32_t>(p_.size());
  double lxx = 0, lxy = 0, lyx = 0, lyy = 0;
  auto add = [&](const PairView& g, std::int32_t k, double vol) ROCKSPH_INLINE {
    lxx += vol * g.tx[k], lxy += vol * g.txy[k], lyx += vol * g.tyx[k], lyy += vol * g.ty[k];
  };
  for (std::int32_t k = first_[i]; k < first_[i + 1]; ++k) add(pv, k, volume[pv.j[k]]);
  for (std::int32_t s = second_[i]; s < second_[i + 1]; ++s) add(pv, second_ref_[s], volume[pv.i[second_ref_[s]]]);
  if (unilateral_ && released_[i]) {  // a wall i has let go: a free face, as the lateral ones
    for (std::int32_t k = ghost_[i]; k < ghost_[i + 1]; ++k)
      if (!skips_ghost(i, gv.j[k])) add(gv, k, volume[gv.j[k] % n]);
  } else {
    for (std::int32_t k = ghost_[i]; k < ghost_[i + 1]; ++k) add(gv, k, volume[gv.j[k] % n]);
  }
  if (correct) {
    const double* c = &correction_[4 * static_cast<std::size_t>(i)];
    const double a = lxx * c[0] + lxy * c[1], b = lxx * c[2] + lxy * c[3];
    const double d = lyx * c[0] + lyy * c[1], f = lyx * c[2] + lyy * c[3];
    lxx = a, lxy = b, lyx = d, lyy = f;
  }
  return {lxx, lxy, lyx, lyy};
}

// The failure rule on particle i's trial stress (replaced by the rule's stress); its state, the
// energy the map released and the leap-frog's share of it; returns the step's event flags.
ROCKSPH_INLINE inline unsigned char SphSolver::apply_failure_rule(std::int32_t i, double exx, double eyy, double exy,
                                                                  const double* volume, bool paper_rule,
                                                                  const Stress2* onset, Stress2& sigma) {
  // The paper's rule is called directly (the same map as through rule_, bit for bit): through the
  // virtual call the bench's step was slower, best of 4 runs 7.3 against 8.0 M particle-steps/s
  // (docs/measurements.md, 2026-12-17).
  const Stress2 trial = sigma;
  const Strength strength = strength_.with_cohesion(p_.cohesion[i]);
  const DropResult r = paper_rule ? stress_drop_unchecked(trial, strength, p_.state[i])
                       : onset    ? rule_->drop_nonlocal(trial, *onset, strength, p_.state[i])
                                  : rule_->drop(trial, strength, p_.state[i]);
  unsigned char flag = 0;
  // The energy the map released: (w(trial) − w(after)) V, V = m/ρ (SPEC.md §11); an untouched
  // stress releases none. And the leap-frog's share of the drop (StepEnergy::drop_lag).
  if (r.stress.sx != trial.sx || r.stress.sy != trial.sy || r.stress.txy != trial.txy) {
    drop_energy_[i] = released_energy(trial, r.stress, youngs_, poisson_, p_.mass / p_.rho[i]);
    drop_lag_[i] = -0.5 * dt_ * volume[i] *
                   (exx * (trial.sx - r.stress.sx) + eyy * (trial.sy - r.stress.sy) + 2 * exy * (trial.txy - r.stress.txy));
    flag |= flag_dropped;
  }
  sigma = r.stress;
  p_.state[i] = r.state;
  if (r.event == FailureEvent::tensile) flag |= flag_ae_tensile;
  if (r.event == FailureEvent::shear) flag |= flag_ae_shear;
  if (r.event == FailureEvent::mode_change) flag |= flag_mode_change;
  if (r.capped) flag |= flag_capped;
  return flag;
}

// A stress component at the P-wave modulus or a density outside (rho0/2, 2 rho0), or either not
// finite (NaN fails every comparison): the bounds of step()'s NumericalInstability.
static ROCKSPH_INLINE inline bool out_of_bounds(const Stress2& s, double rho, double slim, double rho_lo, double rho_hi) {
  return !(std::abs(s.sx) < slim && std::abs(s.sy) < slim && std::abs(s.txy) < slim && rho > rho_lo && rho < rho_hi);
}

void SphSolver::update_stress() {
  const auto n = static_cast<std::int32_t>(p_.size());
  const bool jaumann = params_.numerics.jaumann;
  const bool failure = params_.material.failure;
  const bool paper_rule = params_.material.rule == FailureRuleIndex{};
  const bool correct = params_.numerics.gradient_correction;
  const double* volume = volume_.data();
  const double slim = stress_limit_, rho_lo = rho_lo_, rho_hi = rho_hi_;
  bool bad = false;  // a stress or density out of bounds, or not finite
  const PairView pv(pairs_), gv(ghosts_);
#pragma omp for schedule(static)
  for (std::int32_t i = 0; i < n; ++i) {
    const VelocityGradient L = velocity_gradient(i, volume, pv, gv, correct);
    const double exx = L.xx, eyy = L.yy, exy = 0.5 * (L.xy + L.yx);
    // Hooke's rate (Eq. 4) from the stress (sx, sy, txy) at n: sigma(n + 1) = sigma(n) + dt rate.
    auto advance = [&](double sx, double sy, double txy) ROCKSPH_INLINE {
      double dsxx = (lambda_ + 2 * shear_) * exx + lambda_ * eyy;
      double dsyy = lambda_ * exx + (lambda_ + 2 * shear_) * eyy;
      double dsxy = 2 * shear_ * exy;
      if (jaumann) {  // objective rate: sigma Omega^T + Omega sigma, Omega_xy = (dvx/dy - dvy/dx)/2
        const double w = 0.5 * (L.xy - L.yx);
        dsxx += 2 * txy * w;
        dsyy -= 2 * txy * w;
        dsxy += w * (sy - sx);
      }
      return Stress2{sx + dt_ * dsxx, sy + dt_ * dsyy, txy + dt_ * dsxy};
    };
    // Continuity (Eq. 3): d rho / dt = -rho div v, with the same gradient as the strain rate.
    p_.rho[i] -= dt_ * p_.rho[i] * (L.xx + L.yy);
    Stress2 sigma = advance(p_.sxx[i], p_.syy[i], p_.sxy[i]);
    if (ghost_[i + 1] > ghost_[i]) wall_work_[i] += ghost_stress_power(i, volume, sigma.sx, sigma.sy, sigma.txy);
    if (nonlocal_) {  // the rule waits for every effective stress: failure_pass()
      // The trial stress waits in p_ (this pass reads only particle i's own stress, and the next
      // reads only effective_), the strain rate in rate_ for the drop's energy.
      const std::size_t k = 3 * static_cast<std::size_t>(i);
      double *e = &rate_[k], *f = &effective_[k];
      const Stress2 effective = advance(f[0], f[1], f[2]);
      p_.sxx[i] = sigma.sx, p_.syy[i] = sigma.sy, p_.sxy[i] = sigma.txy, e[0] = exx, e[1] = eyy, e[2] = exy;
      f[0] = effective.sx, f[1] = effective.sy, f[2] = effective.txy;
      continue;
    }
    const unsigned char flag = failure ? apply_failure_rule(i, exx, eyy, exy, volume, paper_rule, nullptr, sigma) : 0;
    p_.sxx[i] = sigma.sx, p_.syy[i] = sigma.sy, p_.sxy[i] = sigma.txy;
    ae_flag_[i] = flag;
    bad |= out_of_bounds(sigma, p_.rho[i], slim, rho_lo, rho_hi);
  }
  if (nonlocal_) failure_pass();  // after the loop's barrier: every effective stress is in effective_
  // After the loop's barrier; read once the step's parallel region has ended.
  if (bad) {
#pragma omp critical(rocksph_unstable)
    stress_bad_ = true;
  }
}

void SphSolver::failure_pass() {
  const auto n = static_cast<std::int32_t>(p_.size());
  const double* volume = volume_.data();
  const double slim = stress_limit_, rho_lo = rho_lo_, rho_hi = rho_hi_;
  bool bad = false;
#pragma omp for schedule(static)
  for (std::int32_t i = 0; i < n; ++i) onset_.row_sum(i, effective_.data(), &row_sums_[3 * static_cast<std::size_t>(i)]);
#pragma omp for schedule(static)
  for (std::int32_t i = 0; i < n; ++i) {
    const double* e = &rate_[3 * static_cast<std::size_t>(i)];
    Stress2 sigma{p_.sxx[i], p_.syy[i], p_.sxy[i]};  // the trial stress of update_stress()
    const Stress2 onset = onset_.average(i, row_sums_.data());
    ae_flag_[i] = apply_failure_rule(i, e[0], e[1], e[2], volume, false, &onset, sigma);
    p_.sxx[i] = sigma.sx, p_.syy[i] = sigma.sy, p_.sxy[i] = sigma.txy;
    bad |= out_of_bounds(sigma, p_.rho[i], slim, rho_lo, rho_hi);  // the stress of the rule
  }
  if (bad) {
#pragma omp critical(rocksph_unstable)
    stress_bad_ = true;
  }
}


double SphSolver::ghost_stress_power(std::int32_t i, const double* volume, double sxx, double syy,
                                     double sxy) const {
  const auto n = static_cast<std::int32_t>(p_.size());
  double lxx = 0, lxy = 0, lyx = 0, lyy = 0;
  for (std::int32_t k = ghost_[i]; k < ghost_[i + 1]; ++k) {
    if (unilateral_ && released_[i] && skips_ghost(i, ghosts_.j[k])) continue;
    const double vol = volume[ghosts_.j[k] % n];
    lxx += vol * ghosts_.tx[k], lxy += vol * ghosts_.txy[k], lyx += vol * ghosts_.tyx[k], lyy += vol * ghosts_.ty[k];
  }
  if (params_.numerics.gradient_correction) {  // the same L (M^-1)^T as the whole gradient's
    const double* c = &correction_[4 * static_cast<std::size_t>(i)];
    const double a = lxx * c[0] + lxy * c[1], b = lxx * c[2] + lxy * c[3];
    const double d = lyx * c[0] + lyy * c[1], f = lyx * c[2] + lyy * c[3];
    lxx = a, lxy = b, lyx = d, lyy = f;
  }
  // σ̄ : ε̇ with σ̄ the step's mean stress: for the Hooke rate, Δt σ̄ : ε̇ is exactly the change of w.
  const double mxx = 0.5 * (p_.sxx[i] + sxx), myy = 0.5 * (p_.syy[i] + syy), mxy = 0.5 * (p_.sxy[i] + sxy);
  return dt_ * volume[i] * (mxx * lxx + myy * lyy + mxy * (lxy + lyx));
}

void SphSolver::sum_work() {
  energy_.wall_work = 0, energy_.viscous = 0;
  const std::size_t n = p_.size();
  for (std::size_t i = 0; i < n; ++i) {
    energy_.wall_work += wall_work_[i];
    energy_.viscous += viscous_work_[i];
  }
}

double SphSolver::kinetic_energy() const {
  double k = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) k += p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i];
  return 0.5 * p_.mass * k;
}

double SphSolver::elastic_energy() const {
  double w = 0;
  for (std::size_t i = 0; i < p_.size(); ++i)
    w += elastic_energy_density({p_.sxx[i], p_.syy[i], p_.sxy[i]}, youngs_, poisson_) / p_.rho[i];
  return p_.mass * w;
}

void SphSolver::throw_instability() const {
  std::ostringstream os;
  os.precision(4);
  os << "numerical instability at step " << step_ << ": ";
  if (!list_failure_.empty()) {
    const std::string prefix = "numerical instability: ";
    const bool own = list_failure_.rfind(prefix, 0) == 0;
    throw NumericalInstability(os.str() + (own ? list_failure_.substr(prefix.size()) : list_failure_));
  }
  const auto n = static_cast<std::int32_t>(p_.size());
  const double c = std::sqrt(v2_limit_);
  for (std::int32_t i = 0; i < n; ++i) {
    const double v2 = p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i];
    if (kick_bad_ && !(v2 < v2_limit_)) {
      os << "particle " << i << " moves at " << std::sqrt(v2) << " m/s, not below the P-wave speed " << c
         << " m/s (velocity (" << p_.vx[i] << ", " << p_.vy[i] << "); time step or artificial viscosity?)";
      throw NumericalInstability(os.str());
    }
    const double st[3] = {p_.sxx[i], p_.syy[i], p_.sxy[i]};
    const char* name[3] = {"sxx", "syy", "sxy"};
    for (int k = 0; k < 3 && stress_bad_; ++k) {
      if (!(std::abs(st[k]) < stress_limit_)) {
        os << "particle " << i << " has stress " << name[k] << " = " << st[k] << " Pa, not below the P-wave modulus "
           << stress_limit_ << " Pa in magnitude";
        throw NumericalInstability(os.str());
      }
    }
    if (stress_bad_ && !(p_.rho[i] > rho_lo_ && p_.rho[i] < rho_hi_)) {
      os << "particle " << i << " has density " << p_.rho[i] << " kg/m^3, outside (" << rho_lo_ << ", " << rho_hi_
         << ")";
      throw NumericalInstability(os.str());
    }
  }
  os << "a bound was exceeded";  // not reached: a flag is set only with a particle out of bounds
  throw NumericalInstability(os.str());
}

// Serial, in particle order: the event list is the same on any thread count.
void SphSolver::sweep_events(StepEvents& events) {
  const auto n = static_cast<std::int32_t>(p_.size());
  events.ae_particles.clear();
  events.ae_modes.clear();
  events.ae_energies.clear();
  events.mode_changes = 0;
  energy_.drops = 0, energy_.drop_lag = 0;
  events.capped_particles.clear();
  for (std::int32_t i = 0; i < n; ++i) {
    const unsigned char f = ae_flag_[i];
    if (f == 0) continue;
    if (f & flag_dropped) {  // in particle order: the sums are the same on any thread count
      energy_.drops += drop_energy_[i];
      energy_.drop_lag += drop_lag_[i];
    }
    if (f & (flag_ae_tensile | flag_ae_shear)) {
      events.ae_particles.push_back(i);
      events.ae_modes.push_back((f & flag_ae_tensile) ? FailureState::tensile : FailureState::shear);
      events.ae_energies.push_back((f & flag_dropped) ? drop_energy_[i] : 0.0);
      p_.fail_step[i] = step_;
    }
    if (f & flag_mode_change) ++events.mode_changes;
    if (f & flag_capped) events.capped_particles.push_back(i);
  }
}

std::size_t SphSolver::memory_bytes() const {
  std::size_t b = 0;
  auto add = [&](const auto& v) { b += v.capacity() * sizeof(v[0]); };
  for (const auto* v : {&p_.x, &p_.y, &p_.x0, &p_.y0, &p_.vx, &p_.vy, &p_.rho, &p_.sxx, &p_.syy, &p_.sxy,
                        &p_.cohesion, &correction_, &volume_, &inv_rho_, &wall_work_, &viscous_work_, &drop_energy_, &drop_lag_, &list_.x_built, &list_.y_built,
                        &release_gap_top_, &release_gap_bottom_, &wall_force_y_, &rate_, &effective_, &row_sums_})
    add(*v);
  for (const PairGeometry* g : {&pairs_, &ghosts_}) {
    add(g->i), add(g->j);
    for (const auto* v : {&g->gx, &g->gy, &g->tx, &g->ty, &g->txy, &g->tyx}) add(*v);
  }
  add(p_.state), add(p_.fail_step), add(list_.offset), add(list_.entry), add(first_), add(second_), add(second_ref_);
  add(ghost_), add(ae_flag_), add(released_);
  return b;
}

// One parallel region per step: the team stays together through every pass, and the barriers
// between passes replace the fork and join of a region per loop.
void SphSolver::step(StepEvents& events) {
  const double kick = step_ == 0 ? 0.5 * dt_ : dt_;  // v(1/2) = v(0) + dt/2 a(0)
  double d2max = 0;
  long releases = 0;
#pragma omp parallel num_threads(threads_)
  {
    // 1. a(n) and the leap-frog update to v(n + 1/2), x(n + 1).
    pair_forces();
    kick_and_drift(kick, d2max, releases);
    // 2. The platen moves; the neighbour list is rebuilt if the skin no longer covers the motion.
#pragma omp single
    {
      ++step_;
      walls_.platen_y = height_ - walls_.platen_velocity * time();
      // An unstable step keeps its list (the passes below stay bounded) and throws after the region.
      if (!kick_bad_ && exceeds_skin(list_, walls_, d2max)) {
        try {
          list_ = build_neighbours(p_, walls_, boundaries_, kernel_.support(), list_.skin, max_candidates_);
          rebuild_pairs();
          ++rebuilds_;
        } catch (const std::exception& e) {  // nothing may leave a parallel region
          list_failure_ = e.what();
        }
      }
    }
    // 3. Gradients at x(n + 1), then sigma(n + 1) and rho(n + 1) with the stress-drop map.
    pair_geometry_and_rates();
    moment_matrices();
    update_stress();
    refresh_density_terms();  // rho(n + 1) for the next step's sums, after every read of the old ones
  }
  releases_ += releases;
  if (kick_bad_ || stress_bad_ || !list_failure_.empty()) throw_instability();
  sweep_events(events);
  sum_work();
}

}  // namespace rocksph
