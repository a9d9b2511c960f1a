// The AE catalogue of solver/ae_catalogue.hpp: the magnitude against Hazzard & Young's formula
// evaluated by hand, and the space-time clustering against hand-made failure sets whose clusters,
// summed energies and energy-weighted centroids are worked out in the comments, and against a
// brute-force all-pairs union-find on a random catalogue (the sliding window must lose no link).
#include "solver/ae_catalogue.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

namespace rocksph {
namespace {

constexpr double kMm = 1e-3;
constexpr double kTol = 1e-15;  // m: positions are a few mm, sums of a few terms

TEST(AeMagnitude, IsTwoThirdsLog10EnergyLessThreePointTwo) {
  // M = (2/3) log10(E) - 3.2: log10(1) = 0 gives -3.2, log10(1000) = 3 gives 2 - 3.2 = -1.2.
  EXPECT_DOUBLE_EQ(ae_magnitude(1.0), -3.2);
  EXPECT_DOUBLE_EQ(ae_magnitude(1000.0), -1.2);
  EXPECT_DOUBLE_EQ(ae_magnitude(1e-6), 2.0 / 3.0 * -6.0 - 3.2);
}

TEST(AeMagnitude, IsNanWithoutEnergy) {
  EXPECT_TRUE(std::isnan(ae_magnitude(0.0)));
  EXPECT_TRUE(std::isnan(ae_magnitude(-0.0)));
  EXPECT_TRUE(std::isnan(ae_magnitude(-1.0)));
  EXPECT_TRUE(std::isnan(ae_magnitude(std::nan(""))));
  EXPECT_TRUE(std::isnan(ae_magnitude(INFINITY)));
}

// A cluster against the one worked out by hand: its first failure, time, centroid, summed energy,
// size and magnitude.
void expect_cluster(const AeCluster& got, const AeCluster& want) {
  EXPECT_EQ(got.first, want.first);
  EXPECT_EQ(got.step, want.step);
  EXPECT_DOUBLE_EQ(got.time, want.time);
  EXPECT_EQ(got.failures, want.failures);
  EXPECT_DOUBLE_EQ(got.energy, want.energy);
  EXPECT_NEAR(got.x, want.x, kTol);
  EXPECT_NEAR(got.y, want.y, kTol);
  EXPECT_DOUBLE_EQ(got.magnitude, want.magnitude);
}

// Radius 2.5 mm, duration 1 us: the window of the hand-made sets below.
const ClusterWindow kWindow{2.5 * kMm, 1e-6};

TEST(ClusterFailures, SeparatesClustersInSpaceAndSplitsOneInTime) {
  // A at the origin and B 10 mm to the right, then A's place again after a 2.5 us gap (> 1 us).
  const std::vector<Failure> f = {
      {10, 1.0e-6, 0.0, 0.0, 1.0},            // 0: A
      {10, 1.0e-6, 2 * kMm, 0.0, 3.0},        // 1: A, 2 mm from 0
      {11, 1.1e-6, 10 * kMm, 0.0, 2.0},       // 2: B, 8 mm from 1
      {12, 1.5e-6, 0.0, 1 * kMm, 4.0},        // 3: A, 1 mm from 0 and 0.5 us after it
      {13, 1.6e-6, 11 * kMm, 1 * kMm, 1.0},   // 4: B, sqrt(2) mm from 2
      {40, 4.0e-6, 0.0, 0.0, 5.0},            // 5: C, 2.5 us after 3 (the last of A)
      {41, 4.2e-6, 1 * kMm, 1 * kMm, 5.0},    // 6: C
  };
  const std::vector<AeCluster> c = cluster_failures(f, kWindow);
  ASSERT_EQ(c.size(), 3u);
  // A = {0, 1, 3}: E = 1 + 3 + 4 = 8; x = (0·1 + 2·3 + 0·4) / 8 = 0.75 mm; y = (0 + 0 + 1·4) / 8 = 0.5 mm.
  expect_cluster(c[0], {10, 1.0e-6, 0.75 * kMm, 0.5 * kMm, 8.0, 3, ae_magnitude(8.0), 0});
  // B = {2, 4}: E = 3; x = (10·2 + 11·1) / 3 = 31/3 mm; y = (0 + 1·1) / 3 = 1/3 mm.
  expect_cluster(c[1], {11, 1.1e-6, 31.0 / 3.0 * kMm, 1.0 / 3.0 * kMm, 3.0, 2, ae_magnitude(3.0), 2});
  // C = {5, 6}: E = 10, equal weights: the midpoint (0.5, 0.5) mm.
  expect_cluster(c[2], {40, 4.0e-6, 0.5 * kMm, 0.5 * kMm, 10.0, 2, ae_magnitude(10.0), 5});
}

TEST(ClusterFailures, ChainsLinkFailuresBeyondTheRadius) {
  // A-B and B-C are 2 mm apart, A-C 4 mm (> 2.5 mm): single linkage makes one event of the three.
  const std::vector<Failure> f = {{1, 0.0, 0.0, 0.0, 1.0}, {1, 0.0, 2 * kMm, 0.0, 1.0}, {1, 0.0, 4 * kMm, 0.0, 1.0}};
  const std::vector<AeCluster> c = cluster_failures(f, kWindow);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].failures, 3);
  EXPECT_NEAR(c[0].x, 2 * kMm, kTol);
}

