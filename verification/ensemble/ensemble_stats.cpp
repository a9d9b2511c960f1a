#include "verification/ensemble/ensemble_stats.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_statistics_double.h>

#include <cmath>
#include <stdexcept>

namespace rocksph {

SampleStats sample_stats(const std::vector<double>& x) {
  SampleStats s;
  s.n = x.size();
  if (x.empty()) return s;
  s.mean = gsl_stats_mean(x.data(), 1, x.size());
  gsl_stats_minmax(&s.min, &s.max, x.data(), 1, x.size());
  if (x.size() >= 2) {
    s.sd = gsl_stats_sd_m(x.data(), 1, x.size(), s.mean);
    s.t = gsl_cdf_tdist_Pinv(0.975, static_cast<double>(x.size() - 1));
    const double half = s.t * s.sd / std::sqrt(static_cast<double>(x.size()));
    s.ci_lo = s.mean - half;
    s.ci_hi = s.mean + half;
  }
  return s;
}

double sign_test_p(int holds, int n) {
  if (n <= 0 || holds <= 0) return 1.0;
  if (holds > n) throw std::invalid_argument("sign_test_p: holds > n");
  // P(K >= holds) = P(K > holds - 1).
  return gsl_cdf_binomial_Q(static_cast<unsigned>(holds - 1), 0.5, static_cast<unsigned>(n));
}

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::robust: return "robust";
    case Verdict::on_average_only: return "on average only";
    case Verdict::not_reproduced: return "not reproduced";
  }
  return "?";
}

Verdict judge(const SampleStats& d, int direction) {
  if (d.n == 0 || !std::isfinite(d.mean) || direction * d.mean <= 0) return Verdict::not_reproduced;
  if (std::isfinite(d.ci_lo) && (direction > 0 ? d.ci_lo > 0 : d.ci_hi < 0)) return Verdict::robust;
  return Verdict::on_average_only;
}

Comparison one_sample_comparison(const std::vector<double>& d, int direction) {
  Comparison c;
  c.n = static_cast<int>(d.size());
  for (double v : d) {
    if (v == 0) ++c.ties;
    else if (direction * v > 0) ++c.holds;
  }
  c.difference = sample_stats(d);
  c.sign_p = sign_test_p(c.holds, c.n - c.ties);
  c.verdict = judge(c.difference, direction);
  return c;
}

Comparison paired_comparison(const std::vector<double>& from, const std::vector<double>& to, int direction) {
  if (from.size() != to.size()) throw std::invalid_argument("paired_comparison: samples of different sizes");
  std::vector<double> d(from.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = to[i] - from[i];
  return one_sample_comparison(d, direction);
}

}  // namespace rocksph
