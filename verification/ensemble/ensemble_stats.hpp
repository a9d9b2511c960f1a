#pragma once
// The statistics of an ensemble: per-scheme sample statistics with the 95% t-interval of the mean,
// the sign test, and the paired comparison of two schemes over the same seeds with its verdict.
#include <cstddef>
#include <limits>
#include <vector>

namespace rocksph {

struct SampleStats {
  std::size_t n = 0;
  double mean = std::numeric_limits<double>::quiet_NaN();
  double sd = std::numeric_limits<double>::quiet_NaN();  // sample (n - 1); NaN when n < 2
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
  double t = std::numeric_limits<double>::quiet_NaN();   // gsl_cdf_tdist_Pinv(0.975, n - 1)
  double ci_lo = std::numeric_limits<double>::quiet_NaN();  // mean -+ t sd / sqrt(n); NaN when n < 2
  double ci_hi = std::numeric_limits<double>::quiet_NaN();
};
SampleStats sample_stats(const std::vector<double>& x);

// One-sided sign test: P(K >= holds) for K ~ Binomial(n, 1/2) (GSL); 1 when holds = 0 or n = 0.
double sign_test_p(int holds, int n);

enum class Verdict { robust, on_average_only, not_reproduced };
// "robust", "on average only", "not reproduced".
const char* verdict_name(Verdict v);
// direction +1: the trend says the difference is positive (rises), -1: negative (falls).
// robust: the 95% interval excludes zero on the trend's side; on average only: the mean is on that
// side but the interval includes zero (or there is no interval, n = 1); else not reproduced.
Verdict judge(const SampleStats& difference, int direction);

struct Comparison {
  int n = 0;      // paired seeds
  int holds = 0;  // seeds where the difference is strictly on the trend's side
  int ties = 0;   // seeds with difference exactly 0 (left out of the sign test)
  SampleStats difference;
  double sign_p = 1;  // sign test on n - ties seeds
  Verdict verdict = Verdict::not_reproduced;
};
// Differences to[i] - from[i] over the same seeds (equal lengths).
Comparison paired_comparison(const std::vector<double>& from, const std::vector<double>& to, int direction);
// Differences d[i] as given (e.g. the strain of the max AE rate minus the peak strain).
Comparison one_sample_comparison(const std::vector<double>& d, int direction);

}  // namespace rocksph
