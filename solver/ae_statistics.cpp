#include "solver/ae_statistics.hpp"

#include <limits>

#include "solver/run.hpp"

namespace rocksph {

BValues b_values(const std::vector<CatalogueEntry>& entries, int min_events) {
  std::vector<double> all, pre;
  for (const CatalogueEntry& e : entries) {
    all.push_back(e.magnitude);
    if (e.pre_peak) pre.push_back(e.magnitude);
  }
  BValues out;
  // One Mc for every part: the stages' b-values then differ by their magnitudes, not by their Mc.
  out.completeness = completeness_magnitude(all);
  out.whole = b_value_above(all, out.completeness, min_events);
  out.pre_peak = b_value_above(pre, out.completeness, min_events);
  const double inf = std::numeric_limits<double>::infinity();
  struct Bounds {
    const char* name;
    bool pre_peak;
    double lower, upper;
  };
  // The first stage is open below: σ_a can be slightly negative while the platen's first wave arrives.
  const Bounds bounds[] = {{"pre-peak σ_a/σ_c < 0.5", true, -inf, 0.5},
                           {"pre-peak σ_a/σ_c in [0.5, 0.8)", true, 0.5, 0.8},
                           {"pre-peak σ_a/σ_c in [0.8, 1]", true, 0.8, inf},
                           {"post-peak", false, -inf, inf}};
  for (const Bounds& s : bounds) {
    std::vector<double> m;
    for (const CatalogueEntry& e : entries)
      if (e.pre_peak == s.pre_peak && e.stress_ratio >= s.lower && e.stress_ratio < s.upper) m.push_back(e.magnitude);
    out.stages.push_back({s.name, s.pre_peak, s.lower, s.upper, b_value_above(m, out.completeness, min_events)});
  }
  return out;
}

AeCatalogue ae_catalogue(const std::vector<AeRecord>& events, const RunParams& params, int peak_step,
                         double peak_stress) {
  AeCatalogue out;
  out.window = {params.ae.cluster_radius, params.ae.cluster_duration};
  std::vector<Failure> failures;
  failures.reserve(events.size());
  for (const AeRecord& e : events) failures.push_back({e.step, e.step * params.numerics.dt, e.x, e.y, e.energy});
  out.clusters = cluster_failures(failures, out.window);
  for (const AeCluster& c : out.clusters) {
    const double ratio = peak_stress > 0 ? events[c.first].stress / peak_stress : 0.0;
    out.entries.push_back({c.magnitude, ratio, c.step <= peak_step});
  }
  out.b = b_values(out.entries);
  return out;
}

}  // namespace rocksph
