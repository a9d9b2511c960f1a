// The trend checks of verification/checks/trends.cpp (SPEC.md §9) on synthetic scheme results: each trend
// passes when the four schemes follow the paper and fails when they go the other way, so that a
// reversed direction in a check cannot pass unnoticed (the full runs exercise them only in
// `rocksph verify --trends` and `reproduce`, outside the default suite).
#include "verification/checks/trends.hpp"

#include <gtest/gtest.h>

#include <map>
#include <utility>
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

std::map<std::string, Check> by_name_trends(const std::vector<Check>& checks) {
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
  const auto c = by_name_trends(trend_checks(as_in_the_paper()));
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
  const auto c = by_name_trends(trend_checks(reversed()));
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
  const auto c = by_name_trends(trend_checks(rs));
  EXPECT_NEAR(c.at("trend.peak_stress_rises").measured, 2.0 / 3.0, 1e-15);
  EXPECT_FALSE(c.at("trend.peak_stress_rises").pass);
  rs[0]["summary"]["peak_stress_MPa"] = 32.3;  // equal to scheme 2: not a rise
  EXPECT_NEAR(by_name_trends(trend_checks(rs)).at("trend.peak_stress_rises").measured, 2.0 / 3.0, 1e-15);
}

TEST(Trends, MaxRateBeforeThePeakFails) {
  auto rs = as_in_the_paper();
  rs[2]["summary"]["ae_rate_max_strain"] = 1.0e-3;  // scheme 4's maximum rate before its peak
  const auto c = by_name_trends(trend_checks(rs));
  EXPECT_NEAR(c.at("trend.ae_rate_max_after_peak").measured, 0.75, 1e-15);
  EXPECT_FALSE(c.at("trend.ae_rate_max_after_peak").pass);
}

