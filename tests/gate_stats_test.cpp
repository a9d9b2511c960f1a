// The gate's statistics against hand-computed values: the paired t-test, the two one-sided tests,
// the test beyond the margin, Holm's step-down, the cell verdicts, O'Brien-Fleming's levels and the
// Clopper-Pearson interval.
#include <gtest/gtest.h>

#include <cmath>

#include "verification/gate/gate_stats.hpp"

namespace rocksph {
namespace {

TEST(GateStats, PairedTestOfAKnownSample) {
  // d = 1, 2, 3, 4: mean 2.5, sd sqrt(5/3), se sqrt(5/3)/2, t = 3.87298 on 3 df: two-sided p 0.030466
  // (numerical integral of the t density). Against a margin of 4: the one-sided p-values are
  // P(T > 6.5/se) = 0.0010427 and P(T < -1.5/se) = 0.051364; the TOST p is the larger.
  const PairedTest t = paired_test({1, 2, 3, 4}, 4.0, 0.05);
  EXPECT_EQ(t.n, 4u);
  EXPECT_DOUBLE_EQ(t.mean, 2.5);
  EXPECT_NEAR(t.sd, std::sqrt(5.0 / 3.0), 1e-14);
  EXPECT_NEAR(t.se, std::sqrt(5.0 / 3.0) / 2, 1e-14);
  EXPECT_NEAR(t.p_difference, 0.030466, 2e-6);
  EXPECT_NEAR(t.p_equivalence, 0.051364, 2e-6);
  // The interval that decides is the 1 - 2 alpha one: t_0.95,3 = 2.353363, 2.5 -+ 2.353363 se.
  EXPECT_NEAR(t.ci_lo, 2.5 - 2.353363 * t.se, 1e-5);
  EXPECT_NEAR(t.ci_hi, 2.5 + 2.353363 * t.se, 1e-5);
  // Beyond the margin of 4: P(T > (2.5 - 4)/se) = 1 - 0.051364.
  EXPECT_NEAR(t.p_beyond, 1 - 0.051364, 2e-6);
  EXPECT_FALSE(t.all_zero);
}

TEST(GateStats, EquivalenceNeedsTheIntervalInsideTheMargin) {
  // The same sample: a margin of 6 puts the 90% interval [1.0, 4.0] inside (TOST p < 0.05); a
  // margin of 3 does not.
  EXPECT_LT(paired_test({1, 2, 3, 4}, 6.0, 0.05).p_equivalence, 0.05);
  EXPECT_GT(paired_test({1, 2, 3, 4}, 3.0, 0.05).p_equivalence, 0.05);
  // Symmetric: a negative shift of the same size has the same p-values.
  const PairedTest a = paired_test({1, 2, 3, 4}, 4.0, 0.05), b = paired_test({-1, -2, -3, -4}, 4.0, 0.05);
  EXPECT_NEAR(a.p_equivalence, b.p_equivalence, 1e-15);
  EXPECT_NEAR(a.p_difference, b.p_difference, 1e-15);
}

TEST(GateStats, DegenerateSamples) {
  const PairedTest zero = paired_test({0, 0, 0}, 1.0, 0.05);
  EXPECT_TRUE(zero.all_zero);
  EXPECT_EQ(cell_verdict(zero, 1.0, 0.05), CellVerdict::identical);
  // Every difference the same non-zero value: a certain shift.
  const PairedTest shift = paired_test({0.5, 0.5, 0.5}, 1.0, 0.05);
  EXPECT_EQ(shift.p_difference, 0.0);
  EXPECT_EQ(shift.p_equivalence, 0.0);
  EXPECT_EQ(shift.p_beyond, 1.0);
  EXPECT_EQ(paired_test({2, 2, 2}, 1.0, 0.05).p_equivalence, 1.0);
  EXPECT_EQ(paired_test({2, 2, 2}, 1.0, 0.05).p_beyond, 0.0);
  // One seed: nothing can be concluded.
  const PairedTest one = paired_test({3}, 1.0, 0.05);
  EXPECT_EQ(one.p_difference, 1.0);
  EXPECT_EQ(one.p_equivalence, 1.0);
  EXPECT_EQ(cell_verdict(one, 1.0, 0.05), CellVerdict::inconclusive);
  EXPECT_THROW(paired_test({1, 2}, 0.0, 0.05), std::invalid_argument);
  EXPECT_THROW(paired_test({1, NAN}, 1.0, 0.05), std::invalid_argument);
}

TEST(GateStats, HolmStepDown) {
  // m = 4, sorted 0.01, 0.02, 0.03, 0.5: 4 x 0.01 = 0.04, 3 x 0.02 = 0.06, 2 x 0.03 = 0.06, 0.5.
  const std::vector<double> adj = holm_adjust({0.03, 0.5, 0.01, 0.02});
  EXPECT_NEAR(adj[2], 0.04, 1e-15);
  EXPECT_NEAR(adj[3], 0.06, 1e-15);
  EXPECT_NEAR(adj[0], 0.06, 1e-15);  // monotone: max(0.06, 2 x 0.03)
  EXPECT_NEAR(adj[1], 0.5, 1e-15);
  EXPECT_EQ(holm_adjust({0.9, 0.8})[0], 1.0);  // capped at 1
  EXPECT_TRUE(holm_adjust({}).empty());
}

TEST(GateStats, CellVerdictsSayWhatWasFound) {
  // d = 1, 2, 3, 4: detected (p 0.030); its 90% interval [0.98, 4.02].
  PairedTest t = paired_test({1, 2, 3, 4}, 6.0, 0.05);
  EXPECT_EQ(cell_verdict(t, t.p_difference, 0.05), CellVerdict::shifted_within_margin);  // detected, inside 6
  EXPECT_EQ(cell_verdict(t, 0.2, 0.05), CellVerdict::equivalent);  // Holm took the detection away: inside, nothing found
  t = paired_test({1, 2, 3, 4}, 1.0, 0.05);  // the interval crosses 1
  EXPECT_EQ(cell_verdict(t, t.p_difference, 0.05), CellVerdict::changed);
  EXPECT_EQ(cell_verdict(t, 0.2, 0.05), CellVerdict::inconclusive);
  t = paired_test({1, 2, 3, 4}, 0.5, 0.05);  // the interval lies wholly above 0.5
  EXPECT_LT(t.p_beyond, 0.05);
  EXPECT_EQ(cell_verdict(t, t.p_difference, 0.05), CellVerdict::beyond_margin);
  // Beyond needs the detection too: a shift not detected after Holm is inconclusive.
  EXPECT_EQ(cell_verdict(t, 0.2, 0.05), CellVerdict::inconclusive);
  EXPECT_STREQ(cell_verdict_name(CellVerdict::shifted_within_margin), "shifted_within_margin");
  EXPECT_TRUE(detected(CellVerdict::shifted_within_margin) && detected(CellVerdict::beyond_margin) &&
              detected(CellVerdict::changed));
  EXPECT_FALSE(detected(CellVerdict::equivalent) || detected(CellVerdict::inconclusive) || detected(CellVerdict::identical));
  EXPECT_TRUE(fails_unchanged(CellVerdict::beyond_margin) && fails_unchanged(CellVerdict::changed));
  EXPECT_FALSE(fails_unchanged(CellVerdict::shifted_within_margin));
}

TEST(GateStats, OBrienFlemingLevels) {
  // alpha(t) = 2 - 2 Phi(1.959964 / sqrt(t)): alpha(1/2) = 2 Q(2.771808) = 0.0055746.
  const auto two = obrien_fleming_levels(0.05, {0.5, 1.0});
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NEAR(two[0], 0.0055746, 1e-7);
  EXPECT_NEAR(two[1], 0.05 - 0.0055746, 1e-7);
  // Three looks at 1/3, 2/3, 1: 0.00068689, 0.0156878, 0.0336253; they spend alpha exactly.
  const auto three = obrien_fleming_levels(0.05, {1.0 / 3, 2.0 / 3, 1.0});
  EXPECT_NEAR(three[0], 0.00068689, 1e-8);
  EXPECT_NEAR(three[1], 0.0156878, 1e-7);
  EXPECT_NEAR(three[0] + three[1] + three[2], 0.05, 1e-15);
  EXPECT_EQ(obrien_fleming_levels(0.05, {1.0}), std::vector<double>{0.05});
  EXPECT_THROW(obrien_fleming_levels(0.05, {0.5}), std::invalid_argument);
  EXPECT_THROW(obrien_fleming_levels(0.05, {0.5, 0.5, 1.0}), std::invalid_argument);
}

TEST(GateStats, ClopperPearson) {
  // 0 of 40: the upper limit solves (1 - p)^40 = 0.025: 1 - 0.025^(1/40) = 0.088109.
  const Interval z = clopper_pearson(0, 40);
  EXPECT_EQ(z.lo, 0.0);
  EXPECT_NEAR(z.hi, 1 - std::pow(0.025, 1.0 / 40), 1e-9);
  // n of n mirrors it.
  const Interval all = clopper_pearson(40, 40);
  EXPECT_NEAR(all.lo, std::pow(0.025, 1.0 / 40), 1e-9);
  EXPECT_EQ(all.hi, 1.0);
  const Interval half = clopper_pearson(20, 40);
  EXPECT_NEAR(half.lo + half.hi, 1.0, 1e-12);
  EXPECT_LT(half.lo, 0.5);
  EXPECT_THROW(clopper_pearson(3, 2), std::invalid_argument);
}

}  // namespace
}  // namespace rocksph
