// rocksph run: one specimen, from the paper's parameters, a scheme or shape, and an optional config.
//   rocksph run --scheme 1..4 | --m VALUE  [--config FILE.json] [--steps N] [--threads N] [--seed S]
//               [--out DIR] [--vtk-every N] [--quiet]
// Writes DIR/result.json, DIR/curve.csv, DIR/ae.csv (and DIR/vtk/step_NNNNNN.vtk) only when the run
// has finished, as one set swapped in whole (verification/documents/output_set.hpp); a run that fails leaves
// nothing behind, and a second run into the same DIR meanwhile is refused.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "solver/params.hpp"
#include "solver/run.hpp"
#include "verification/cli/command.hpp"
#include "verification/documents/config.hpp"
#include "verification/documents/format.hpp"
#include "verification/documents/output_set.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/cli/run_options.hpp"

namespace rocksph::cli {
namespace {

namespace fs = std::filesystem;

struct RunOpts {
  RunOptions run;  // --scheme, --m, --steps, --threads, --seed, --config (shared with `ensemble`)
  std::string out;
  int vtk_every = 0;
  bool quiet = false;
};

int run_command(const RunOpts& o) {
  // --- 2. Build the parameters and validate them (verification/cli/run_options.cpp). -----------------
  if (o.vtk_every < 0) throw InputError("--vtk-every", "must be >= 0 (0: no snapshots)");
  const RunParams params = run_params(o.run);
  const int threads = resolve_threads(o.run, omp_get_max_threads());

  fs::path out = o.out;
  if (out.empty()) {
    out = o.run.scheme ? fs::path("out") / ("run-scheme" + std::to_string(*o.run.scheme))
                   : fs::path("out") / ("run-m" + short_number(params.heterogeneity.weibull_m));
  }

  // --- 3. Run, with a progress line at most once a second. ---------------------------------------
  const long nparticles = std::lround(params.geometry.width / params.geometry.dx) *
                          std::lround(params.geometry.height / params.geometry.dx);
  RunObserver observer;
  using clock = std::chrono::steady_clock;
  auto last_print = clock::now();
  if (!o.quiet) {
    observer.progress_every = 50;
    observer.progress = [&, first = true](const Progress& pr) mutable {
      auto now = clock::now();
      if (!first && now - last_print < std::chrono::seconds(1)) return;
      first = false;
      last_print = now;
      const double rate = pr.elapsed_seconds > 0 ? pr.step * static_cast<double>(nparticles) / pr.elapsed_seconds : 0;
      char line[256];
      std::snprintf(line, sizeof line,
                    "step %d/%d  eps_a %.4e  sigma_a %.3f MPa  AE %d  %.3g M particle-steps/s\n", pr.step, pr.steps,
                    pr.strain, pr.stress * 1e-6, pr.ae, rate * 1e-6);
      std::cerr << line << std::flush;
    };
  }
  // The output folder is locked and its staging folder made before the run starts, not after it:
  // a second writer, or an unwritable --out, fails now.
  std::vector<std::string> members = result_files();
  if (o.vtk_every > 0) members.push_back("vtk");
  OutputSet set(out, members, "--out");
  if (o.vtk_every > 0) {
    fs::create_directories(set.staging() / "vtk");
    observer.snapshot_every = o.vtk_every;
    observer.snapshot = [&](int step, const Particles& p) {
      char name[32];
      std::snprintf(name, sizeof name, "vtk/step_%06d.vtk", step);
      set.write(name, vtk_snapshot(p, step));
    };
  }
  RunResult result = run_specimen(params, threads, observer);

  // --- 4. Write the outputs: staged, then swapped in as one set. --------------------------------
  stage_result(set, result, provenance(result.threads, process_command_line()));
  set.commit();
  if (!o.quiet) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "done: %d steps of %ld particles in %.2f s, %.3g M particle-steps/s on %d threads; "
                  "peak %.3f MPa at eps_a %.4e, AE %d; wrote %s\n",
                  result.params.numerics.steps, nparticles, result.wall_seconds,
                  result.particle_steps_per_second * 1e-6, result.threads, result.summary.peak_stress * 1e-6,
                  result.summary.peak_strain, result.summary.ae_total, (out / "result.json").c_str());
    std::cerr << line << std::flush;
  }
  return 0;
}

// --- 1. Parse the options. -------------------------------------------------------------------------
const bool registered_run = register_command(
    "run", "Run one specimen (scheme 1-4 or Weibull shape m) and write result.json, curve.csv, ae.csv",
    [](CLI::App& sub) {
      auto o = std::make_shared<RunOpts>();
      add_shape_seed_options(sub, o->run);
      add_config_options(sub, o->run);
      add_threads_option(sub, o->run.threads, "OpenMP threads (default: all cores)");
      add_out_option(sub, o->out, "Output folder (default out/run-scheme<N> or out/run-m<M>)");
      sub.add_option("--vtk-every", o->vtk_every, "Write DIR/vtk/step_NNNNNN.vtk every N steps (0: never)");
      add_quiet_flag(sub, o->quiet, "No progress lines (errors are still reported)");
      return std::function<int()>([o] { return run_command(*o); });
    });

}  // namespace
}  // namespace rocksph::cli
