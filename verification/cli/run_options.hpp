#pragma once
// The options of `rocksph run` that other commands share (`rocksph ensemble` takes the same --config
// and --steps): a --config file is applied first, then the options on top of it, and a field that an
// option set is reported under the option's name when it is out of range ("--steps: ...").
//
// The CLI11 declarations are templates so that this library does not need CLI11; they are
// instantiated in verification/cli/*.cpp.
#include <cstdint>
#include <optional>
#include <string>

#include "solver/params.hpp"
#include "verification/checks/paper.hpp"

namespace rocksph {

struct RunOptions {
  std::optional<int> scheme;        // --scheme 1..4
  std::optional<double> m;          // --m VALUE
  std::optional<int> steps;         // --steps N
  std::optional<int> threads;       // --threads N
  std::optional<std::string> seed;  // --seed S, parsed by hand: CLI11 wraps "-3" into 2^64 - 3
  std::string config;               // --config FILE.json
  std::optional<std::string> max_memory;  // --max-memory BYTES[K|M|G|T] (default: physical memory)
};

// --config FILE: a JSON parameters file over the defaults (config_params reads it).
template <class App>
auto* add_config_file_option(App& sub, std::string& file, const std::string& help) {
  return sub.add_option("--config", file, help);
}

// --config and --steps (every command that makes runs).
template <class App>
void add_config_options(App& sub, RunOptions& o) {
  add_config_file_option(sub, o.config, "JSON parameters file (applied first; options override it)");
  sub.add_option("--steps", o.steps, "Number of time steps (default " + std::to_string(Numerics{}.steps) + ")");
  sub.add_option("--max-memory", o.max_memory,
                 "Refuse a specimen whose memory estimate exceeds this, e.g. 2G (default: the physical memory)")
      ->type_name("BYTES");
}

// "123", "64K", "2M", "1.5G", "1T" (powers of 1024); InputError(option, ...) otherwise.
std::uint64_t parse_byte_size(const std::string& text, const std::string& option);

// --scheme, --m and --seed (one run).
template <class App>
void add_shape_seed_options(App& sub, RunOptions& o) {
  sub.add_option("--scheme", o.scheme, "The paper's scheme: 1..4 (m = " + paper_shape_list() + ")");
  sub.add_option("--m", o.m, "Weibull shape m (instead of --scheme)");
  sub.add_option("--seed", o.seed, "Seed of the cohesion field, 0..2^64-1 (default 2020)")->type_name("UINT");
}

// --threads N: OpenMP threads (resolve_threads reads RunOptions::threads).
template <class App, class T>
auto* add_threads_option(App& sub, T& threads, const std::string& help) {
  return sub.add_option("--threads", threads, help);
}

// An unsigned 64-bit integer written in decimal digits only; InputError(option, ...) otherwise.
std::uint64_t parse_seed(const std::string& text, const std::string& option);

// The --config file (if any) with --steps and --seed applied; not validated yet. Applies
// --max-memory first (set_memory_limit), so that validate() uses it.
// config_sets_shape (optional out): the file sets heterogeneity.weibull_m or a uniform cohesion.
RunParams config_params(const RunOptions& o, bool* config_sets_shape = nullptr);

// validate(p), with an error on a field that an option set renamed to that option:
// "--steps: must be ... (numerics.steps)".
void validate_options(const RunParams& p, const RunOptions& o);

// The parameters of `rocksph run`: config, then exactly one of --scheme / --m (or a shape in the
// config), --steps, --seed; --threads must be >= 0. Validated.
RunParams run_params(const RunOptions& o);

// --threads: the OpenMP default when not given or 0; InputError("--threads") when negative.
int resolve_threads(const RunOptions& o, int default_threads);

}  // namespace rocksph
