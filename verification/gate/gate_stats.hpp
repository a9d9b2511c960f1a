#pragma once
// The statistics of the constitutive-change gate. One metric of one scheme is judged on paired
// differences d_i = candidate_i - reference_i over seeds (the same cohesion field on both sides, so
// the field-to-field spread cancels and only the chaotic spread of the failure history is left):
//   - a two-sided t-test of mean(d) = 0 (is there a shift at all?);
//   - two one-sided t-tests against -margin and +margin (TOST: is the shift inside the margin?);
//   - one one-sided t-test against |margin| (is the shift beyond the margin?).
// Across the family of difference tests (schemes x metrics) Holm's step-down keeps the chance of any
// false "changed" at alpha. The equivalence tests need no correction: "every metric equivalent" is
// an intersection-union test, false only if some TOST is, so each at alpha keeps it at alpha.
#include <cstddef>
#include <limits>
#include <vector>

namespace rocksph {

struct PairedTest {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  std::size_t n = 0;
  double mean = nan, sd = nan, se = nan;  // of the differences; sd with n - 1
  // The 1 - 2 alpha t-interval of the mean difference: the one that decides (inside +-margin: the
  // TOST rejects; wholly outside: beyond the margin), 90% at alpha 0.05.
  double ci_lo = nan, ci_hi = nan;
  double p_difference = 1;                // two-sided, H0: mean = 0
  double p_equivalence = 1;               // TOST: the larger one-sided p against -margin and +margin
  double p_beyond = 1;                    // one-sided, H0: |mean| <= margin
  double margin = nan;
  bool all_zero = false;                  // every difference exactly 0 (bitwise identical metric)
};

// The tests of the differences d at level alpha, against +-margin (> 0, in d's unit). n < 2 gives
// p-values of 1 (nothing can be concluded), unless every difference is 0. A zero spread with a
// non-zero mean is a certain shift: p_difference 0, and p_equivalence 0 or 1 as |mean| < margin.
PairedTest paired_test(const std::vector<double>& d, double margin, double alpha);

// Holm's step-down adjusted p-values, in the order of p: sorted ascending, the k-th smallest
// (k = 0..m-1) becomes max over j <= k of min(1, (m - j) p_(j)).
std::vector<double> holm_adjust(const std::vector<double>& p);

// What a cell's tests found (issue 23: a verdict says what was found, not only whether it matters):
//   identical              every difference 0;
//   equivalent             no shift detected, and the interval lies inside the margin;
//   shifted_within_margin  a shift detected (Holm), and the interval lies inside the margin;
//   beyond_margin          a shift detected, and the interval lies wholly outside the margin;
//   changed                a shift detected whose size is unresolved (its interval crosses the margin);
//   inconclusive           no shift detected, and not shown inside the margin: more seeds are needed.
enum class CellVerdict { identical, equivalent, shifted_within_margin, beyond_margin, changed, inconclusive };
const char* cell_verdict_name(CellVerdict v);
// A shift was detected: shifted_within_margin, beyond_margin or changed.
bool detected(CellVerdict v);
// Fails a gate that expects nothing to matter: beyond_margin or changed (a detected shift not shown
// inside its margin).
bool fails_unchanged(CellVerdict v);

CellVerdict cell_verdict(const PairedTest& t, double p_difference_adjusted, double alpha);

// The levels of K sequential looks at the information fractions t_k = n_k / n_K (ascending, the last
// 1): the increments of the Lan-DeMets O'Brien-Fleming spending function
// alpha(t) = 2 - 2 Phi(z(1 - alpha/2) / sqrt(t)). Each look tests at its increment, so by the union
// bound the chance of any false claim over the looks stays below alpha whatever their correlation;
// unlike equal (Bonferroni) shares, the last look keeps most of alpha (2 looks at 0.5 and 1:
// 0.0056 and 0.0444 against 0.025 and 0.025).
std::vector<double> obrien_fleming_levels(double alpha, const std::vector<double>& fractions);

// Clopper-Pearson interval of a binomial proportion k/n at confidence 1 - alpha (GSL's beta
// quantiles); {0, 1} when n = 0.
struct Interval {
  double lo = 0, hi = 1;
};
Interval clopper_pearson(std::size_t k, std::size_t n, double alpha = 0.05);

}  // namespace rocksph
