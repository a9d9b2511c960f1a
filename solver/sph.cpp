#include "solver/sph.hpp"

#include <omp.h>

#include <cmath>
#include <numbers>

#include "solver/stress_drop.hpp"

namespace rocksph {

namespace {
// Per-particle outcome of one step's failure check; the AE mode comes from the event, not the
// state (a particle failing in tension and shear in one call is shear-failed with a tensile event).
constexpr unsigned char flag_ae_tensile = 1, flag_ae_shear = 2, flag_mode_change = 4, flag_capped = 8;
double radians(double deg) { return deg * std::numbers::pi / 180.0; }
}  // namespace

SphSolver::SphSolver(const RunParams& params, Particles particles, BoundaryConfig boundaries, int threads)
    : params_(params),
      p_(std::move(particles)),
      boundaries_(boundaries),
      kernel_(params.geometry.h_over_dx * params.geometry.dx),
      threads_(threads > 0 ? threads : omp_get_max_threads()) {
  const Elastic e(params.material);
  dt_ = params.numerics.dt;
  lambda_ = e.lambda;
  shear_ = e.shear;
  c_sound_ = e.p_wave;
  h_ = kernel_.h();
  height_ = p_.ny * params.geometry.dx;
  phi0_ = radians(params.material.phi0_deg);
  phi1_ = radians(params.material.phi1_deg);
  trig_ = friction_trig(phi0_, phi1_);
  walls_ = {p_.nx * params.geometry.dx, height_, params.loading.platen_velocity,
            params.loading.platen == Platen::bonded};
  list_ = build_neighbours(p_, walls_, boundaries_, kernel_.support(), params.geometry.skin_over_dx * params.geometry.dx);
  const std::size_t n = p_.size();
  count_.assign(n, 0);
  pair_entry_.resize(list_.pairs());
  pair_gx_.resize(list_.pairs());
  pair_gy_.resize(list_.pairs());
  pair_rx_.resize(list_.pairs());
  pair_ry_.resize(list_.pairs());
    pair_mu_.resize(list_.pairs());
  correction_.assign(4 * n, 0.0);
  ax_.assign(n, 0.0);
  ay_.assign(n, 0.0);
  ae_flag_.assign(n, 0);
  volume_.assign(n, 0.0);
  inv_rho_.assign(n, 0.0);
  refresh_density_terms();
  update_geometry();
}

void SphSolver::refresh_density_terms() {
  const auto n = static_cast<std::int32_t>(p_.size());
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::int32_t i = 0; i < n; ++i) {
    inv_rho_[i] = 1.0 / p_.rho[i];
    volume_[i] = p_.mass * inv_rho_[i];
  }
}

void SphSolver::update_geometry() {
  const auto n = static_cast<std::int32_t>(p_.size());
  const double support2 = kernel_.support() * kernel_.support();
  const double eta2h2 = params_.numerics.av_eta * params_.numerics.av_eta * h_ * h_;
  const bool correct = params_.numerics.gradient_correction;
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::int32_t i = 0; i < n; ++i) {
    const std::int32_t begin = list_.offset[i], end = list_.offset[i + 1];
    const double xi = p_.x[i], yi = p_.y[i];
    std::int32_t slot = begin;
    double m00 = 0, m01 = 0, m10 = 0, m11 = 0;
    for (std::int32_t e = begin; e < end; ++e) {
      const std::int32_t code = list_.entry[e];
      double xj, yj;
      if (code < n) {
        xj = p_.x[code], yj = p_.y[code];
      } else {
        const Image g = mirror(code / n, p_.x[code % n], p_.y[code % n], 0.0, 0.0, walls_);
        xj = g.x, yj = g.y;
      }
      const double rx = xi - xj, ry = yi - yj;
      const double r2 = rx * rx + ry * ry;
      // Branch-free compaction: every candidate is written to the next slot, which only advances
      // for a pair inside the support (about 20 of the 36 candidates on the lattice).
      const double f = kernel_.gradW_factor(std::sqrt(r2));
      pair_entry_[slot] = code;
      pair_gx_[slot] = f * rx;
      pair_gy_[slot] = f * ry;
      pair_rx_[slot] = rx;
      pair_ry_[slot] = ry;
      pair_mu_[slot] = h_ / (r2 + eta2h2);
      const bool inside = r2 < support2;
      slot += inside;
      if (correct && inside) {  // M^{ab} = sum_j V_j dW/dx^a (x_j - x_i)^b
        const double vol = volume_[code < n ? code : code % n];
        m00 -= vol * f * rx * rx;
        m01 -= vol * f * rx * ry;
        m10 -= vol * f * ry * rx;
        m11 -= vol * f * ry * ry;
      }
    }
    count_[i] = slot - begin;
    double* c = &correction_[4 * static_cast<std::size_t>(i)];
    const double det = m00 * m11 - m01 * m10;
    if (correct && std::abs(det) > 1e-12) {
      c[0] = m11 / det, c[1] = -m01 / det, c[2] = -m10 / det, c[3] = m00 / det;
    } else {
      c[0] = 1, c[1] = 0, c[2] = 0, c[3] = 1;
    }
  }
}

