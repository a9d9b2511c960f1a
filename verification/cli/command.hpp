#pragma once
// Subcommands register themselves, so that each lives in its own file (cmd_NAME.cpp).
#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>
#include <string>

#include "verification/documents/progress.hpp"
#include "verification/documents/reference_dir.hpp"

namespace rocksph::cli {

// Declares the subcommand's options on `sub` and returns the action run when it is chosen.
// The action returns the exit status; it may throw InputError (exit 2) or std::exception (exit 1).
using Configure = std::function<std::function<int()>(CLI::App& sub)>;

bool register_command(const char* name, const char* description, Configure configure);

// A long command's progress: each line to stderr as "COMMAND: line", flushed.
inline Say progress_to_stderr(const char* command) {
  return [command](const std::string& line) { std::cerr << command << ": " << line << "\n" << std::flush; };
}

// --reference DIR, for every command that reads reference data: the folder to read it from (before
// $ROCKSPH_REFERENCE_DIR, the installed data and the source tree; verification/documents/reference_dir.hpp).
inline void add_reference_option(CLI::App& sub) {
  sub.add_option_function<std::string>(
      "--reference", [](const std::string& dir) { set_reference_option(dir); },
      "Reference folder (tolerances.json, golden/, gate.json, ...); default $ROCKSPH_REFERENCE_DIR, else "
      "<prefix>/share/rocksph/reference beside the binary, else the source tree's reference/");
}

// Options that mean the same in every command that takes them, declared here once; each command
// words the help for its own default and use.

// --jobs N: how many runs go at a time.
template <class T>
CLI::Option* add_jobs_option(CLI::App& sub, T& jobs, const std::string& help) {
  return sub.add_option("--jobs", jobs, help);
}

// --seeds N: the cohesion fields of seeds 1..N.
template <class T>
CLI::Option* add_seeds_option(CLI::App& sub, T& seeds, const std::string& help) {
  return sub.add_option("--seeds", seeds, help);
}

// --out: where the command writes what it made.
inline CLI::Option* add_out_option(CLI::App& sub, std::string& out, const std::string& help) {
  return sub.add_option("--out", out, help);
}

// --no-run: build the answer from the runs already on disk.
inline CLI::Option* add_no_run_flag(CLI::App& sub, bool& no_run, const std::string& help) {
  return sub.add_flag("--no-run", no_run, help);
}

// --quiet: no progress lines.
inline CLI::Option* add_quiet_flag(CLI::App& sub, bool& quiet, const std::string& help) {
  return sub.add_flag("--quiet", quiet, help);
}

// --golden and --margins: the golden ensemble and the reviewed margins that `gate` judges by and
// `gate-calibrate` measures.
inline void add_golden_margins_options(CLI::App& sub, std::string& golden, std::string& margins,
                                       const std::string& margins_help) {
  sub.add_option("--golden", golden, "The golden ensemble (default golden/ensemble.json of the reference folder)");
  sub.add_option("--margins", margins, margins_help);
}

}  // namespace rocksph::cli
