#include "verification/report/reproduce_extras.hpp"

#include <cstdio>
#include <sstream>

#include "solver/fingerprint.hpp"
#include "verification/report/ae_report.hpp"
#include "verification/report/convergence_report.hpp"
#include "verification/report/objectivity_report.hpp"
#include "verification/ensemble/ensemble.hpp"
#include "verification/report/ensemble_report.hpp"
#include "verification/report/gate_report.hpp"
#include "verification/golden/golden.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/documents/json.hpp"

namespace rocksph {

namespace {

ReportSection determinism(const ReportInputs& in, const std::vector<RunResult>& runs) {
  std::ostringstream md;
  md << "Each scheme ran single-threaded here. The goldens were blessed by `rocksph bless`, whose runs use "
        "every core; a fingerprint (FNV-1a of the final positions, velocities, stresses, densities and "
        "states) equal to the golden's therefore shows the result bit-identical across thread counts "
        "(also tested on every build: `Sph.BitIdenticalOnOneAndTwoThreads`, `cli.run_small`).\n\n";
  md << "| scheme | m | threads | fingerprint | golden fingerprint | golden threads | identical |\n";
  md << "|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const auto& r = runs[k];
    std::string golden = "—", golden_threads = "—", same = "no golden";
    for (const auto& g : in.golden) {
      if (g.scheme != static_cast<int>(k + 1)) continue;
      golden = g.golden_fingerprint;
      same = g.fingerprints_match ? "**bitwise identical**" : "differs";
    }
    for (const auto& f : in.input_files) {
      if (f.filename() != "scheme" + std::to_string(k + 1) + ".json") continue;
      const nlohmann::json g = load_json_file(f);
      if (g.contains("provenance") && g["provenance"].contains("threads"))
        golden_threads = std::to_string(g["provenance"]["threads"].get<int>());
    }
    char m[16];
    std::snprintf(m, sizeof m, "%g", r.params.heterogeneity.weibull_m);
    md << "| " << k + 1 << " | " << m << " | " << r.threads << " | `" << fingerprint_hex(r.summary.fingerprint)
       << "` | `" << golden << "` | " << golden_threads << " | " << same << " |\n";
  }
  return {"Determinism", md.str(), {}};
}

ReportSection performance(const std::vector<RunResult>& runs) {
  std::ostringstream md;
  md << "| scheme | particles | steps | threads | wall time (s) | particle-steps/s |\n|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const auto& r = runs[k];
    char line[256];
    std::snprintf(line, sizeof line, "| %zu | %zu | %d | %d | %.1f | %.2f M |\n", k + 1, r.final_state.size(),
                  r.params.numerics.steps, r.threads, r.wall_seconds, r.particle_steps_per_second / 1e6);
    md << line;
  }
  md << "\nTimings are the only part of a run that is not reproducible; they are kept out of the "
        "fingerprints and of the golden comparison.\n";
  return {"Run performance", md.str(), {}};
}

}  // namespace

std::vector<ReportSection> reproduce_extra_sections(const ReportInputs& in, const std::vector<RunResult>& runs,
                                                    const std::filesystem::path& out_dir, int ensemble_seeds,
                                                    int jobs, const RunParams& base,
                                                    const Say& say) {
  std::vector<ReportSection> sections;
  sections.push_back(determinism(in, runs));
  sections.push_back(performance(runs));
  if (ensemble_seeds > 0) {
    // Seeds 1..N of the four schemes, each run single-threaded on `jobs` workers; an interrupted
    // reproduce resumes from the runs already in out_dir/ensemble.
    const auto plan = plan_ensemble(base, parse_scheme_list("1,2,3,4"), seeds_up_to(ensemble_seeds));
    const std::filesystem::path dir = out_dir / "ensemble";
    say("ensemble: " + std::to_string(ensemble_seeds) + " seeds x 4 schemes in " + dir.string() +
        " (a larger one: rocksph ensemble --seeds N --jobs J --out DIR)");
    const nlohmann::json ensemble = run_local_ensemble(plan, dir, jobs, provenance(1, process_command_line()), say);
    ReportSection s = ensemble_report_section(ensemble, dir);
    s.markdown += "\nA larger ensemble: `rocksph ensemble --seeds 32 --jobs 2 --out out/ensemble32` (resumable; "
                  "`mpirun -np K rocksph ensemble ...` across machines with the MPI build).\n";
    sections.push_back(std::move(s));
    sections.push_back(ae_catalogue_section(ensemble, in.results, out_dir / "ae"));
  }
  return sections;
}

std::vector<ReportSection> committed_study_sections(const std::filesystem::path& out_dir, const Say& say) {
  std::vector<ReportSection> sections;
  // The gate's committed calibration.
  const std::filesystem::path calibration = reference_dir().path / "gate_calibration.json";
  if (std::filesystem::exists(calibration)) {
    say("gate: the committed calibration " + calibration.string());
    sections.push_back(read_document(calibration.string(), "reference", [&] {
      return gate_calibration_section(load_json_file(calibration), load_json_file(reference_dir().path / "gate.json"),
                                      out_dir / "gate");
    }));
  }
  // The committed solution-verification study.
  const std::filesystem::path convergence = reference_dir().path / "convergence" / "convergence.json";
  if (std::filesystem::exists(convergence)) {
    say("convergence: the committed study " + convergence.string());
    sections.push_back(read_document(convergence.string(), "reference",
                                     [&] { return convergence_section(load_json_file(convergence), out_dir / "convergence"); }));
  }
  // The committed mesh-objectivity verdicts (scripts/objectivity.sh).
  const std::filesystem::path objectivity = reference_dir().path / "objectivity" / "objectivity.json";
  if (std::filesystem::exists(objectivity)) {
    say("objectivity: the committed study " + objectivity.string());
    sections.push_back(read_document(objectivity.string(), "reference",
                                     [&] { return objectivity_section(load_json_file(objectivity), out_dir / "objectivity"); }));
  }
  return sections;
}

}  // namespace rocksph
