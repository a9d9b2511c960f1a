// The b-value of solver/b_value.hpp: the maximum-curvature Mc and the Aki-Utsu estimate against
// values worked out by hand, and the estimator against synthetic Gutenberg-Richter catalogues of
// known b (0.8, 1.0, 1.5): over repetitions the mean estimate is the true b within 0.05, and Shi &
// Bolt's sigma is the observed spread of the estimates within 20%.
#include "solver/b_value.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace rocksph {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

TEST(CompletenessMagnitude, IsTheModalBinsLowerEdgePlusTheCorrection) {
  // Bins of 0.1: [0, 0.1) holds 1, [0.1, 0.2) holds 3, [0.2, 0.3) 1, [0.3, 0.4) 1: Mc = 0.1 + 0.2.
  const std::vector<double> m = {0.05, 0.12, 0.15, 0.17, 0.25, 0.31};
  EXPECT_DOUBLE_EQ(completeness_magnitude(m), 0.3);
  EXPECT_DOUBLE_EQ(completeness_magnitude(m, 0.1, 0.0), 0.1);
  // Bins of 0.5 without correction: [0, 0.5) holds all six.
  EXPECT_DOUBLE_EQ(completeness_magnitude(m, 0.5, 0.0), 0.0);
}

TEST(CompletenessMagnitude, TakesTheLowestBinOnATie) {
  // [0, 0.1) and [0.1, 0.2) hold two each: the lower one.
  EXPECT_DOUBLE_EQ(completeness_magnitude({0.15, 0.16, 0.05, 0.06}), 0.2);
}

TEST(CompletenessMagnitude, AlignsNegativeMagnitudesOnMultiplesOfTheBin) {
  // floor(-1.25 / 0.1) = floor(-1.22 / 0.1) = -13, floor(-1.15 / 0.1) = -12: the bin [-1.3, -1.2)
  // holds two, so Mc = -1.3 + 0.2 = -1.1.
  EXPECT_NEAR(completeness_magnitude({-1.25, -1.22, -1.15}), -1.1, 1e-12);
}

TEST(CompletenessMagnitude, IgnoresNanAndIsNanWithoutMagnitudes) {
  EXPECT_DOUBLE_EQ(completeness_magnitude({kNan, 0.05, kNan, 0.15, 0.16, kNan}), 0.3);
  EXPECT_TRUE(std::isnan(completeness_magnitude({})));
  EXPECT_TRUE(std::isnan(completeness_magnitude({kNan, kNan})));
  EXPECT_TRUE(std::isnan(completeness_magnitude({0.1, 0.2}, 0.0)));  // no bin width
}

TEST(BValueAbove, IsAkiUtsuWithShiBoltSigmaByHand) {
  // Mc = 1 and M = {1, 1.5, 2} (0.5 below Mc is left out): mean 1.5, b = log10(e) / 0.5;
  // sigma = 2.30 b² sqrt((0.25 + 0 + 0.25) / (3 · 2)).
  const BValue v = b_value_above({0.5, 1.0, 1.5, 2.0}, 1.0, 3);
  ASSERT_TRUE(v.sufficient);
  EXPECT_EQ(v.events, 3);
  EXPECT_DOUBLE_EQ(v.completeness, 1.0);
  EXPECT_DOUBLE_EQ(v.mean_magnitude, 1.5);
  const double b = std::numbers::log10e / 0.5;
  EXPECT_DOUBLE_EQ(v.b, b);
  EXPECT_NEAR(v.sigma, 2.30 * b * b * std::sqrt(0.5 / 6.0), 1e-14);
}

TEST(BValueAbove, FewerThanTheMinimumEventsGiveNoB) {
  // 99 events above Mc = 0 and one below: not the 100 Shi & Bolt ask for; one more and it is.
  std::vector<double> m = {-0.5};
  for (int i = 1; i <= 99; ++i) m.push_back(0.01 * i);
  BValue v = b_value_above(m, 0.0);
  EXPECT_FALSE(v.sufficient);
  EXPECT_EQ(v.events, 99);
  EXPECT_TRUE(std::isnan(v.b));
  EXPECT_TRUE(std::isnan(v.sigma));
  EXPECT_NEAR(v.mean_magnitude, 0.5, 1e-12);  // the mean of 0.01 .. 0.99 is still reported
  m.push_back(1.0);
  v = b_value_above(m, 0.0);
  EXPECT_TRUE(v.sufficient);
  EXPECT_EQ(v.events, 100);
  EXPECT_TRUE(std::isfinite(v.b));
  EXPECT_TRUE(std::isfinite(v.sigma));
}