TEST(ClusterFailures, ChainsLinkFailuresBeyondTheDuration) {
  // One place, 0.8 us apart: each within 1 us of the one before, the last 1.6 us after the first.
  const std::vector<Failure> f = {{1, 0.0, 0.0, 0.0, 1.0}, {2, 0.8e-6, 0.0, 0.0, 1.0}, {3, 1.6e-6, 0.0, 0.0, 1.0}};
  const std::vector<AeCluster> c = cluster_failures(f, kWindow);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].failures, 3);
  EXPECT_EQ(c[0].step, 1);
}

TEST(ClusterFailures, AFailureLinkingTwoClustersMergesThem) {
  // 0 and 2 are 4 mm apart (two clusters), 1 is 50 mm away; 3 lies between 0 and 2 (2 mm from each)
  // and merges them. The output keeps the order of the first failures: {0, 2, 3} then {1}.
  const std::vector<Failure> f = {
      {1, 0.0, 0.0, 0.0, 1.0},
      {1, 0.0, 50 * kMm, 0.0, 7.0},
      {1, 0.0, 4 * kMm, 0.0, 1.0},
      {2, 0.5e-6, 2 * kMm, 0.0, 2.0},
  };
  const std::vector<AeCluster> c = cluster_failures(f, kWindow);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].first, 0);
  EXPECT_EQ(c[0].failures, 3);
  EXPECT_DOUBLE_EQ(c[0].energy, 4.0);
  EXPECT_NEAR(c[0].x, (0 * 1 + 4 * 1 + 2 * 2) / 4.0 * kMm, kTol);  // = 2 mm
  EXPECT_EQ(c[1].first, 1);
  EXPECT_EQ(c[1].failures, 1);
  EXPECT_DOUBLE_EQ(c[1].energy, 7.0);
  EXPECT_DOUBLE_EQ(c[1].x, 50 * kMm);
}

TEST(ClusterFailures, LinksAtExactlyTheRadiusAndTheDuration) {
  // The rule's inequalities are <=: 2.5 mm apart along x and 1 us apart in time still link (hypot is
  // exact along an axis).
  const std::vector<Failure> f = {{1, 0.0, 0.0, 0.0, 1.0}, {2, 1e-6, 2.5 * kMm, 0.0, 1.0}};
  EXPECT_EQ(cluster_failures(f, kWindow).size(), 1u);
}

TEST(ClusterFailures, RadiusZeroOrNegativeDurationGivesOneClusterPerFailure) {
  // Three coincident simultaneous failures: they link under kWindow, never with radius 0 or
  // duration < 0.
  const std::vector<Failure> f = {{1, 0.0, 1 * kMm, 1 * kMm, 1.0}, {1, 0.0, 1 * kMm, 1 * kMm, 2.0},
                                  {1, 0.0, 1 * kMm, 1 * kMm, 3.0}};
  EXPECT_EQ(cluster_failures(f, kWindow).size(), 1u);
  for (const ClusterWindow w : {ClusterWindow{0.0, 1e-6}, ClusterWindow{-1.0, 1e-6}, ClusterWindow{2.5 * kMm, -1e-9},
                                ClusterWindow{std::nan(""), 1e-6}, ClusterWindow{2.5 * kMm, std::nan("")}}) {
    const std::vector<AeCluster> c = cluster_failures(f, w);
    ASSERT_EQ(c.size(), 3u) << "radius " << w.radius << " duration " << w.duration;
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(c[i].first, i);
      EXPECT_EQ(c[i].failures, 1);
      EXPECT_DOUBLE_EQ(c[i].energy, f[i].energy);
    }
  }
}

TEST(ClusterFailures, DurationZeroLinksOnlySimultaneousFailures) {
  // 0 and 1 share a time; 2 is 1e-12 s later at the same place.
  const std::vector<Failure> f = {
      {1, 1e-6, 0.0, 0.0, 1.0}, {1, 1e-6, 1 * kMm, 0.0, 1.0}, {2, 1e-6 + 1e-12, 0.0, 0.0, 1.0}};
  const std::vector<AeCluster> c = cluster_failures(f, {2.5 * kMm, 0.0});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].failures, 2);
  EXPECT_EQ(c[1].first, 2);
}

