#include "verification/documents/ae_catalogue_json.hpp"

#include <cmath>
#include <string>

#include "solver/errors.hpp"

namespace rocksph {

namespace {

// JSON has no NaN: a value that does not exist (an insufficient b, a magnitude without energy) is null.
nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

void refuse_result(const std::filesystem::path& path, const std::string& what) {
  throw InputError("result", path.string() + ": " + what);
}

nlohmann::json energy_to_json(const std::vector<EnergySample>& e) {
  const std::size_t n = e.size();
  return {{"step", json_column(n, [&](std::size_t i) { return e[i].step; })},
          {"wall_work_J_per_m", json_column(n, [&](std::size_t i) { return e[i].wall_work; })},
          {"kinetic_J_per_m", json_column(n, [&](std::size_t i) { return e[i].kinetic; })},
          {"elastic_J_per_m", json_column(n, [&](std::size_t i) { return e[i].elastic; })},
          {"drops_J_per_m", json_column(n, [&](std::size_t i) { return e[i].drops; })},
          {"drop_lag_J_per_m", json_column(n, [&](std::size_t i) { return e[i].drop_lag; })},
          {"viscous_J_per_m", json_column(n, [&](std::size_t i) { return e[i].viscous; })},
          {"residual_J_per_m", json_column(n, [&](std::size_t i) { return e[i].residual(); })}};
}

nlohmann::json b_value_to_json(const BValue& b) {
  return {{"events", b.events},
          {"completeness", number_or_null(b.completeness)},
          {"mean_magnitude", number_or_null(b.mean_magnitude)},
          {"b", b.sufficient ? number_or_null(b.b) : nlohmann::json(nullptr)},
          {"sigma", b.sufficient ? number_or_null(b.sigma) : nlohmann::json(nullptr)},
          {"verdict", b.sufficient ? "estimated" : "insufficient events"}};
}

nlohmann::json b_values_to_json(const BValues& b) {
  nlohmann::json stages = nlohmann::json::array();
  for (const BStage& s : b.stages) {
    nlohmann::json j = b_value_to_json(s.b);
    j["stage"] = s.name;
    stages.push_back(std::move(j));
  }
  return {{"completeness", number_or_null(b.completeness)},
          {"completeness_rule", "maximum curvature (bins of 0.1) + 0.2"},
          {"estimator", "Aki-Utsu maximum likelihood, continuous magnitudes; sigma: Shi & Bolt (1982)"},
          {"min_events", kMinEventsForB},
          {"whole", b_value_to_json(b.whole)},
          {"pre_peak", b_value_to_json(b.pre_peak)},
          {"stages", std::move(stages)}};
}

nlohmann::json catalogue_to_json(const AeCatalogue& c) {
  const auto& k = c.clusters;
  const std::size_t n = k.size();
  return {{"window", {{"radius_mm", c.window.radius * mm_per_m}, {"duration_s", c.window.duration}}},
          {"magnitude", "M = (2/3) log10(E) - 3.2, E in J per metre of thickness (null: no energy)"},
          {"events",
           {{"step", json_column(n, [&](std::size_t i) { return k[i].step; })},
            {"time_s", json_column(n, [&](std::size_t i) { return k[i].time; })},
            {"x_mm", json_column(n, [&](std::size_t i) { return k[i].x * mm_per_m; })},
            {"y_mm", json_column(n, [&](std::size_t i) { return k[i].y * mm_per_m; })},
            {"energy_J_per_m", json_column(n, [&](std::size_t i) { return k[i].energy; })},
            {"failures", json_column(n, [&](std::size_t i) { return k[i].failures; })},
            {"magnitude", json_column(n, [&](std::size_t i) { return number_or_null(k[i].magnitude); })},
            {"stress_ratio", json_column(n, [&](std::size_t i) { return c.entries[i].stress_ratio; })},
            {"pre_peak", json_column(n, [&](std::size_t i) { return c.entries[i].pre_peak; })}}},
          {"b_value", b_values_to_json(c.b)}};
}

std::vector<CatalogueEntry> read_catalogue_entries(const nlohmann::json& result, const std::filesystem::path& path) {
  const auto cat = result.find("ae_catalogue");
  if (cat == result.end() || !cat->is_object()) refuse_result(path, "missing object \"ae_catalogue\"");
  const auto ev = cat->find("events");
  if (ev == cat->end() || !ev->is_object()) refuse_result(path, "missing object \"ae_catalogue.events\"");
  auto array = [&](const char* key) -> const nlohmann::json& {
    const auto it = ev->find(key);
    if (it == ev->end() || !it->is_array()) refuse_result(path, "\"ae_catalogue.events." + std::string(key) + "\" must be an array");
    return *it;
  };
  const auto &m = array("magnitude"), &r = array("stress_ratio"), &p = array("pre_peak");
  if (r.size() != m.size() || p.size() != m.size())
    refuse_result(path, "\"ae_catalogue.events\" columns of different lengths");
  std::vector<CatalogueEntry> out;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const std::string at = "ae_catalogue.events[" + std::to_string(i) + "]";
    if (!(m[i].is_number() || m[i].is_null())) refuse_result(path, "\"" + at + ".magnitude\" must be a number or null");
    if (!r[i].is_number()) refuse_result(path, "\"" + at + ".stress_ratio\" must be a number");
    if (!p[i].is_boolean()) refuse_result(path, "\"" + at + ".pre_peak\" must be true or false");
    out.push_back({m[i].is_null() ? std::nan("") : m[i].get<double>(), r[i].get<double>(), p[i].get<bool>()});
  }
  return out;
}

}  // namespace rocksph