TEST(Trends, PrePeakShareOrder) {
  // Shares 336/929 = 0.362, 260/742 = 0.350, 137/672 = 0.204, 68/602 = 0.113: largest scheme 1, not 2.
  const auto c = by_name_trends(trend_checks(as_in_the_paper()));
  EXPECT_EQ(c.at("trend.pre_peak_share_order").measured, 1.0);
  auto rs = as_in_the_paper();
  rs[3]["summary"]["ae_before_peak"] = 300;  // scheme 2: 300/742 = 0.404, now the largest
  EXPECT_EQ(by_name_trends(trend_checks(rs)).at("trend.pre_peak_share_order").measured, 2.0);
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

// A result.json with only a lattice nx x ny and the failed particles given as (row, col), row 0 at
// the bottom: what main_shear_band reads.
json lattice(int nx, int ny, const std::vector<std::pair<int, int>>& failed) {
  std::vector<int> state(static_cast<std::size_t>(nx) * ny, 0);
  for (auto [row, col] : failed) state[static_cast<std::size_t>(row) * nx + col] = 1;
  json r;
  r["lattice"] = {{"nx", nx}, {"ny", ny}};
  r["final_state"]["state"] = state;
  return r;
}

TEST(MainShearBand, DiagonalLineIsAt45DegreesAndSpans) {
  std::vector<std::pair<int, int>> up, down;
  for (int k = 0; k < 10; ++k) up.push_back({k, k}), down.push_back({k, 9 - k});
  const ShearBand b = main_shear_band(lattice(10, 10, up));
  EXPECT_EQ(b.particles, 10);
  EXPECT_EQ(b.failed, 10);
  EXPECT_NEAR(b.angle_deg, 45.0, 1e-9);
  EXPECT_TRUE(b.spans);
  EXPECT_EQ(b.faces, "left+right+bottom+top");
  EXPECT_NEAR(b.width_spacings, 1.0, 1e-9);  // one particle thick
  EXPECT_EQ(b.outside_share, 0.0);
  const ShearBand d = main_shear_band(lattice(10, 10, down));
  EXPECT_NEAR(d.angle_deg, -45.0, 1e-9);
  EXPECT_TRUE(d.spans);
}

TEST(MainShearBand, ClusterTouchingNoFaceOrOneFaceDoesNotSpan) {
  std::vector<std::pair<int, int>> block;
  for (int r = 4; r <= 6; ++r)
    for (int c = 4; c <= 6; ++c) block.push_back({r, c});
  const ShearBand b = main_shear_band(lattice(10, 10, block));
  EXPECT_EQ(b.particles, 9);
  EXPECT_FALSE(b.spans);
  EXPECT_EQ(b.faces, "");
  std::vector<std::pair<int, int>> stub;
  for (int r = 0; r < 5; ++r) stub.push_back({r, 5});  // from the bottom face half way up
  const ShearBand s = main_shear_band(lattice(10, 10, stub));
  EXPECT_FALSE(s.spans);
  EXPECT_EQ(s.faces, "bottom");
  EXPECT_NEAR(s.angle_deg, 90.0, 1e-9);
}

TEST(MainShearBand, TheLargestClusterIsTheBandAndCornersConnect) {
  // A through-going column (10) and a separate 2 x 2 block (4); the column's cells touch only at
  // corners in one place, which still connects them (8-connected).
  std::vector<std::pair<int, int>> f;
  for (int r = 0; r < 10; ++r) f.push_back({r, r < 5 ? 2 : 3});
  for (auto rc : {std::pair{2, 7}, {2, 8}, {3, 7}, {3, 8}}) f.push_back(rc);
  const ShearBand b = main_shear_band(lattice(10, 10, f));
  EXPECT_EQ(b.particles, 10);
  EXPECT_EQ(b.failed, 14);
  EXPECT_TRUE(b.spans);
  EXPECT_EQ(b.faces, "bottom+top");
  EXPECT_NEAR(b.outside_share, 4.0 / 14.0, 1e-15);
  EXPECT_EQ(main_shear_band(lattice(10, 10, {})).particles, 0);
  EXPECT_FALSE(main_shear_band(lattice(10, 10, {})).spans);
}

// A whole result that passes every sanity check: a 10 x 10 lattice with a diagonal band of 10 failed
// particles (6 shear, 4 tensile), 10 events, and a curve on the discretised modulus E' x 0.9452.
json sane_result() {
  std::vector<std::pair<int, int>> diagonal;
  for (int k = 0; k < 10; ++k) diagonal.push_back({k, k});
  json r = lattice(10, 10, diagonal);
  const double youngs = 25e9, poisson = 0.3;
  const double e_lattice = youngs / (1 - poisson * poisson) * 0.9452;
  std::vector<double> strain, stress;
  for (int k = 0; k <= 200; ++k) strain.push_back(k * 1e-5), stress.push_back(e_lattice * k * 1e-5 / 1e6);
  r["curve"] = {{"strain", strain}, {"stress_MPa", stress}};
  r["parameters"]["material"] = {{"youngs", youngs}, {"poisson", poisson}};
  r["parameters"]["numerics"]["gradient_correction"] = false;
  r["summary"] = {{"ae_total", 10}, {"failed_shear", 6}, {"failed_tensile", 4}, {"peak_strain", 1.5e-3},
                  {"peak_stress_MPa", 35.0}};
  r["events"] = json::array();
  for (int k = 0; k < 10; ++k) r["events"].push_back({{"step", 100 + k}, {"particle", 11 * k}});
  r["cohesion_MPa"] = std::vector<double>(100, 33.0);
  return r;
}

TEST(RunSanity, AllPassOnAConsistentResult) {
  const auto c = by_name_trends(run_sanity_checks(sane_result(), "s1"));
  for (const char* name : {"s1.ae_equals_failed", "s1.ae_equals_events", "s1.ae_within_particles",
                           "s1.pre_peak_modulus", "s1.peak_below_elastic_line", "s1.main_band_spans"}) {
    ASSERT_TRUE(c.count(name)) << name;
    EXPECT_TRUE(c.at(name).pass) << name << ": " << c.at(name).note;
  }
  EXPECT_NEAR(c.at("s1.pre_peak_modulus").measured, c.at("s1.pre_peak_modulus").expected, 1e-6);
}

TEST(RunSanity, EachCheckFailsOnItsInconsistency) {
  auto fails = [](const json& r, const std::string& name) {
    const auto c = by_name_trends(run_sanity_checks(r, "s1"));
    return c.count(name) && !c.at(name).pass;
  };
  json r = sane_result();
  r["summary"]["failed_tensile"] = 5;  // 11 failed particles, 10 AE events
  EXPECT_TRUE(fails(r, "s1.ae_equals_failed"));
  EXPECT_FALSE(fails(r, "s1.ae_equals_events"));
  r = sane_result();
  r["events"].erase(r["events"].size() - 1);
  EXPECT_TRUE(fails(r, "s1.ae_equals_events"));
  EXPECT_FALSE(fails(r, "s1.ae_equals_failed"));
  r = sane_result();
  r["cohesion_MPa"] = std::vector<double>(9, 33.0);  // fewer particles than AE events
  EXPECT_TRUE(fails(r, "s1.ae_within_particles"));
  r = sane_result();
  for (auto& v : r["curve"]["stress_MPa"]) v = v.get<double>() * 0.9;  // 10% soft
  EXPECT_TRUE(fails(r, "s1.pre_peak_modulus"));
  r = sane_result();
  r["summary"]["peak_stress_MPa"] = 40.0;  // above 0.945 E' eps_c = 38.9 MPa
  EXPECT_TRUE(fails(r, "s1.peak_below_elastic_line"));
  r = sane_result();
  r["final_state"]["state"] = std::vector<int>(100, 0);
  r["final_state"]["state"][55] = 1;  // one failed particle in the middle
  EXPECT_TRUE(fails(r, "s1.main_band_spans"));
}

}  // namespace
}  // namespace rocksph
