#include "verification/gate/gate_stats.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_statistics_double.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace rocksph {

PairedTest paired_test(const std::vector<double>& d, double margin, double alpha) {
  if (!(margin > 0) || !std::isfinite(margin)) throw std::invalid_argument("paired_test: margin must be > 0");
  if (!(alpha > 0 && alpha < 1)) throw std::invalid_argument("paired_test: alpha must lie in (0, 1)");
  PairedTest t;
  t.n = d.size();
  t.margin = margin;
  t.all_zero = std::all_of(d.begin(), d.end(), [](double v) { return v == 0; });
  if (d.empty()) return t;
  for (double v : d)
    if (!std::isfinite(v)) throw std::invalid_argument("paired_test: a difference is not finite");
  t.mean = gsl_stats_mean(d.data(), 1, d.size());
  if (t.all_zero) {
    t.mean = 0, t.sd = 0, t.se = 0, t.ci_lo = 0, t.ci_hi = 0;
    t.p_difference = 1;
    t.p_equivalence = 0;
    t.p_beyond = 1;
    return t;
  }
  if (d.size() < 2) return t;
  const double nu = static_cast<double>(d.size() - 1);
  t.sd = gsl_stats_sd_m(d.data(), 1, d.size(), t.mean);
  t.se = t.sd / std::sqrt(static_cast<double>(d.size()));
  if (t.se == 0) {  // every difference the same non-zero value
    t.ci_lo = t.ci_hi = t.mean;
    t.p_difference = 0;
    t.p_equivalence = std::abs(t.mean) < margin ? 0 : 1;
    t.p_beyond = std::abs(t.mean) > margin ? 0 : 1;
    return t;
  }
  const double q = gsl_cdf_tdist_Pinv(1 - alpha, nu);
  t.ci_lo = t.mean - q * t.se;
  t.ci_hi = t.mean + q * t.se;
  t.p_difference = std::min(1.0, 2 * gsl_cdf_tdist_Q(std::abs(t.mean) / t.se, nu));
  const double p_above_lower = gsl_cdf_tdist_Q((t.mean + margin) / t.se, nu);  // H0: mean <= -margin
  const double p_below_upper = gsl_cdf_tdist_P((t.mean - margin) / t.se, nu);  // H0: mean >= +margin
  t.p_equivalence = std::max(p_above_lower, p_below_upper);
  t.p_beyond = gsl_cdf_tdist_Q((std::abs(t.mean) - margin) / t.se, nu);
  return t;
}

std::vector<double> holm_adjust(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(m);
  double running = 0;
  for (std::size_t k = 0; k < m; ++k) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - k) * p[order[k]]));
    adjusted[order[k]] = running;
  }
  return adjusted;
}

const char* cell_verdict_name(CellVerdict v) {
  switch (v) {
    case CellVerdict::identical: return "identical";
    case CellVerdict::equivalent: return "equivalent";
    case CellVerdict::shifted_within_margin: return "shifted_within_margin";
    case CellVerdict::beyond_margin: return "beyond_margin";
    case CellVerdict::changed: return "changed";
    case CellVerdict::inconclusive: return "inconclusive";
  }
  return "?";
}

bool detected(CellVerdict v) {
  return v == CellVerdict::shifted_within_margin || v == CellVerdict::beyond_margin || v == CellVerdict::changed;
}

bool fails_unchanged(CellVerdict v) { return v == CellVerdict::beyond_margin || v == CellVerdict::changed; }

CellVerdict cell_verdict(const PairedTest& t, double p_difference_adjusted, double alpha) {
  if (t.n > 0 && t.all_zero) return CellVerdict::identical;
  const bool inside = t.p_equivalence < alpha;
  if (p_difference_adjusted < alpha) {
    if (inside) return CellVerdict::shifted_within_margin;
    return t.p_beyond < alpha ? CellVerdict::beyond_margin : CellVerdict::changed;
  }
  return inside ? CellVerdict::equivalent : CellVerdict::inconclusive;
}

std::vector<double> obrien_fleming_levels(double alpha, const std::vector<double>& fractions) {
  if (!(alpha > 0 && alpha < 1)) throw std::invalid_argument("obrien_fleming_levels: alpha must lie in (0, 1)");
  if (fractions.empty() || fractions.back() != 1.0)
    throw std::invalid_argument("obrien_fleming_levels: the last fraction must be 1");
  const double z = gsl_cdf_ugaussian_Qinv(alpha / 2);
  std::vector<double> levels;
  double spent = 0, last = 0;
  for (double t : fractions) {
    if (!(t > last && t <= 1)) throw std::invalid_argument("obrien_fleming_levels: fractions must ascend in (0, 1]");
    const double a = t == 1.0 ? alpha : 2 * gsl_cdf_ugaussian_Q(z / std::sqrt(t));
    levels.push_back(a - spent);
    spent = a, last = t;
  }
  return levels;
}

Interval clopper_pearson(std::size_t k, std::size_t n, double alpha) {
  if (k > n) throw std::invalid_argument("clopper_pearson: k > n");
  if (n == 0) return {};
  // Bisection on the binomial tails (monotone in p) rather than GSL's beta quantile, which fails to
  // converge (and aborts through GSL's error handler) for some large n.
  const auto K = static_cast<unsigned>(k), N = static_cast<unsigned>(n);
  auto solve = [](auto&& f, double target, bool increasing) {
    double a = 0, b = 1;
    for (int i = 0; i < 200 && b - a > 1e-15; ++i) {
      const double m = 0.5 * (a + b);
      ((f(m) < target) == increasing ? a : b) = m;
    }
    return 0.5 * (a + b);
  };
  Interval iv;
  // lo: P(X >= k | p) = alpha/2; hi: P(X <= k | p) = alpha/2.
  iv.lo = k == 0 ? 0.0 : solve([&](double p) { return gsl_cdf_binomial_Q(K - 1, p, N); }, alpha / 2, true);
  iv.hi = k == n ? 1.0 : solve([&](double p) { return gsl_cdf_binomial_P(K, p, N); }, alpha / 2, false);
  return iv;
}

}  // namespace rocksph
