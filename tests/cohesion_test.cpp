#include "solver/cohesion.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_sf_gamma.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rocksph {

namespace {
Heterogeneity shape(double m) {
  Heterogeneity h;
  h.weibull_m = m;
  return h;
}
}  // namespace

TEST(Cohesion, UniformFieldIsOpenAndReproducible) {
  const auto a = uniform_field(5000, 2020), b = uniform_field(5000, 2020), c = uniform_field(5000, 2021);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (double u : a) {
    EXPECT_GT(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

TEST(Cohesion, GeneratorIsGslMt19937) {
  // mt19937 seeded with 5489 (the reference seed): its first 32-bit output is 3499211612, so
  // GSL's uniform (x / 2^32) is 0.8147236863931789. A different engine would not give it.
  const auto u = uniform_field(1, 5489);
  EXPECT_DOUBLE_EQ(u[0], 3499211612.0 / 4294967296.0);
}

TEST(Cohesion, EmpiricalDistributionMatchesWeibullCdf) {
  for (double m : {2.5, 3.0, 4.0, 5.0}) {
    auto c = weibull_cohesion(uniform_field(5000, 7), shape(m));
    std::sort(c.begin(), c.end());
    // Kolmogorov-Smirnov distance against p(c) = 1 - exp(-(c/x0)^m) (Eq. 12).
    double d = 0;
    const double n = static_cast<double>(c.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
      const double p = 1.0 - std::exp(-std::pow(c[i] / 33e6, m));
      d = std::max({d, std::abs(p - i / n), std::abs(p - (i + 1) / n)});
    }
    // 1.63 / sqrt(n) is the 1% critical value: a correct sampler fails this one time in a hundred
    // seeds, and this seed is fixed.
    EXPECT_LT(d, 1.63 / std::sqrt(n)) << "m = " << m;
    const double mean = std::accumulate(c.begin(), c.end(), 0.0) / n;
    const double expected = 33e6 * gsl_sf_gamma(1 + 1 / m);  // 29.28, 29.47, 29.91, 30.30 MPa
    EXPECT_NEAR(mean, expected, 0.02 * expected) << "m = " << m;
  }
}

TEST(Cohesion, SpecMeans) {
  const double means[] = {29.28e6, 29.47e6, 29.91e6, 30.30e6};
  const double ms[] = {2.5, 3.0, 4.0, 5.0};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(33e6 * gsl_sf_gamma(1 + 1 / ms[k]), means[k], 0.01e6);
}

TEST(Cohesion, SameProbabilityAtTheSamePositionInEveryScheme) {
  const auto u = uniform_field(5000, 2020);
  const auto c1 = weibull_cohesion(u, shape(2.5)), c4 = weibull_cohesion(u, shape(5.0));
  std::vector<std::size_t> r1(u.size()), r4(u.size());
  std::iota(r1.begin(), r1.end(), 0);
  std::iota(r4.begin(), r4.end(), 0);
  std::sort(r1.begin(), r1.end(), [&](auto a, auto b) { return c1[a] < c1[b]; });
  std::sort(r4.begin(), r4.end(), [&](auto a, auto b) { return c4[a] < c4[b]; });
  EXPECT_EQ(r1, r4);  // rank-identical
  // Where u = 1 - 1/e every scheme has c = x0.
  const std::vector<double> pivot{1.0 - std::exp(-1.0)};
  for (double m : {2.5, 3.0, 4.0, 5.0}) EXPECT_NEAR(weibull_cohesion(pivot, shape(m))[0], 33e6, 1e-6);
  // The smaller m, the wider the spread (paper Section 4).
  EXPECT_GT(*std::max_element(c1.begin(), c1.end()), *std::max_element(c4.begin(), c4.end()));
  EXPECT_LT(*std::min_element(c1.begin(), c1.end()), *std::min_element(c4.begin(), c4.end()));
}

TEST(Cohesion, MeanMatchedScale) {
  Heterogeneity h = shape(3.0);
  h.mean_matched = true;
  EXPECT_NEAR(weibull_scale(h), 33e6 / gsl_sf_gamma(4.0 / 3.0), 1e-3);
  auto c = weibull_cohesion(uniform_field(20000, 3), h);
  EXPECT_NEAR(std::accumulate(c.begin(), c.end(), 0.0) / c.size(), 33e6, 0.01 * 33e6);
}

}  // namespace rocksph

namespace rocksph {
namespace {

TEST(Cohesion, EveryAcceptedShapeGivesFinitePositiveCohesionsAtTheGeneratorsExtremes) {
  const std::vector<double> extremes = {std::ldexp(1.0, -32), 0.5, 1.0 - std::ldexp(1.0, -32)};
  for (bool mean_matched : {false, true}) {
    Heterogeneity h;
    h.mean_matched = mean_matched;
    h.weibull_m = min_weibull_shape(h);
    for (double c : weibull_cohesion(extremes, h)) EXPECT_TRUE(std::isfinite(c) && c > 0) << h.weibull_m << ": " << c;
    // Below the bound the field is refused, naming the shape, whatever path reached the sampler.
    h.weibull_m = 0.003;
    try {
      weibull_cohesion(extremes, h);
      ADD_FAILURE() << "m = 0.003 sampled";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field, "heterogeneity.weibull_m");
    }
  }
}

// The fixed physical grid (heterogeneity.cell): the material is the same whatever dx.
TEST(Cohesion, CellFieldAtTheLatticeSpacingIsTheParticleField) {
  Geometry g;  // the paper's 50 x 100 lattice at dx = 1 mm
  Heterogeneity h = shape(3.0);
  const auto per_particle = specimen_cohesion(50, 100, g, h);
  h.cell = 1e-3;
  EXPECT_EQ(specimen_cohesion(50, 100, g, h), per_particle);  // bit for bit: the goldens rest on it
}

TEST(Cohesion, CellFieldIsTheSameMaterialOnAFinerAndACoarserLattice) {
  Heterogeneity h = shape(2.5);
  h.seed = 11;
  h.cell = 1e-3;
  Geometry g1, g05, g2;
  g05.dx = 0.5e-3;
  g2.dx = 2e-3;
  const auto c1 = specimen_cohesion(50, 100, g1, h);
  const auto c05 = specimen_cohesion(100, 200, g05, h);
  const auto c2 = specimen_cohesion(25, 50, g2, h);
  for (int row = 0; row < 200; ++row)  // four half-size particles in each 1 mm cell
    for (int col = 0; col < 100; ++col) ASSERT_EQ(c05[row * 100 + col], c1[(row / 2) * 50 + col / 2]) << row << "," << col;
  for (int row = 0; row < 50; ++row)  // a 2 mm particle's centre is the corner of four cells: the upper right one
    for (int col = 0; col < 25; ++col) ASSERT_EQ(c2[row * 25 + col], c1[(2 * row + 1) * 50 + 2 * col + 1]) << row << "," << col;
}

TEST(Cohesion, CellIndexPutsAnEdgeInTheUpperCellAndClampsTheLast) {
  EXPECT_EQ(cell_index(0, 2e-3, 1e-3, 50), 1);    // centre 1 mm: on the edge between cells 0 and 1
  EXPECT_EQ(cell_index(3, 0.25e-3, 1e-3, 50), 0); // centre 0.875 mm
  EXPECT_EQ(cell_index(4, 0.25e-3, 1e-3, 50), 1); // centre 1.125 mm
  EXPECT_EQ(cell_index(24, 3e-3, 1e-3, 50), 49);  // 73.5 mm lies past the 50 mm side: the last cell
}

TEST(Cohesion, CellMustBeFiniteAndNonNegative) {
  for (double bad : {-1e-3, std::nan(""), HUGE_VAL, 1e-12}) {
    RunParams p;
    p.heterogeneity.cell = bad;
    try {
      validate(p);
      ADD_FAILURE() << "cell " << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field, "heterogeneity.cell") << bad;
    }
  }
}

}  // namespace
}  // namespace rocksph