TEST(BValueAbove, AllEventsAtTheCompletenessGiveNoB) {
  // mean(M) = Mc: the likelihood has no maximum (b would be infinite), so no estimate.
  const BValue v = b_value_above(std::vector<double>(150, 0.5), 0.5);
  EXPECT_EQ(v.events, 150);
  EXPECT_FALSE(v.sufficient);
  EXPECT_TRUE(std::isnan(v.b));
  EXPECT_TRUE(std::isnan(v.sigma));
}

TEST(BValueAbove, NoCompletenessSelectsNoEvents) {
  const BValue v = b_value_above({0.1, 0.2, 0.3}, kNan, 2);
  EXPECT_EQ(v.events, 0);
  EXPECT_FALSE(v.sufficient);
  EXPECT_TRUE(std::isnan(v.mean_magnitude));
  EXPECT_TRUE(std::isnan(v.b));
}

// A portable uniform on (0, 1): std::mt19937_64's raw output is specified by the standard, the
// mapping (the top 53 bits, offset by half a step) is written here; std:: distributions are
// implementation-defined.
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : rng_(seed) {}
  double operator()() { return (static_cast<double>(rng_() >> 11) + 0.5) * 0x1p-53; }

 private:
  std::mt19937_64 rng_;
};

// Gutenberg-Richter above m0: M = m0 + Exp(b ln 10), by the inverse CDF M = m0 - ln(u) / (b ln 10).
double gutenberg_richter_b_value(Uniform& u, double m0, double b) { return m0 - std::log(u()) / (b * std::numbers::ln10); }

std::vector<double> gr_sample(Uniform& u, int n, double m0, double b) {
  std::vector<double> m(n);
  for (double& x : m) x = gutenberg_richter_b_value(u, m0, b);
  return m;
}

struct Ensemble {
  double mean_b = 0, spread = 0, mean_sigma = 0;  // over the repetitions
  int at_02 = 0;                                  // repetitions whose Mc was 0.2
  double lowest_mc = INFINITY;
};

constexpr int kRepetitions = 200, kEvents = 1000;

// kRepetitions catalogues of kEvents each, all starting at m0 = 0, estimated with Mc = 0 given, or
// with Mc from maximum curvature.
Ensemble estimate_ensemble(double b, bool max_curvature) {
  Uniform u(static_cast<std::uint64_t>(1000 * b) + (max_curvature ? 7 : 0));
  std::vector<double> bs;
  Ensemble e;
  for (int r = 0; r < kRepetitions; ++r) {
    const std::vector<double> m = gr_sample(u, kEvents, 0.0, b);
    const BValue v = max_curvature ? b_value(m) : b_value_above(m, 0.0);
    EXPECT_TRUE(v.sufficient) << "b " << b << " repetition " << r;
    bs.push_back(v.b);
    e.mean_sigma += v.sigma / kRepetitions;
    e.at_02 += std::abs(v.completeness - 0.2) < 1e-12;
    e.lowest_mc = std::min(e.lowest_mc, v.completeness);
  }
  for (const double x : bs) e.mean_b += x / kRepetitions;
  for (const double x : bs) e.spread += (x - e.mean_b) * (x - e.mean_b);
  e.spread = std::sqrt(e.spread / (kRepetitions - 1));
  return e;
}

// The measured numbers, in the XML report (--gtest_output=xml): bias, spread, mean sigma.
void record(const std::string& how, double b, const Ensemble& e) {
  const std::string key = how + "_b" + std::to_string(b).substr(0, 3);
  testing::Test::RecordProperty(key + "_bias", std::to_string(e.mean_b - b));
  testing::Test::RecordProperty(key + "_spread", std::to_string(e.spread));
  testing::Test::RecordProperty(key + "_mean_sigma", std::to_string(e.mean_sigma));
  testing::Test::RecordProperty(key + "_mc_0.2", std::to_string(e.at_02) + "/" + std::to_string(kRepetitions));
}