void SphSolver::compute_acceleration() {
  const auto n = static_cast<std::int32_t>(p_.size());
  const double av_c = params_.numerics.av_alpha * c_sound_, beta = params_.numerics.av_beta;
  const double m = p_.mass;
  // Raw pointers so that the compiler keeps them in registers across the pair loop.
  const double *vx = p_.vx.data(), *vy = p_.vy.data(), *rho = p_.rho.data(), *inv_rho = inv_rho_.data();
  const double *sxx = p_.sxx.data(), *syy = p_.syy.data(), *sxy = p_.sxy.data();
  const double *gxs = pair_gx_.data(), *gys = pair_gy_.data(), *rxs = pair_rx_.data(), *rys = pair_ry_.data();
  const double* mus = pair_mu_.data();
  const std::int32_t* entries = pair_entry_.data();
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::int32_t i = 0; i < n; ++i) {
    const double rho_i = rho[i], inv_rho_i = inv_rho[i], vxi = vx[i], vyi = vy[i];
    const double sxx_i = sxx[i], syy_i = syy[i], sxy_i = sxy[i];
    double ax = 0, ay = 0;
    const std::int32_t begin = list_.offset[i], end = begin + count_[i];
    for (std::int32_t e = begin; e < end; ++e) {
      const std::int32_t code = entries[e];
      std::int32_t j = code;
      double vxj, vyj, sign = 1.0;
      if (code < n) {
        vxj = vx[j], vyj = vy[j];
      } else {
        j = code % n;
        const Image g = mirror(code / n, p_.x[j], p_.y[j], vx[j], vy[j], walls_);
        vxj = g.vx, vyj = g.vy, sign = g.sxy_sign;
      }
      const double rx = rxs[e], ry = rys[e];
      const double vr = (vxi - vxj) * rx + (vyi - vyj) * ry;
      // Monaghan viscosity acts on approaching pairs only; a select, not a branch.
      const double mu = vr * mus[e];
      const double pi_ij = (-av_c * mu + beta * mu * mu) * 2.0 / (rho_i + rho[j]);
      const double visc = vr < 0 ? pi_ij : 0.0;
      const double inv = inv_rho_i * inv_rho[j];
      const double txx = (sxx_i + sxx[j]) * inv - visc;
      const double tyy = (syy_i + syy[j]) * inv - visc;
      const double txy = (sxy_i + sign * sxy[j]) * inv;
      const double gx = gxs[e], gy = gys[e];
      ax += txx * gx + txy * gy;
      ay += txy * gx + tyy * gy;
    }
    ax_[i] = m * ax;
    ay_[i] = m * ay;
  }
}

