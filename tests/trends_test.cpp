// The trend checks of verification/trends.cpp (SPEC.md §9) on synthetic scheme results: each trend
// passes when the four schemes follow the paper and fails when they go the other way, so that a
// reversed direction in a check cannot pass unnoticed (the full runs exercise them only in
// `rocksph verify --trends` and `reproduce`, outside the default suite).
#include "verification/trends.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace rocksph {
namespace {

using nlohmann::json;

// A minimal result.json with what trend_checks reads: a 5 x 5 lattice, failed particles in a row
// across the middle (the main band, spanning left to right) plus `scatter` isolated ones.
json result(double m, double peak, double strain, int ae_before, int ae_total, int rate_max, double rate_strain,
            int scatter) {
  std::vector<int> state(25, 0);
  for (int c = 0; c < 5; ++c) state[2 * 5 + c] = 2;             // row 2: the band
  for (int k = 0; k < scatter; ++k) state[(k % 2) * 20 + 2 * (k / 2)] = 2;  // rows 0 and 4, not adjacent to row 2
  json r;
  r["parameters"]["heterogeneity"]["weibull_m"] = m;
  r["summary"] = {{"peak_stress_MPa", peak}, {"peak_strain", strain}, {"ae_before_peak", ae_before},
                  {"ae_total", ae_total}, {"ae_rate_max", rate_max}, {"ae_rate_max_strain", rate_strain}};
  r["lattice"] = {{"nx", 5}, {"ny", 5}};
  r["final_state"]["state"] = state;
  return r;
}

std::map<std::string, Check> by_name(const std::vector<Check>& checks) {
  std::map<std::string, Check> out;
  for (const auto& c : checks) out[c.name] = c;
  return out;
}

// The paper's direction in every trend (schemes 1-4; given out of order: sorted by m).
std::vector<json> as_in_the_paper() {
  return {result(4.0, 38.8, 1.570e-3, 137, 672, 45, 1.644e-3, 1), result(2.5, 28.2, 1.266e-3, 336, 929, 18, 1.410e-3, 5),
          result(5.0, 42.8, 1.680e-3, 68, 602, 50, 1.758e-3, 0), result(3.0, 32.3, 1.381e-3, 260, 742, 35, 1.446e-3, 3)};
}

// Every trend reversed: the same numbers assigned to the schemes in the opposite order of m.
std::vector<json> reversed() {
  return {result(2.5, 42.8, 1.680e-3, 68, 602, 50, 1.758e-3, 0), result(3.0, 38.8, 1.570e-3, 137, 672, 45, 1.644e-3, 1),
          result(4.0, 32.3, 1.381e-3, 260, 742, 35, 1.446e-3, 3), result(5.0, 28.2, 1.266e-3, 336, 929, 18, 1.410e-3, 5)};
}

const char* directional[] = {"trend.peak_stress_rises",  "trend.peak_strain_rises", "trend.ae_before_peak_falls",
                             "trend.ae_total_falls",     "trend.ae_rate_max_rises", "trend.scatter_outside_band_falls"};

TEST(Trends, EachPassesInThePapersDirection) {
  const auto c = by_name(trend_checks(as_in_the_paper()));
  for (const char* name : directional) {
    ASSERT_TRUE(c.count(name)) << name;
    EXPECT_TRUE(c.at(name).pass) << name << ": " << c.at(name).note;
    EXPECT_EQ(c.at(name).measured, 1.0) << name;
  }
  EXPECT_TRUE(c.at("trend.ae_rate_max_after_peak").pass);
  EXPECT_NE(c.at("trend.peak_stress_rises").note.find("28.20, 32.30, 38.80, 42.80"), std::string::npos)
      << c.at("trend.peak_stress_rises").note;
}

TEST(Trends, EachFailsInTheOppositeDirection) {
  const auto c = by_name(trend_checks(reversed()));
  for (const char* name : directional) {
    ASSERT_TRUE(c.count(name)) << name;
    EXPECT_FALSE(c.at(name).pass) << name << ": " << c.at(name).note;
    EXPECT_EQ(c.at(name).measured, 0.0) << name;
  }
}

// One step against the trend is a third of the consecutive pairs: the share, not a yes/no.
TEST(Trends, ShareCountsConsecutivePairs) {
  auto rs = as_in_the_paper();
  rs[0]["summary"]["peak_stress_MPa"] = 30.0;  // scheme 3 (m = 4) below scheme 2: 2 of 3 pairs rise
  const auto c = by_name(trend_checks(rs));
  EXPECT_NEAR(c.at("trend.peak_stress_rises").measured, 2.0 / 3.0, 1e-15);
  EXPECT_FALSE(c.at("trend.peak_stress_rises").pass);
  rs[0]["summary"]["peak_stress_MPa"] = 32.3;  // equal to scheme 2: not a rise
  EXPECT_NEAR(by_name(trend_checks(rs)).at("trend.peak_stress_rises").measured, 2.0 / 3.0, 1e-15);
}

TEST(Trends, MaxRateBeforeThePeakFails) {
  auto rs = as_in_the_paper();
  rs[2]["summary"]["ae_rate_max_strain"] = 1.0e-3;  // scheme 4's maximum rate before its peak
  const auto c = by_name(trend_checks(rs));
  EXPECT_NEAR(c.at("trend.ae_rate_max_after_peak").measured, 0.75, 1e-15);
  EXPECT_FALSE(c.at("trend.ae_rate_max_after_peak").pass);
}

TEST(Trends, PrePeakShareOrder) {
  // Shares 336/929 = 0.362, 260/742 = 0.350, 137/672 = 0.204, 68/602 = 0.113: largest scheme 1, not 2.
  const auto c = by_name(trend_checks(as_in_the_paper()));
  EXPECT_EQ(c.at("trend.pre_peak_share_order").measured, 1.0);
  auto rs = as_in_the_paper();
  rs[3]["summary"]["ae_before_peak"] = 300;  // scheme 2: 300/742 = 0.404, now the largest
  EXPECT_EQ(by_name(trend_checks(rs)).at("trend.pre_peak_share_order").measured, 2.0);
}

TEST(Trends, MainBandOnTheSyntheticLattice) {
  const ShearBand b = main_shear_band(result(2.5, 1, 1, 1, 1, 1, 1, 3));
  EXPECT_EQ(b.particles, 5);
  EXPECT_EQ(b.failed, 8);
  EXPECT_TRUE(b.spans);
  EXPECT_EQ(b.faces, "left+right");
  EXPECT_NEAR(b.angle_deg, 0.0, 1e-9);
  EXPECT_NEAR(b.outside_share, 3.0 / 8.0, 1e-15);
}

}  // namespace
}  // namespace rocksph