TEST(BValueAbove, RecoversTheBOfGutenbergRichterCatalogues) {
  // Mc = m0 = 0 known: the estimate's bias (b / (n - 1) in theory, 0.0015 at b = 1.5) is below 0.05,
  // and Shi & Bolt's sigma (about b / sqrt(n)) matches the spread over the repetitions within 20%.
  for (const double b : {0.8, 1.0, 1.5}) {
    const Ensemble e = estimate_ensemble(b, false);
    record("given_mc", b, e);
    EXPECT_LT(std::abs(e.mean_b - b), 0.05) << "b " << b;
    EXPECT_NEAR(e.mean_sigma / e.spread, 1.0, 0.2) << "b " << b << " spread " << e.spread;
  }
}

TEST(BValue, MaximumCurvatureOnACompleteCatalogueKeepsTheEstimateUnbiased) {
  // The catalogues start at m0 = 0, a bin edge, so [0, 0.1) is the modal bin in expectation
  // (10^(0.1 b) times the next) and Mc = 0 + 0.2. At b = 0.8 the first two bins differ by 1.6 of
  // their standard deviations, so now and then [0.1, 0.2) wins and Mc = 0.3: still complete, and
  // the exponential is memoryless, so the estimate above any complete Mc is unbiased.
  for (const double b : {0.8, 1.0, 1.5}) {
    const Ensemble e = estimate_ensemble(b, true);
    record("max_curvature", b, e);
    EXPECT_GE(e.at_02, kRepetitions * 8 / 10) << "b " << b;
    EXPECT_GE(e.lowest_mc, 0.2 - 1e-12) << "b " << b;
    EXPECT_LT(std::abs(e.mean_b - b), 0.05) << "b " << b;
    EXPECT_NEAR(e.mean_sigma / e.spread, 1.0, 0.2) << "b " << b << " spread " << e.spread;
  }
}

TEST(BValue, MaximumCurvatureSkipsAnIncompleteLowEnd) {
  // b = 1 above m0 = 0, but an event below M = 1 is detected only with probability (M - 0.7) / 0.3
  // (none below 0.7): the catalogue is complete from 1 on. The detected distribution peaks at the
  // top of the ramp, so Mc lands at 1.1 or 1.2 (the bin [0.9, 1) or [1, 1.1), plus 0.2): complete,
  // and b is recovered within 3 of Shi & Bolt's sigma. Taking every event (Mc = 0.7, the smallest
  // magnitude) instead gives a b far too low: 0.77 in expectation (log10(e) over the mean excess of
  // the detected distribution, integrated numerically), against 1 ± 0.03.
  Uniform u(2005);
  std::vector<double> m;
  while (m.size() < 3000) {
    const double x = gutenberg_richter_b_value(u, 0.0, 1.0);
    const double detect = std::clamp((x - 0.7) / 0.3, 0.0, 1.0);
    if (u() < detect) m.push_back(x);
  }
  const BValue v = b_value(m);
  ASSERT_TRUE(v.sufficient);
  EXPECT_GE(v.completeness, 1.0);
  EXPECT_LE(v.completeness, 1.2 + 1e-12);
  EXPECT_LT(std::abs(v.b - 1.0), 3 * v.sigma) << "b " << v.b << " sigma " << v.sigma << " Mc " << v.completeness;
  const BValue all = b_value_above(m, *std::min_element(m.begin(), m.end()));
  RecordProperty("mc", std::to_string(v.completeness));
  RecordProperty("b", std::to_string(v.b));
  RecordProperty("sigma", std::to_string(v.sigma));
  RecordProperty("events", v.events);
  RecordProperty("b_over_every_event", std::to_string(all.b));
  EXPECT_LT(all.b, 0.85) << "b over every event " << all.b;
}

TEST(BValue, IgnoresNanMagnitudes) {
  // The same catalogue with NaNs (events without energy) interleaved gives the same estimate, bit for bit.
  Uniform u(42);
  const std::vector<double> m = gr_sample(u, 500, 0.0, 1.0);
  std::vector<double> with_nan;
  for (const double x : m) {
    with_nan.push_back(x);
    if (with_nan.size() % 3 == 0) with_nan.push_back(kNan);
  }
  const BValue a = b_value(m), b = b_value(with_nan);
  ASSERT_TRUE(a.sufficient);
  EXPECT_EQ(b.sufficient, a.sufficient);
  EXPECT_EQ(b.events, a.events);
  EXPECT_EQ(b.completeness, a.completeness);
  EXPECT_EQ(b.mean_magnitude, a.mean_magnitude);
  EXPECT_EQ(b.b, a.b);
  EXPECT_EQ(b.sigma, a.sigma);
}

}  // namespace
}  // namespace rocksph
