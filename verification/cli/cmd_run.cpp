// rocksph run: one specimen, from the paper's parameters, a scheme or shape, and an optional config.
//   rocksph run --scheme 1..4 | --m VALUE  [--config FILE.json] [--steps N] [--threads N] [--seed S]
//               [--out DIR] [--vtk-every N] [--quiet]
// Writes DIR/result.json, DIR/curve.csv, DIR/ae.csv (and DIR/vtk/step_NNNNNN.vtk) only when the run
// has finished; a run that fails leaves nothing behind.
#include <omp.h>

#include <cctype>
#include <charconv>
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
#include <unistd.h>

#include "solver/params.hpp"
#include "solver/run.hpp"
#include "verification/atomic_file.hpp"
#include "verification/cli/command.hpp"
#include "verification/config.hpp"
#include "verification/provenance.hpp"
#include "verification/result_io.hpp"

namespace rocksph::cli {
namespace {

namespace fs = std::filesystem;

struct RunOpts {
  std::optional<int> scheme;
  std::optional<double> m;
  std::optional<int> steps;
  std::optional<int> threads;
  std::optional<std::string> seed;  // parsed by hand: CLI11 wraps "-3" into 2^64 - 3
  std::string out;
  std::string config;
  int vtk_every = 0;
  bool quiet = false;
};

std::string short_number(double v) {
  std::ostringstream os;
  os.precision(15);
  os << v;
  return os.str();
}

// A validate() error on a field the command line set is reported under the option's name.
[[noreturn]] void rethrow_as_option(const InputError& e, const RunOpts& o) {
  struct Map {
    const char* field;
    const char* option;
    bool set;
  };
  const Map maps[] = {{"numerics.steps", "--steps", o.steps.has_value()},
                      {"heterogeneity.weibull_m", "--m", o.m.has_value()},
                      {"heterogeneity.seed", "--seed", o.seed.has_value()}};
  for (const auto& m : maps) {
    if (m.set && e.field == m.field) {
      std::string msg = e.what();
      const std::string prefix = e.field + ": ";
      if (msg.rfind(prefix, 0) == 0) msg = msg.substr(prefix.size());
      throw InputError(m.option, msg + " (" + m.field + ")");
    }
  }
  throw e;
}

// Removes the staging folder (and the output folder, if this run made it and left it empty) unless
// the run got as far as committing its outputs.
struct Staging {
  fs::path out, vtk_tmp;
  bool created_out = false, committed = false;
  ~Staging() {
    if (committed) return;
    std::error_code ec;
    if (!vtk_tmp.empty()) fs::remove_all(vtk_tmp, ec);
    if (created_out && fs::is_empty(out, ec)) fs::remove(out, ec);
  }
};

int run_command(const RunOpts& o) {
  // --- 2. Build the parameters and validate them. -------------------------------------------------
  RunParams params;
  bool config_sets_shape = false;
  if (!o.config.empty()) {
    nlohmann::json cfg = read_json_file(o.config, "config");
    params = params_from_json(cfg);
    if (cfg.is_object()) {
      auto h = cfg.find("heterogeneity");
      config_sets_shape = h != cfg.end() && h->is_object() &&
                          (h->contains("weibull_m") || h->value("uniform_cohesion", 0.0) > 0.0);
    }
  }
  if (o.scheme && o.m) throw InputError("scheme", "give either --scheme or --m, not both");
  if (!o.scheme && !o.m && !config_sets_shape)
    throw InputError("scheme", "give --scheme 1..4 or --m VALUE (or heterogeneity.weibull_m in --config)");
  if (o.scheme) params.heterogeneity.weibull_m = scheme_shape(*o.scheme);
  if (o.m) params.heterogeneity.weibull_m = *o.m;
  if (o.steps) {
    if (*o.steps < 0) throw InputError("--steps", "must be >= 0, not " + std::to_string(*o.steps));
    params.numerics.steps = *o.steps;
  }
  if (o.seed) {
    std::uint64_t v = 0;
    const char* b = o.seed->data();
    const char* e = b + o.seed->size();
    auto [ptr, ec] = std::from_chars(b, e, v);
    if (o.seed->empty() || !std::isdigit(static_cast<unsigned char>(*b)) || ec != std::errc{} || ptr != e)
      throw InputError("--seed", "must be an integer in [0, 2^64), not \"" + *o.seed + "\"");
    params.heterogeneity.seed = v;
  }
  if (o.threads && *o.threads < 0) throw InputError("--threads", "must be >= 1 (0: all cores)");
  if (o.vtk_every < 0) throw InputError("--vtk-every", "must be >= 0 (0: no snapshots)");
  try {
    validate(params);
  } catch (const InputError& e) {
    rethrow_as_option(e, o);
  }
  const int threads = o.threads && *o.threads > 0 ? *o.threads : omp_get_max_threads();

  fs::path out = o.out;
  if (out.empty()) {
    out = o.scheme ? fs::path("out") / ("run-scheme" + std::to_string(*o.scheme))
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
  Staging staging;
  staging.out = out;
  if (o.vtk_every > 0) {
    std::error_code ec;
    staging.created_out = !fs::exists(out, ec);
    staging.vtk_tmp = out / (".vtk.tmp." + std::to_string(::getpid()));
    observer.snapshot_every = o.vtk_every;
    observer.snapshot = [&](int step, const Particles& p) {
      char name[32];
      std::snprintf(name, sizeof name, "step_%06d.vtk", step);
      write_file_atomic(staging.vtk_tmp / name, vtk_snapshot(p, step));
    };
  }
  RunResult result = run_specimen(params, threads, observer);

  // --- 4. Write the outputs, each atomically; result.json last. ---------------------------------
  const nlohmann::json prov = provenance(result.threads, process_command_line());
  if (!staging.vtk_tmp.empty()) {
    std::error_code ec;
    fs::remove_all(out / "vtk", ec);
    if (fs::exists(staging.vtk_tmp)) fs::rename(staging.vtk_tmp, out / "vtk");
    else fs::create_directories(out / "vtk");
  }
  write_result(out, result, prov);
  staging.committed = true;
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
const bool registered = register_command(
    "run", "Run one specimen (scheme 1-4 or Weibull shape m) and write result.json, curve.csv, ae.csv",
    [](CLI::App& sub) {
      auto o = std::make_shared<RunOpts>();
      sub.add_option("--scheme", o->scheme, "The paper's scheme: 1..4 (m = 2.5, 3, 4, 5)");
      sub.add_option("--m", o->m, "Weibull shape m (instead of --scheme)");
      sub.add_option("--steps", o->steps, "Number of time steps (default 9000)");
      sub.add_option("--threads", o->threads, "OpenMP threads (default: all cores)");
      sub.add_option("--seed", o->seed, "Seed of the cohesion field, 0..2^64-1 (default 2020)")->type_name("UINT");
      sub.add_option("--out", o->out, "Output folder (default out/run-scheme<N> or out/run-m<M>)");
      sub.add_option("--config", o->config, "JSON parameters file (applied first; options override it)");
      sub.add_option("--vtk-every", o->vtk_every, "Write DIR/vtk/step_NNNNNN.vtk every N steps (0: never)");
      sub.add_flag("--quiet", o->quiet, "No progress lines (errors are still reported)");
      return std::function<int()>([o] { return run_command(*o); });
    });

}  // namespace
}  // namespace rocksph::cli
