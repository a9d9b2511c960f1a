#include "verification/ensemble/metrics.hpp"

#include <stdexcept>

namespace rocksph {

namespace {

double ratio(double a, double b) { return b > 0 ? a / b : 0.0; }

std::vector<Metric>& table() {
  // result.json's summary keys first (SPEC.md §9-10), then what is derived from a whole result.
  static std::vector<Metric> t = {
      {"peak_stress_MPa", "peak sigma_c (MPa)", " MPa", "%.2f", 1, [](const RunView& r) { return r.summary("peak_stress_MPa"); }},
      {"peak_strain", "strain at the peak eps_c", " ×1e-3", "%.3f", 1e3, [](const RunView& r) { return r.summary("peak_strain"); }},
      {"ae_before_peak", "AE events up to the peak", "", "%.1f", 1, [](const RunView& r) { return r.summary("ae_before_peak"); }},
      {"ae_total", "final AE (events in the whole run)", "", "%.1f", 1, [](const RunView& r) { return r.summary("ae_total"); }},
      {"ae_rate_max", "maximum AE rate (events per AE bin)", "", "%.1f", 1, [](const RunView& r) { return r.summary("ae_rate_max"); }},
      {"ae_rate_max_strain", "strain at the maximum AE rate", " ×1e-3", "%.3f", 1e3,
       [](const RunView& r) { return r.summary("ae_rate_max_strain"); }},
      {"failed_shear", "particles shear-failed at the end", "", "%.1f", 1, [](const RunView& r) { return r.summary("failed_shear"); }},
      {"failed_tensile", "particles tensile-failed at the end", "", "%.1f", 1,
       [](const RunView& r) { return r.summary("failed_tensile"); }},
      {"mode_changes", "tensile-failed particles that later failed in shear", "", "%.1f", 1,
       [](const RunView& r) { return r.summary("mode_changes"); }},
      {"capped_events", "applications of the edge cap", "", "%.1f", 1, [](const RunView& r) { return r.summary("capped_events"); }},
      {"capped_particles", "particles ever capped", "", "%.1f", 1, [](const RunView& r) { return r.summary("capped_particles"); }},
      {"ae_percent", "final AE as a share of the particles (%)", "", "%.1f", 1,
       // 100 x AE / particles in this order: the documents written before the table hold these bits.
       [](const RunView& r) { return r.particles > 0 ? 100.0 * r.summary("ae_total") / r.particles : 0.0; }},
      {"pre_peak_ae_share", "AE before the peak / final AE", "", "%.1f", 1,
       [](const RunView& r) { return ratio(r.summary("ae_before_peak"), r.summary("ae_total")); }},
      {"rate_max_after_peak_strain", "strain of the maximum AE rate minus the peak strain", " ×1e-3", "%.3f", 1e3,
       [](const RunView& r) { return r.summary("ae_rate_max_strain") - r.summary("peak_strain"); }},
      {"band_outside_share", "failed particles outside the main shear band / failed", "", "%.3f", 1,
       [](const RunView& r) { return r.band.outside_share; }},
      {"band_spans", "the main shear band reaches two faces (1) or not (0)", "", "%.1f", 1,
       [](const RunView& r) { return r.band.spans ? 1.0 : 0.0; }},
      // The AE catalogue (issue 21): energy and clustered events, which a count of failed particles is not.
      {"ae_energy_J_per_m", "elastic energy released by the AE events (J per metre of thickness)", " J/m", "%.2f", 1,
       [](const RunView& r) { return r.summary("ae_energy_J_per_m"); }},
      {"ae_clusters", "clustered AE events (failures within ae.cluster_radius and ae.cluster_duration)", "", "%.1f", 1,
       [](const RunView& r) { return r.summary("ae_clusters"); }},
  };
  return t;
}

}  // namespace

double RunView::summary(const char* key) const { return result.at("summary").at(key).get<double>(); }

RunView run_view(const nlohmann::json& result) {
  return {result, static_cast<double>(result.at("cohesion_MPa").size()), main_shear_band(result)};
}

const std::vector<Metric>& metric_table() { return table(); }

const Metric* find_metric(std::string_view name) {
  for (const auto& m : table())
    if (name == m.name) return &m;
  return nullptr;
}

std::size_t metric_index(std::string_view name) {
  const Metric* m = find_metric(name);
  if (!m) throw std::logic_error("metric_index: no metric named " + std::string(name));
  return static_cast<std::size_t>(m - table().data());
}

std::string metric_names() {
  std::string out;
  for (const auto& m : table()) out += (out.empty() ? "" : ", ") + std::string(m.name);
  return out;
}

std::vector<double> metric_values(const nlohmann::json& result) {
  const RunView view = run_view(result);
  std::vector<double> out;
  for (const auto& m : table()) out.push_back(m.value(view));
  return out;
}

ExtraMetricForTesting::ExtraMetricForTesting(const Metric& m) {
  if (find_metric(m.name)) throw std::logic_error("ExtraMetricForTesting: the table has " + std::string(m.name));
  table().push_back(m);
}

ExtraMetricForTesting::~ExtraMetricForTesting() { table().pop_back(); }

}  // namespace rocksph
