#pragma once
// The AE catalogue of a run: its failures (the paper's events, one per failed particle) grouped into
// physical AE events with magnitudes (solver/ae_catalogue.hpp), and the Gutenberg-Richter b-value of
// those events (solver/b_value.hpp) for the whole run, before the peak, and by stress stage. What the
// laboratory compares: b falls from about 1.5 to about 0.5 as the peak approaches in hard rock (Lei
// & Satoh 2007), a count of failed particles is a count of the lattice.
#include <string>
#include <vector>

#include "solver/ae_catalogue.hpp"
#include "solver/b_value.hpp"
#include "solver/params.hpp"

namespace rocksph {

struct AeRecord;

// One AE event as the b-value statistics read it; a pooled catalogue (several seeds) is the
// concatenation of the runs' entries.
struct CatalogueEntry {
  double magnitude;     // NaN: no magnitude (no energy), left out
  double stress_ratio;  // σ_a / σ_c at the event's first failure
  bool pre_peak;        // at or before the peak's step
};

// A stress stage of the loading and its b-value.
struct BStage {
  std::string name;   // "pre-peak [0.5, 0.8)", ...
  bool pre_peak;      // stage before the peak (by σ_a/σ_c) or the post-peak stage
  double lower, upper;  // σ_a/σ_c bounds of a pre-peak stage, [lower, upper); the last closed at 1
  BValue b;
};

struct BValues {
  double completeness;  // Mc of the whole catalogue (maximum curvature + 0.2), used for every part
  BValue whole, pre_peak;
  std::vector<BStage> stages;  // pre-peak σ_a/σ_c in (−∞, 0.5), [0.5, 0.8), [0.8, 1]; then post-peak
};
BValues b_values(const std::vector<CatalogueEntry>& entries, int min_events = kMinEventsForB);

struct AeCatalogue {
  ClusterWindow window;
  std::vector<AeCluster> clusters;
  std::vector<CatalogueEntry> entries;  // one per cluster
  BValues b;
};

// From a run's failures (time = step Δt), its clustering window (params.ae) and its peak.
AeCatalogue ae_catalogue(const std::vector<AeRecord>& events, const RunParams& params, int peak_step,
                         double peak_stress);

}  // namespace rocksph
