// rocksph gate-calibrate [--pool DIR] [--archive DIR] [--gates-per-family G] [--realisations R] [--null-seeds N]
//                        [--change-seeds N] [--scan-seeds N] [--seeds-per-look B] [--jobs J] [--no-run] [--out FILE]
//                        [--golden F] [--margins F]
// Measures the statistical gate's error rates (verification/gate/calibration_run.hpp): runs the pool
// (independent null gates of four harmless families, a bifurcation scan, the dose ladder's
// realisations; each an ensemble folder under DIR, resumable), judges each realisation as the gate
// does and writes the calibration document (default DIR/gate_calibration.json;
// scripts/calibrate_gate.sh copies it to reference/).
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "verification/cli/command.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/documents/reference_dir.hpp"
#include "verification/ensemble/ensemble_document.hpp"
#include "verification/gate/calibration_run.hpp"

namespace rocksph::cli {
namespace {

namespace fs = std::filesystem;

struct CalibrateOpts {
  CalibrationRequest request;
  std::string golden, margins, pool = "out/calibration", out, archive;
  std::optional<long> old_batch;  // --batch, renamed: gate's and drop's --batch meant other things
};

const Say say_gate_calibrate = progress_to_stderr("gate-calibrate");

int calibrate_command(const CalibrateOpts& o) {
  if (o.old_batch) throw InputError("--batch", "renamed: give --seeds-per-look (the sequential gate's seeds per look)");
  CalibrationRequest r = o.request;
  r.golden_file = o.golden.empty() ? reference_dir().path / "golden" / "ensemble.json" : fs::path(o.golden);
  r.reviewed_margins_file = reference_dir().path / "gate.json";
  r.margins_file = o.margins.empty() ? r.reviewed_margins_file : fs::path(o.margins);
  r.pool = o.pool;
  r.archive = o.archive;
  const fs::path out = o.out.empty() ? fs::path(o.pool) / "gate_calibration.json" : fs::path(o.out);
  if (!o.out.empty()) check_can_write_file(out, "--out");  // before the runs and trials, not after
  const nlohmann::ordered_json doc = run_calibration(r, say_gate_calibrate);
  write_file_atomic(out, ensemble_json_text(doc));
  say_gate_calibrate("wrote " + out.string());
  return 0;
}

const bool registered_gate_calibrate = register_command(
    "gate-calibrate", "Measure the gate's false-alarm rate and power over independent realisations (long)",
    [](CLI::App& sub) {
      auto opts = std::make_shared<CalibrateOpts>();
      CalibrateOpts* o = opts.get();
      CalibrationRequest* r = &opts->request;
      add_reference_option(sub);
      sub.add_option("--pool", o->pool, "Where the pool's ensembles go, resumable (default out/calibration)");
      sub.add_option("--archive", o->archive, "The parts' summaries, read before the pool and written as each part "
                     "completes: a committed archive carries a pool across machines (scripts/calibrate_gate.sh: "
                     "reference/gate_pool)");
      sub.add_option("--gates-per-family", r->gates_per_family, "Independent null gates per harmless family (default 8: "
                     "32 gates)");
      sub.add_option("--realisations", r->realisations, "Independent realisations per real change (default 2)");
      sub.add_option("--perturbation-seed", r->perturbation_seed, "Seed of the perturbations' draws");
      sub.add_option("--null-seeds", r->null_seeds, "Seeds 1..N of every null gate: the gate calibrated (default 16)");
      sub.add_option("--change-seeds", r->change_seeds, "Seeds 1..N of every change's realisation (default 16)");
      sub.add_option("--scan-seeds", r->scan_seeds, "Seeds 1..N of the bifurcation scan (default 4)");
      sub.add_option("--seeds-per-look", r->seeds_per_look, "Seeds per look of the sequential gate calibrated (default 8)");
      sub.add_option("--batch", o->old_batch, "")->group("");  // the old name, refused with a pointer
      add_jobs_option(sub, r->jobs, "Runs at a time (default 2)");
      add_no_run_flag(sub, r->no_run, "Use the complete runs of the pool as it is, run nothing");
      add_out_option(sub, o->out, "The calibration document (default POOL/gate_calibration.json)");
      add_golden_margins_options(sub, o->golden, o->margins, "The margins (default gate.json of the reference folder)");
      sub.add_option("--base", r->base_file, "Reference parameters over the defaults, as the golden was blessed");
      return std::function<int()>([opts] { return calibrate_command(*opts); });
    });

}  // namespace
}  // namespace rocksph::cli