void SphSolver::update_stress(StepEvents& events) {
  const auto n = static_cast<std::int32_t>(p_.size());
  const bool jaumann = params_.numerics.jaumann;
  const bool failure = params_.material.failure;
  const double k1 = params_.material.k1, k2 = params_.material.k2;
  const double *vx = p_.vx.data(), *vy = p_.vy.data(), *volume = volume_.data();
  const double *gxs = pair_gx_.data(), *gys = pair_gy_.data();
  const std::int32_t* entries = pair_entry_.data();
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::int32_t i = 0; i < n; ++i) {
    // Velocity gradient L^{ab} = sum_j V_j (v_j - v_i)^a dW/dx^b.
    double lxx = 0, lxy = 0, lyx = 0, lyy = 0;
    const double vxi = vx[i], vyi = vy[i];
    const std::int32_t begin = list_.offset[i], end = begin + count_[i];
    for (std::int32_t e = begin; e < end; ++e) {
      const std::int32_t code = entries[e];
      std::int32_t j = code;
      double vxj, vyj;
      if (code < n) {
        vxj = vx[j], vyj = vy[j];
      } else {
        j = code % n;
        const Image g = mirror(code / n, p_.x[j], p_.y[j], vx[j], vy[j], walls_);
        vxj = g.vx, vyj = g.vy;
      }
      const double vol = volume[j];
      const double dvx = vol * (vxj - vxi), dvy = vol * (vyj - vyi);
      const double gx = gxs[e], gy = gys[e];
      lxx += dvx * gx;
      lxy += dvx * gy;
      lyx += dvy * gx;
      lyy += dvy * gy;
    }
    if (params_.numerics.gradient_correction) {  // L <- L (M^-1)^T
      const double* c = &correction_[4 * static_cast<std::size_t>(i)];
      const double a = lxx * c[0] + lxy * c[1], b = lxx * c[2] + lxy * c[3];
      const double d = lyx * c[0] + lyy * c[1], f = lyx * c[2] + lyy * c[3];
      lxx = a, lxy = b, lyx = d, lyy = f;
    }
    const double exx = lxx, eyy = lyy, exy = 0.5 * (lxy + lyx);
    double dsxx = (lambda_ + 2 * shear_) * exx + lambda_ * eyy;
    double dsyy = lambda_ * exx + (lambda_ + 2 * shear_) * eyy;
    double dsxy = 2 * shear_ * exy;
    if (jaumann) {  // objective rate: sigma Omega^T + Omega sigma, Omega_xy = (dvx/dy - dvy/dx)/2
      const double w = 0.5 * (lxy - lyx);
      dsxx += 2 * p_.sxy[i] * w;
      dsyy -= 2 * p_.sxy[i] * w;
      dsxy += w * (p_.syy[i] - p_.sxx[i]);
    }
    p_.rho[i] -= dt_ * p_.rho[i] * (lxx + lyy);
    double sxx = p_.sxx[i] + dt_ * dsxx;
    double syy = p_.syy[i] + dt_ * dsyy;
    double sxy = p_.sxy[i] + dt_ * dsxy;
    unsigned char flag = 0;
    if (failure) {
      const Strength s{p_.cohesion[i], phi0_, phi1_, k1, k2};
      const DropResult r = stress_drop_unchecked(Stress2{sxx, syy, sxy}, s, p_.state[i], trig_);
      sxx = r.stress.sx, syy = r.stress.sy, sxy = r.stress.txy;
      p_.state[i] = r.state;
      if (r.event == FailureEvent::tensile) flag |= flag_ae_tensile;
      if (r.event == FailureEvent::shear) flag |= flag_ae_shear;
      if (r.event == FailureEvent::mode_change) flag |= flag_mode_change;
      if (r.capped) flag |= flag_capped;
    }
    p_.sxx[i] = sxx, p_.syy[i] = syy, p_.sxy[i] = sxy;
    ae_flag_[i] = flag;
  }
  // Serial sweep in particle order: the event list is the same on any thread count.
  events.ae_particles.clear();
  events.ae_modes.clear();
  events.mode_changes = 0;
  events.capped_particles.clear();
  for (std::int32_t i = 0; i < n; ++i) {
    const unsigned char f = ae_flag_[i];
    if (f == 0) continue;
    if (f & (flag_ae_tensile | flag_ae_shear)) {
      events.ae_particles.push_back(i);
      events.ae_modes.push_back((f & flag_ae_tensile) ? FailureState::tensile : FailureState::shear);
      p_.fail_step[i] = step_;
    }
    if (f & flag_mode_change) ++events.mode_changes;
    if (f & flag_capped) events.capped_particles.push_back(i);
  }
  refresh_density_terms();  // rho(n + 1) for the next step's sums; no thread reads a rho being written
}

std::size_t SphSolver::memory_bytes() const {
  std::size_t b = 0;
  auto add = [&](const auto& v) { b += v.capacity() * sizeof(v[0]); };
  for (const auto* v : {&p_.x, &p_.y, &p_.x0, &p_.y0, &p_.vx, &p_.vy, &p_.rho, &p_.sxx, &p_.syy, &p_.sxy,
                        &p_.cohesion, &pair_gx_, &pair_gy_, &pair_rx_, &pair_ry_, &pair_mu_, &correction_, &ax_,
                        &ay_, &volume_, &inv_rho_, &list_.x_built, &list_.y_built})
    add(*v);
  add(p_.state), add(p_.fail_step), add(list_.offset), add(list_.entry), add(count_), add(pair_entry_), add(ae_flag_);
  return b;
}

void SphSolver::step(StepEvents& events) {
  compute_acceleration();
  const auto n = static_cast<std::int32_t>(p_.size());
  const double kick = step_ == 0 ? 0.5 * dt_ : dt_;  // v(1/2) = v(0) + dt/2 a(0)
  for (std::int32_t i = 0; i < n; ++i) {
    p_.vx[i] += kick * ax_[i];
    p_.vy[i] += kick * ay_[i];
    p_.x[i] += dt_ * p_.vx[i];
    p_.y[i] += dt_ * p_.vy[i];
  }
  ++step_;
  walls_.platen_y = height_ - params_.loading.platen_velocity * time();
  if (needs_rebuild(list_, p_, walls_)) {
    list_ = build_neighbours(p_, walls_, boundaries_, kernel_.support(), list_.skin);
    pair_entry_.resize(list_.pairs());
    pair_gx_.resize(list_.pairs());
    pair_gy_.resize(list_.pairs());
    pair_rx_.resize(list_.pairs());
    pair_ry_.resize(list_.pairs());
    pair_mu_.resize(list_.pairs());
    ++rebuilds_;
  }
  update_geometry();
  update_stress(events);
}

}  // namespace rocksph
