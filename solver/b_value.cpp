#include "solver/b_value.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>

namespace rocksph {

double completeness_magnitude(const std::vector<double>& magnitudes, double bin, double correction) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (!(bin > 0)) return nan;
  // The bin index floor(M / bin), kept as a double: no integer conversion to overflow.
  std::vector<double> bins;
  bins.reserve(magnitudes.size());
  for (const double m : magnitudes)
    if (std::isfinite(m)) bins.push_back(std::floor(m / bin));
  if (bins.empty()) return nan;
  std::sort(bins.begin(), bins.end());
  // Runs of equal indices in ascending order: a strictly larger count is needed to move on, so a
  // tie keeps the lowest bin.
  double mode = bins.front();
  std::size_t mode_count = 0;
  for (std::size_t i = 0; i < bins.size();) {
    std::size_t j = i;
    while (j < bins.size() && bins[j] == bins[i]) ++j;
    if (j - i > mode_count) {
      mode = bins[i];
      mode_count = j - i;
    }
    i = j;
  }
  return mode * bin + correction;
}

BValue b_value_above(const std::vector<double>& magnitudes, double completeness, int min_events) {
  BValue out;
  out.completeness = completeness;
  if (!std::isfinite(completeness)) return out;  // an infinite Mc would make the excesses infinite
  // Excesses over Mc (not the magnitudes themselves): the estimator's denominator is their mean,
  // computed without the cancellation of mean(M) - Mc.
  std::vector<double> excess;
  for (const double m : magnitudes)
    if (std::isfinite(m) && m >= completeness) excess.push_back(m - completeness);
  const std::size_t n = excess.size();
  out.events = static_cast<int>(n);
  if (n == 0) return out;
  double total = 0;
  for (const double e : excess) total += e;
  const double mean_excess = total / static_cast<double>(n);
  out.mean_magnitude = completeness + mean_excess;
  const std::size_t needed = static_cast<std::size_t>(std::max(min_events, 2));
  if (n < needed || !(mean_excess > 0)) return out;
  out.sufficient = true;
  out.b = std::numbers::log10e / mean_excess;
  // Two passes: the squared deviations from the mean, not the difference of two large sums.
  double squares = 0;
  for (const double e : excess) squares += (e - mean_excess) * (e - mean_excess);
  const double nn = static_cast<double>(n);
  out.sigma = 2.30 * out.b * out.b * std::sqrt(squares / (nn * (nn - 1)));
  return out;
}

BValue b_value(const std::vector<double>& magnitudes, int min_events) {
  return b_value_above(magnitudes, completeness_magnitude(magnitudes), min_events);
}

}  // namespace rocksph
