// The ensemble's statistics against hand-computed values, the sign test and the three verdicts.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "verification/ensemble/ensemble_stats.hpp"

namespace rocksph {
namespace {

TEST(Ensemble, SampleStatsOfAKnownSample) {
  // n = 8: mean 5, sum of squared deviations 32, sample sd sqrt(32/7), t_0.975,7 = 2.3646.
  const std::vector<double> x = {2, 4, 4, 4, 5, 5, 7, 9};
  const SampleStats s = sample_stats(x);
  EXPECT_EQ(s.n, 8u);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7.0), 1e-14);
  EXPECT_NEAR(s.sd, 2.13809, 1e-5);
  EXPECT_EQ(s.min, 2.0);
  EXPECT_EQ(s.max, 9.0);
  EXPECT_NEAR(s.t, 2.3646, 1e-4);
  const double half = 2.364624251592785 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0);  // 1.78748...
  EXPECT_NEAR(half, 1.78748, 1e-5);
  EXPECT_NEAR(s.ci_lo, 5.0 - half, 1e-9);
  EXPECT_NEAR(s.ci_hi, 5.0 + half, 1e-9);
}

TEST(Ensemble, SampleStatsOfTinySamples) {
  const SampleStats one = sample_stats({3.5});
  EXPECT_EQ(one.n, 1u);
  EXPECT_EQ(one.mean, 3.5);
  EXPECT_TRUE(std::isnan(one.sd));
  EXPECT_TRUE(std::isnan(one.ci_lo));
  const SampleStats none = sample_stats({});
  EXPECT_EQ(none.n, 0u);
  EXPECT_TRUE(std::isnan(none.mean));
  // n = 2: t_0.975,1 = 12.7062.
  const SampleStats two = sample_stats({1, 3});
  EXPECT_NEAR(two.t, 12.7062, 1e-4);
  EXPECT_NEAR(two.ci_hi - two.mean, 12.7062047 * std::sqrt(2.0) / std::sqrt(2.0), 1e-6);
}

TEST(Ensemble, SignTest) {
  EXPECT_NEAR(sign_test_p(8, 8), 0.00390625, 1e-15);        // 1/256
  EXPECT_NEAR(sign_test_p(7, 8), 9.0 / 256.0, 1e-15);       // (1 + 8)/256
  EXPECT_NEAR(sign_test_p(4, 8), 163.0 / 256.0, 1e-14);     // (70 + 56 + 28 + 8 + 1)/256
  EXPECT_NEAR(sign_test_p(3, 3), 0.125, 1e-15);
  EXPECT_EQ(sign_test_p(0, 8), 1.0);
  EXPECT_EQ(sign_test_p(0, 0), 1.0);
}

TEST(Ensemble, VerdictsForEachCase) {
  // Rising trend: every difference positive and the interval above zero -> robust.
  const Comparison robust = paired_comparison({10, 11, 12, 13}, {12, 13, 15, 14}, +1);
  EXPECT_EQ(robust.n, 4);
  EXPECT_EQ(robust.holds, 4);
  EXPECT_DOUBLE_EQ(robust.difference.mean, 2.0);
  EXPECT_GT(robust.difference.ci_lo, 0);
  EXPECT_EQ(robust.verdict, Verdict::robust);
  EXPECT_STREQ(verdict_name(robust.verdict), "robust");
  EXPECT_NEAR(robust.sign_p, 1.0 / 16.0, 1e-15);

  // Mean on the trend's side, the interval includes zero -> on average only.
  const Comparison average = paired_comparison({10, 10, 10, 10}, {14, 8, 13, 9}, +1);
  EXPECT_DOUBLE_EQ(average.difference.mean, 1.0);
  EXPECT_LT(average.difference.ci_lo, 0);
  EXPECT_EQ(average.holds, 2);
  EXPECT_EQ(average.verdict, Verdict::on_average_only);
  EXPECT_STREQ(verdict_name(average.verdict), "on average only");

  // Mean against the trend -> not reproduced, even where the interval excludes zero.
  const Comparison against = paired_comparison({10, 11, 12, 13}, {12, 13, 15, 14}, -1);
  EXPECT_EQ(against.holds, 0);
  EXPECT_EQ(against.verdict, Verdict::not_reproduced);
  EXPECT_STREQ(verdict_name(against.verdict), "not reproduced");

  // Falling trend (AE before the peak: 318 -> 105), robust.
  const Comparison falls = paired_comparison({318, 300, 330}, {105, 120, 98}, -1);
  EXPECT_LT(falls.difference.ci_hi, 0);
  EXPECT_EQ(falls.verdict, Verdict::robust);

  // Ties are counted and left out of the sign test; a zero mean is not reproduced.
  const Comparison ties = paired_comparison({1, 2, 3}, {1, 2, 3}, +1);
  EXPECT_EQ(ties.ties, 3);
  EXPECT_EQ(ties.holds, 0);
  EXPECT_EQ(ties.sign_p, 1.0);
  EXPECT_EQ(ties.verdict, Verdict::not_reproduced);

  // One seed: no interval, so at most "on average only".
  const Comparison one = one_sample_comparison({0.5}, +1);
  EXPECT_EQ(one.verdict, Verdict::on_average_only);
  EXPECT_THROW(paired_comparison({1, 2}, {1}, +1), std::invalid_argument);
}
}  // namespace
}  // namespace rocksph
