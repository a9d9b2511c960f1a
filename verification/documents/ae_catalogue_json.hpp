#pragma once
// The energy balance and the AE catalogue of a run in result.json (solver/ae_statistics.hpp,
// EnergySample in solver/run.hpp), and the catalogue read back for pooling over seeds. Energies are
// J per metre of thickness (plane strain, unit thickness), so the key names say J_per_m; the
// magnitudes are M = (2/3) log10(E) − 3.2 with E in J/m, a convention that offsets every M alike and
// leaves the b-value unchanged (SPEC.md §11).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/run.hpp"

namespace rocksph {

// What result.json and the catalogue share: lengths in mm, columns as arrays, one refusal.
inline constexpr double mm_per_m = 1e3;
template <class F>
nlohmann::json json_column(std::size_t n, F f) {
  nlohmann::json a = nlohmann::json::array();
  a.get_ref<nlohmann::json::array_t&>().reserve(n);
  for (std::size_t i = 0; i < n; ++i) a.push_back(f(i));
  return a;
}
// InputError("result", "PATH: what").
[[noreturn]] void refuse_result(const std::filesystem::path& path, const std::string& what);

// "energy": columns step, wall_work_J_per_m, kinetic_J_per_m, elastic_J_per_m, drops_J_per_m,
// drop_lag_J_per_m, viscous_J_per_m, residual_J_per_m (EnergySample, solver/run.hpp).
nlohmann::json energy_to_json(const std::vector<EnergySample>& energy);

// One b-value: {"events", "completeness", "mean_magnitude", "b", "sigma"}, b and sigma null (never a
// number) unless at least kMinEventsForB events lie above completeness ("insufficient events").
nlohmann::json b_value_to_json(const BValue& b);
nlohmann::json b_values_to_json(const BValues& b);

// "ae_catalogue": the window, the magnitude's convention, the clustered events as columns (step,
// time_s, x_mm, y_mm, energy_J_per_m, failures, magnitude, stress_ratio, pre_peak) and the b-values.
nlohmann::json catalogue_to_json(const AeCatalogue& c);

// The clustered events of a result.json's "ae_catalogue" as the b-value statistics read them;
// throws InputError("result", "PATH: ...") naming the field on a missing or malformed catalogue.
std::vector<CatalogueEntry> read_catalogue_entries(const nlohmann::json& result, const std::filesystem::path& path);

}  // namespace rocksph
