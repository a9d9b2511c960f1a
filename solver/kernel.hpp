#pragma once
// SPH smoothing kernels in 2D, each a small class with W, dW/dr, gradW and W_zero.
// q = r/h; support 2h for both kernels here.
#include <cmath>
#include <numbers>

namespace rocksph {

// The hyperbolic-shaped kernel of Yang & Liu (2012), the paper's ref. [25] (SPEC.md §4):
// phi = q^3 - 6q + 6 on [0,1), (2 - q)^3 on [1,2). Its flat-topped centre keeps the gradient from
// vanishing near q = 0, which is what suppresses the compressive-stress (pairing) instability.
class HyperbolicKernel {
 public:
  explicit HyperbolicKernel(double h) : h_(h), alpha_(1.0 / (3.0 * std::numbers::pi * h * h)) {}
  static constexpr const char* name = "hyperbolic";
  double h() const { return h_; }
  double support() const { return 2.0 * h_; }
  double W(double r) const { return alpha_ * phi(r / h_); }
  double W_zero() const { return alpha_ * 6.0; }
  // dW/dr; the gradient with respect to x_i is dW_dr(r) * (x_i - x_j) / r.
  double dW_dr(double r) const { return alpha_ / h_ * dphi(r / h_); }
  // The factor f with grad_i W_ij = f * (x_i - x_j): dW/dr / r, finite at r -> 0 is not needed
  // (no particle is its own neighbour in a gradient sum).
  double gradW_factor(double r) const { return dW_dr(r) / r; }

  static double phi(double q) {
    if (q < 1.0) return q * q * q - 6.0 * q + 6.0;
    if (q < 2.0) {
      const double t = 2.0 - q;
      return t * t * t;
    }
    return 0.0;
  }
  static double dphi(double q) {
    // Both branches computed and selected: the solver calls this for every candidate pair, and a
    // data-dependent branch there mispredicts often.
    const double t = q < 2.0 ? 2.0 - q : 0.0;
    const double inner = 3.0 * q * q - 6.0, outer = -3.0 * t * t;
    return q < 1.0 ? inner : outer;
  }

 private:
  double h_, alpha_;
};

// Monaghan's cubic B-spline, kept as the common reference kernel: the kernel tests run over both.
class CubicSplineKernel {
 public:
  explicit CubicSplineKernel(double h) : h_(h), alpha_(10.0 / (7.0 * std::numbers::pi * h * h)) {}
  static constexpr const char* name = "cubic_spline";
  double h() const { return h_; }
  double support() const { return 2.0 * h_; }
  double W(double r) const { return alpha_ * phi(r / h_); }
  double W_zero() const { return alpha_; }
  double dW_dr(double r) const { return alpha_ / h_ * dphi(r / h_); }
  double gradW_factor(double r) const { return dW_dr(r) / r; }

  static double phi(double q) {
    if (q < 1.0) return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    if (q < 2.0) {
      const double t = 2.0 - q;
      return 0.25 * t * t * t;
    }
    return 0.0;
  }
  static double dphi(double q) {
    if (q < 1.0) return -3.0 * q + 2.25 * q * q;
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -0.75 * t * t;
    }
    return 0.0;
  }

 private:
  double h_, alpha_;
};

}  // namespace rocksph