TEST(ClusterFailures, ZeroEnergyClusterHasTheMeanCentroidAndNoMagnitude) {
  // No energy to weigh by: the centroid is the plain mean ((0 + 1) / 2, (0 + 2) / 2) mm.
  const std::vector<Failure> f = {{5, 0.0, 0.0, 0.0, 0.0}, {5, 0.0, 1 * kMm, 2 * kMm, 0.0}};
  const std::vector<AeCluster> c = cluster_failures(f, kWindow);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_DOUBLE_EQ(c[0].energy, 0.0);
  EXPECT_NEAR(c[0].x, 0.5 * kMm, kTol);
  EXPECT_NEAR(c[0].y, 1.0 * kMm, kTol);
  EXPECT_TRUE(std::isnan(c[0].magnitude));
}

TEST(ClusterFailures, EmptyInputGivesNoClusters) { EXPECT_TRUE(cluster_failures({}, kWindow).empty()); }

// A random catalogue like a run's: failures at sorted random steps of dt over `span`, at random places
// in the 50 x 100 mm specimen, with random energies. std::mt19937_64's raw output is specified by
// the standard; the mapping to (0, 1) is written here (std:: distributions are implementation-defined).
std::vector<Failure> random_catalogue(std::size_t n, double span, double dt, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&rng] { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1p-53; };
  const int steps = static_cast<int>(span / dt);
  std::vector<int> at(n);
  for (auto& s : at) s = static_cast<int>(uniform() * steps);
  std::sort(at.begin(), at.end());
  std::vector<Failure> f(n);
  // A braced list evaluates left to right: x, y, then the energy, on every compiler.
  for (std::size_t i = 0; i < n; ++i)
    f[i] = {at[i], at[i] * dt, 50 * kMm * uniform(), 100 * kMm * uniform(), uniform()};
  return f;
}

// The rule applied to every pair, with no window, by a union-find of its own (squared distances).
std::vector<int> brute_force_firsts(const std::vector<Failure>& f, const ClusterWindow& w) {
  std::vector<std::size_t> root(f.size());
  std::iota(root.begin(), root.end(), std::size_t{0});
  auto find = [&root](std::size_t i) {
    while (root[i] != i) i = root[i];
    return i;
  };
  for (std::size_t a = 0; a < f.size(); ++a)
    for (std::size_t b = a + 1; b < f.size(); ++b) {
      const double dx = f[a].x - f[b].x, dy = f[a].y - f[b].y;
      if (dx * dx + dy * dy <= w.radius * w.radius && f[b].time - f[a].time <= w.duration) {
        const std::size_t ra = find(a), rb = find(b);
        root[std::max(ra, rb)] = std::min(ra, rb);
      }
    }
  std::vector<int> first(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) first[i] = static_cast<int>(find(i));
  return first;
}

TEST(ClusterFailures, AgreesWithAllPairsOnARandomCatalogue) {
  // 3000 failures over 20 us in steps of 10 ns, a 1.3 us window: a few hundred in the window at a time.
  const ClusterWindow w{2.5 * kMm, 1.3e-6};
  const std::vector<Failure> f = random_catalogue(3000, 20e-6, 1e-8, 20200077);
  const std::vector<int> want_first = brute_force_firsts(f, w);
  const std::vector<AeCluster> c = cluster_failures(f, w);
  // Every failure's cluster (named by its first failure) is the brute force's; count them per cluster.
  std::vector<int> size_of(f.size(), 0);
  std::vector<double> energy_of(f.size(), 0.0);  // random energies: a different membership shows here
  for (std::size_t i = 0; i < f.size(); ++i) ++size_of[want_first[i]], energy_of[want_first[i]] += f[i].energy;
  std::size_t want_clusters = 0;
  for (std::size_t i = 0; i < f.size(); ++i) want_clusters += want_first[i] == static_cast<int>(i);
  ASSERT_EQ(c.size(), want_clusters);
  EXPECT_GT(want_clusters, 10u);
  EXPECT_LT(want_clusters, f.size() / 2);  // the window does link: not one failure per event
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (k > 0) {
      EXPECT_LT(c[k - 1].first, c[k].first);
    }
    EXPECT_EQ(want_first[c[k].first], c[k].first);
    EXPECT_EQ(c[k].failures, size_of[c[k].first]);
    EXPECT_NEAR(c[k].energy, energy_of[c[k].first], 1e-12);
  }
}

TEST(ClusterFailures, ClustersARunSizedCatalogueQuickly) {
  // 1e5 failures over 1.35 ms in 10 ns steps with a 1.3 us window (about 100 failures in it): done
  // in well under a second (not timed here); every failure lands in exactly one cluster.
  const std::vector<Failure> f = random_catalogue(100000, 1.35e-3, 1e-8, 5);
  const std::vector<AeCluster> c = cluster_failures(f, {2.5 * kMm, 1.3e-6});
  int joined = 0;
  double energy = 0, want_energy = 0;
  for (const AeCluster& k : c) joined += k.failures, energy += k.energy;
  for (const Failure& g : f) want_energy += g.energy;
  EXPECT_EQ(joined, 100000);
  EXPECT_NEAR(energy, want_energy, 1e-9 * want_energy);
  EXPECT_LT(c.size(), f.size());
}

}  // namespace
}  // namespace rocksph
