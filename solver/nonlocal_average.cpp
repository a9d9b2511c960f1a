#include "solver/nonlocal_average.hpp"

#include <algorithm>
#include <cmath>

namespace rocksph {

double nonlocal_weight(double x, double l) {
  if (!(std::abs(x) <= l)) return 0.0;
  const double q = 2.0 * x / l;
  return std::exp(-q * q);
}

namespace {
// Per position 0..n-1 of an axis: the sum of the weights of the offsets that stay inside.
std::vector<double> axis_norms(int n, int reach, const std::vector<double>& weight) {
  std::vector<double> norm(n, 0.0);
  for (int c = 0; c < n; ++c)
    for (int k = std::max(-reach, -c); k <= std::min(reach, n - 1 - c); ++k) norm[c] += weight[k + reach];
  return norm;
}
}  // namespace

NonlocalAverage::NonlocalAverage(int nx, int ny, double dx, double l) : nx_(nx), ny_(ny) {
  while (static_cast<double>(reach_ + 1) * dx <= l) ++reach_;
  for (int k = -reach_; k <= reach_; ++k) weight_.push_back(nonlocal_weight(k * dx, l));
  norm_x_ = axis_norms(nx, reach_, weight_);
  norm_y_ = axis_norms(ny, reach_, weight_);
}

void NonlocalAverage::row_sum(std::int32_t i, const double* stress, double* out) const {
  const int col = i % nx_;
  const int lo = std::max(-reach_, -col), hi = std::min(reach_, nx_ - 1 - col);
  const double* w = &weight_[reach_];                        // w[k], k = -reach..reach
  const double* s = &stress[3 * static_cast<std::size_t>(i)];  // s[3k]: column col + k
  double sx = 0, sy = 0, txy = 0;
  for (int k = lo; k <= hi; ++k) sx += w[k] * s[3 * k], sy += w[k] * s[3 * k + 1], txy += w[k] * s[3 * k + 2];
  out[0] = sx, out[1] = sy, out[2] = txy;
}

Stress2 NonlocalAverage::average(std::int32_t i, const double* row_sums) const {
  const int col = i % nx_, row = i / nx_;
  const int lo = std::max(-reach_, -row), hi = std::min(reach_, ny_ - 1 - row);
  const double* w = &weight_[reach_];
  const std::ptrdiff_t stride = 3 * static_cast<std::ptrdiff_t>(nx_);
  const double* s = &row_sums[3 * static_cast<std::size_t>(i)];  // s[k stride]: row row + k
  double sx = 0, sy = 0, txy = 0;
  for (int k = lo; k <= hi; ++k) {
    const double* r = s + k * stride;
    sx += w[k] * r[0], sy += w[k] * r[1], txy += w[k] * r[2];
  }
  const double norm = norm_x_[col] * norm_y_[row];
  return Stress2{sx / norm, sy / norm, txy / norm};
}

}  // namespace rocksph
