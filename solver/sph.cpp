#include "solver/sph.hpp"

#include <omp.h>

#include <cmath>
#include <numbers>

#include "solver/stress_drop.hpp"

namespace rocksph {

namespace {
constexpr unsigned char flag_ae = 1, flag_mode_change = 2, flag_capped = 4;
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
  correction_.assign(4 * n, 0.0);
  ax_.assign(n, 0.0);
  ay_.assign(n, 0.0);
  ae_flag_.assign(n, 0);
  update_geometry();
}

void SphSolver::update_geometry() {
  const auto n = static_cast<std::int32_t>(p_.size());
  const double support2 = kernel_.support() * kernel_.support();
  const bool correct = params_.numerics.gradient_correction;
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::int32_t i = 0; i < n; ++i) {
    const std::int32_t begin = list_.offset[i], end = list_.offset[i + 1];
    std::int32_t slot = begin;
    double m00 = 0, m01 = 0, m10 = 0, m11 = 0;
    for (std::int32_t e = begin; e < end; ++e) {
      const std::int32_t code = list_.entry[e];
      const std::int32_t j = code < n ? code : code % n, kind = code < n ? 0 : code / n;
      double xj = p_.x[j], yj = p_.y[j];
      if (kind != 0) {
        const Image g = mirror(kind, xj, yj, 0.0, 0.0, walls_);
        xj = g.x;
        yj = g.y;
      }
      const double rx = p_.x[i] - xj, ry = p_.y[i] - yj;
      const double r2 = rx * rx + ry * ry;
      if (r2 >= support2) continue;
      const double f = kernel_.gradW_factor(std::sqrt(r2));
      pair_entry_[slot] = code;
      pair_gx_[slot] = f * rx;
      pair_gy_[slot] = f * ry;
      pair_rx_[slot] = rx;
      pair_ry_[slot] = ry;
      ++slot;
      if (correct) {  // M^{ab} = sum_j V_j dW/dx^a (x_j - x_i)^b
        const double vol = p_.mass / p_.rho[j];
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
  const double alpha = params_.numerics.av_alpha, beta = params_.numerics.av_beta;
  const double eta2h2 = params_.numerics.av_eta * params_.numerics.av_eta * h_ * h_;
  const double m = p_.mass;
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::int32_t i = 0; i < n; ++i) {
    const double rho_i = p_.rho[i];
    const double sxx_i = p_.sxx[i], syy_i = p_.syy[i], sxy_i = p_.sxy[i];
    double ax = 0, ay = 0;
    const std::int32_t begin = list_.offset[i], end = begin + count_[i];
    for (std::int32_t e = begin; e < end; ++e) {
      const std::int32_t code = pair_entry_[e];
      const std::int32_t j = code < n ? code : code % n, kind = code < n ? 0 : code / n;
      double vxj = p_.vx[j], vyj = p_.vy[j], sign = 1.0;
      if (kind != 0) {
        const Image g = mirror(kind, p_.x[j], p_.y[j], vxj, vyj, walls_);
        vxj = g.vx, vyj = g.vy, sign = g.sxy_sign;
      }
      const double rho_j = p_.rho[j];
      const double rx = pair_rx_[e], ry = pair_ry_[e];
      const double vr = (p_.vx[i] - vxj) * rx + (p_.vy[i] - vyj) * ry;
      double visc = 0;
      if (vr < 0) {  // approaching pair only (Monaghan)
        const double mu = h_ * vr / (rx * rx + ry * ry + eta2h2);
        visc = (-alpha * c_sound_ * mu + beta * mu * mu) / (0.5 * (rho_i + rho_j));
      }
      const double inv = 1.0 / (rho_i * rho_j);
      const double txx = (sxx_i + p_.sxx[j]) * inv - visc;
      const double tyy = (syy_i + p_.syy[j]) * inv - visc;
      const double txy = (sxy_i + sign * p_.sxy[j]) * inv;
      const double gx = pair_gx_[e], gy = pair_gy_[e];
      ax += m * (txx * gx + txy * gy);
      ay += m * (txy * gx + tyy * gy);
    }
    ax_[i] = ax;
    ay_[i] = ay;
  }
}

void SphSolver::update_stress(StepEvents& events) {
  const auto n = static_cast<std::int32_t>(p_.size());
  const double m = p_.mass;
  const bool jaumann = params_.numerics.jaumann;
  const bool failure = params_.material.failure;
  const double k1 = params_.material.k1, k2 = params_.material.k2;
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::int32_t i = 0; i < n; ++i) {
    // Velocity gradient L^{ab} = sum_j V_j (v_j - v_i)^a dW/dx^b.
    double lxx = 0, lxy = 0, lyx = 0, lyy = 0;
    const double vxi = p_.vx[i], vyi = p_.vy[i];
    const std::int32_t begin = list_.offset[i], end = begin + count_[i];
    for (std::int32_t e = begin; e < end; ++e) {
      const std::int32_t code = pair_entry_[e];
      const std::int32_t j = code < n ? code : code % n, kind = code < n ? 0 : code / n;
      double vxj = p_.vx[j], vyj = p_.vy[j];
      if (kind != 0) {
        const Image g = mirror(kind, p_.x[j], p_.y[j], vxj, vyj, walls_);
        vxj = g.vx, vyj = g.vy;
      }
      const double vol = m / p_.rho[j];
      const double dvx = vol * (vxj - vxi), dvy = vol * (vyj - vyi);
      const double gx = pair_gx_[e], gy = pair_gy_[e];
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
      const DropResult r = stress_drop_unchecked(Stress2{sxx, syy, sxy}, s, p_.state[i]);
      sxx = r.stress.sx, syy = r.stress.sy, sxy = r.stress.txy;
      p_.state[i] = r.state;
      if (r.event == FailureEvent::tensile || r.event == FailureEvent::shear) flag |= flag_ae;
      if (r.event == FailureEvent::mode_change) flag |= flag_mode_change;
      if (r.capped) flag |= flag_capped;
    }
    p_.sxx[i] = sxx, p_.syy[i] = syy, p_.sxy[i] = sxy;
    ae_flag_[i] = flag;
  }
  // Serial sweep in particle order: the event list is the same on any thread count.
  events.ae_particles.clear();
  events.mode_changes = 0;
  events.capped_particles.clear();
  for (std::int32_t i = 0; i < n; ++i) {
    const unsigned char f = ae_flag_[i];
    if (f == 0) continue;
    if (f & flag_ae) {
      events.ae_particles.push_back(i);
      p_.fail_step[i] = step_;
    }
    if (f & flag_mode_change) ++events.mode_changes;
    if (f & flag_capped) events.capped_particles.push_back(i);
  }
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
    ++rebuilds_;
  }
  update_geometry();
  update_stress(events);
}

}  // namespace rocksph
