#pragma once
// SPH smoothing kernels in 2D, each a small class with W, dW/dr, gradW and W_zero.
// q = r/h; support 2h for both kernels here.
#include <cmath>
#include <numbers>

namespace rocksph {

// A piecewise kernel function of q: inner(q) on [0, 1), outer(2 - q) on [1, 2), 0 beyond.
template <class Inner, class Outer>
double piecewise(double q, Inner inner, Outer outer) {
  if (q < 1.0) return inner(q);
  if (q < 2.0) return outer(2.0 - q);
  return 0.0;
}

// What every kernel here shares: W = alpha phi(q) and dW/dr = (alpha / h) dphi(q) with q = r/h,
// support 2h, alpha = a / (b pi h^2). A Shape brings its name, a and b, phi and dphi.
template <class Shape>
class RadialKernel {
 public:
  explicit RadialKernel(double h) : h_(h), alpha_(Shape::a / (Shape::b * std::numbers::pi * h * h)) {}
  static constexpr const char* name = Shape::name;
  double h() const { return h_; }
  double support() const { return 2.0 * h_; }
  double W(double r) const { return alpha_ * Shape::phi(r / h_); }
  double W_zero() const { return alpha_ * Shape::phi(0.0); }
  // dW/dr; the gradient with respect to x_i is dW_dr(r) * (x_i - x_j) / r.
  double dW_dr(double r) const { return alpha_ / h_ * Shape::dphi(r / h_); }
  // The factor f with grad_i W_ij = f * (x_i - x_j): dW/dr / r, finite at r -> 0 is not needed
  // (no particle is its own neighbour in a gradient sum).
  double gradW_factor(double r) const { return dW_dr(r) / r; }
  static double phi(double q) { return Shape::phi(q); }
  static double dphi(double q) { return Shape::dphi(q); }

 private:
  double h_, alpha_;
};

// The hyperbolic-shaped kernel of Yang & Liu (2012), the paper's ref. [25] (SPEC.md §4):
// phi = q^3 - 6q + 6 on [0,1), (2 - q)^3 on [1,2), alpha = 1 / (3 pi h^2). Its flat-topped centre
// keeps the gradient from vanishing near q = 0, which is what suppresses the compressive-stress
// (pairing) instability.
struct HyperbolicShape {
  static constexpr const char* name = "hyperbolic";
  static constexpr double a = 1.0, b = 3.0;
  static double phi(double q) {
    return piecewise(q, [](double x) { return x * x * x - 6.0 * x + 6.0; }, [](double t) { return t * t * t; });
  }
  static double dphi(double q) {
    // Both branches computed and selected: the solver calls this for every candidate pair, and a
    // data-dependent branch there mispredicts often.
    const double t = q < 2.0 ? 2.0 - q : 0.0;
    const double inner = 3.0 * q * q - 6.0, outer = -3.0 * t * t;
    return q < 1.0 ? inner : outer;
  }
};
using HyperbolicKernel = RadialKernel<HyperbolicShape>;

// Monaghan's cubic B-spline, kept as the common reference kernel: the kernel tests run over both.
// alpha = 10 / (7 pi h^2).
struct CubicSplineShape {
  static constexpr const char* name = "cubic_spline";
  static constexpr double a = 10.0, b = 7.0;
  static double phi(double q) {
    return piecewise(q, [](double x) { return 1.0 - 1.5 * x * x + 0.75 * x * x * x; },
                     [](double t) { return 0.25 * t * t * t; });
  }
  static double dphi(double q) {
    return piecewise(q, [](double x) { return -3.0 * x + 2.25 * x * x; }, [](double t) { return -0.75 * t * t; });
  }
};
using CubicSplineKernel = RadialKernel<CubicSplineShape>;

}  // namespace rocksph
