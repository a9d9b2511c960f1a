// The AE catalogue of a run (solver/ae_statistics.hpp): the b-value's parts, each over the events it
// names, with the whole catalogue's completeness for all of them; and the catalogue of a real run
// against its failures (every failure in exactly one event, the energy conserved).
#include "solver/ae_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "solver/run.hpp"
#include "small_specimen.hpp"

namespace rocksph {
namespace {

// Gutenberg-Richter magnitudes of a given b above 0, drawn from raw engine bits (portable: no std::
// distribution).
std::vector<double> gutenberg_richter(double b, int n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::vector<double> m;
  for (int i = 0; i < n; ++i) {
    const double u = (static_cast<double>(g() >> 11) + 0.5) * 0x1.0p-53;  // (0, 1)
    m.push_back(-std::log(u) / (b * std::log(10.0)));
  }
  return m;
}

TEST(BValues, EachPartReadsItsOwnEventsWithTheWholeCatalogueCompleteness) {
  // Three groups of 400 events with b = 1.5 low in the loading, 1.0 near the peak, 0.6 after it.
  std::vector<CatalogueEntry> entries;
  for (double m : gutenberg_richter(1.5, 400, 1)) entries.push_back({m, 0.3, true});
  for (double m : gutenberg_richter(1.0, 400, 2)) entries.push_back({m, 0.9, true});
  for (double m : gutenberg_richter(0.6, 400, 3)) entries.push_back({m, 0.7, false});
  const BValues b = b_values(entries);
  ASSERT_EQ(b.stages.size(), 4u);
  EXPECT_NEAR(b.completeness, 0.2, 1e-12) << "the modal bin is the first: [0, 0.1) + 0.2";
  for (const BStage& s : b.stages) EXPECT_EQ(s.b.completeness, b.completeness) << s.name;
  EXPECT_TRUE(b.stages[0].pre_peak);
  EXPECT_NEAR(b.stages[0].b.b, 1.5, 4 * b.stages[0].b.sigma);
  EXPECT_FALSE(b.stages[1].b.sufficient) << "no event in [0.5, 0.8) before the peak";
  EXPECT_EQ(b.stages[1].b.events, 0);
  EXPECT_NEAR(b.stages[2].b.b, 1.0, 4 * b.stages[2].b.sigma);
  EXPECT_FALSE(b.stages[3].pre_peak);
  EXPECT_NEAR(b.stages[3].b.b, 0.6, 4 * b.stages[3].b.sigma) << "after the peak, whatever its stress ratio";
  EXPECT_EQ(b.pre_peak.events, b.stages[0].b.events + b.stages[2].b.events);
  EXPECT_EQ(b.whole.events, b.pre_peak.events + b.stages[3].b.events);
}

TEST(BValues, AStressRatioAtOrAboveOneBeforeThePeakIsTheLastStage) {
  // σ_a at the peak's own step equals σ_c: ratio 1 belongs to [0.8, 1]; a negative ratio (the platen's
  // first wave) to the first stage.
  // Mc = 0.2 from the three events in [0, 0.1) (after the peak, below Mc themselves).
  const std::vector<CatalogueEntry> e = {{1.0, 1.0, true}, {1.0, -0.01, true}, {0.0, 0.6, false}, {0.0, 0.6, false},
                                         {0.05, 0.6, false}};
  const BValues b = b_values(e, 1);
  EXPECT_EQ(b.stages[2].b.events, 1);
  EXPECT_EQ(b.stages[0].b.events, 1);
}

TEST(BValues, EntriesWithoutAMagnitudeAreLeftOut) {
  std::vector<CatalogueEntry> entries;
  for (double m : gutenberg_richter(1.0, 300, 4)) entries.push_back({m, 0.9, true});
  const BValues with = b_values(entries);
  entries.push_back({std::nan(""), 0.9, true});
  const BValues without = b_values(entries);
  EXPECT_EQ(with.whole.events, without.whole.events);
  EXPECT_EQ(with.whole.b, without.whole.b);
}

TEST(AeCatalogue, EveryFailureIsInOneEventAndTheEnergyIsKept) {
  RunParams p = small_specimen(11, 2.5);
  p.numerics.steps = 600;
  const RunResult r = run_specimen(p, 1);
  ASSERT_GT(r.events.size(), 30u) << "the test needs failures";
  const AeCatalogue& c = r.catalogue;
  ASSERT_EQ(c.entries.size(), c.clusters.size());
  long failures = 0;
  double energy = 0;
  for (const AeCluster& k : c.clusters) {
    failures += k.failures;
    energy += k.energy;
    EXPECT_EQ(k.step, r.events[static_cast<std::size_t>(k.first)].step) << "an event starts with its first failure";
  }
  EXPECT_EQ(failures, static_cast<long>(r.events.size()));
  EXPECT_NEAR(energy, r.summary.ae_energy, 1e-12 * energy);
  EXPECT_EQ(r.summary.ae_clusters, static_cast<int>(c.clusters.size()));
  EXPECT_LT(c.clusters.size(), r.events.size()) << "failures close in space and time join";
  for (std::size_t i = 0; i < c.entries.size(); ++i) {
    EXPECT_EQ(c.entries[i].pre_peak, c.clusters[i].step <= r.summary.peak_step);
    EXPECT_LE(c.entries[i].stress_ratio, 1.0 + 1e-12) << "σ_a never exceeds its peak";
  }
}

TEST(AeCatalogue, AZeroRadiusGivesThePapersCount) {
  RunParams p = small_specimen(11, 2.5);
  p.numerics.steps = 600;
  p.ae.cluster_radius = 0;
  const RunResult r = run_specimen(p, 1);
  EXPECT_EQ(r.catalogue.clusters.size(), r.events.size()) << "one event per failed particle, as the paper counts";
}

}  // namespace
}  // namespace rocksph
