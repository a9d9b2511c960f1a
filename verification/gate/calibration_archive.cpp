#include "verification/gate/calibration_archive.hpp"

#include "solver/parameter_table.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/documents/config.hpp"
#include "verification/documents/json.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/ensemble/ensemble_document.hpp"

namespace rocksph {

namespace fs = std::filesystem;

fs::path archived_part_file(const fs::path& archive, const std::string& part) { return archive / (part + ".json"); }

namespace {

// Why the archived part is not this plan's, or "".
std::string plan_mismatch(const GoldenEnsemble& g, const EnsemblePlan& plan) {
  const std::vector<ParamChange> d = params_diff(plan.base, g.base);
  if (!d.empty())
    return "its parameters are not the plan's (planned -> archived: " + d[0].text() + ")";
  std::vector<int> schemes;
  for (const auto& s : plan.schemes) schemes.push_back(s.scheme);
  if (g.schemes != schemes) return "its schemes are not the plan's";
  if (g.seeds != plan.seeds) return "its seeds are not the plan's";
  const auto& metrics = metric_table();
  for (std::size_t k = 0; k < metrics.size(); ++k)
    if (!golden_has_metric(g, k))
      return std::string("it lacks the metric ") + metrics[k].name + " (archived before the metric was added)";
  return "";
}

}  // namespace

std::optional<ArchivedPart> read_archived_part(const fs::path& archive, const std::string& part,
                                               const EnsemblePlan& plan) {
  const fs::path file = archived_part_file(archive, part);
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  GoldenEnsemble g;
  nlohmann::json doc;
  try {
    doc = read_json_file(file, "--archive");
    g = golden_ensemble_from_json(doc);
  } catch (const InputError& e) {
    throw InputError("--archive", file.string() + ": " + e.field + ": " + e.reason);
  }
  const std::string why = plan_mismatch(g, plan);
  if (!why.empty())
    throw InputError("--archive", file.string() + ": " + why + "; remove it to run the part again");
  ArchivedPart a;
  a.members = std::move(g.members);
  a.provenance = std::move(g.provenance);
  const nlohmann::json& wall = doc.value("run_wall_seconds", nlohmann::json::object());
  a.wall_seconds = wall.value("sum", 0.0);
  a.timed_runs = wall.value("runs", std::size_t{0});
  return a;
}

void archive_part(const fs::path& archive, const std::string& part, const EnsemblePlan& plan, const ArchivedPart& runs) {
  GoldenEnsemble g;
  g.base = plan.base;
  for (const auto& s : plan.schemes) g.schemes.push_back(s.scheme);
  g.seeds = plan.seeds;
  g.members = runs.members;
  g.reason = "part " + part + " of the gate calibration's pool (rocksph gate-calibrate --archive)";
  g.blessed_utc = utc_now();
  g.provenance = runs.provenance;
  nlohmann::ordered_json doc = golden_ensemble_json(g);
  doc["run_wall_seconds"] = {{"sum", runs.wall_seconds}, {"runs", runs.timed_runs}};
  std::error_code ec;
  fs::create_directories(archive, ec);
  write_file_atomic(archived_part_file(archive, part), ensemble_json_text(doc));
}

}  // namespace rocksph
