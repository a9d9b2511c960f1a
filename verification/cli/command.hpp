#pragma once
// Subcommands register themselves, so that each lives in its own file (cmd_NAME.cpp).
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "verification/documents/reference_dir.hpp"

namespace rocksph::cli {

// Declares the subcommand's options on `sub` and returns the action run when it is chosen.
// The action returns the exit status; it may throw InputError (exit 2) or std::exception (exit 1).
using Configure = std::function<std::function<int()>(CLI::App& sub)>;

bool register_command(const char* name, const char* description, Configure configure);

// --reference DIR, for every command that reads reference data: the folder to read it from (before
// $ROCKSPH_REFERENCE_DIR, the installed data and the source tree; verification/documents/reference_dir.hpp).
inline void add_reference_option(CLI::App& sub) {
  sub.add_option_function<std::string>(
      "--reference", [](const std::string& dir) { set_reference_option(dir); },
      "Reference folder (tolerances.json, golden/, gate.json, ...); default $ROCKSPH_REFERENCE_DIR, else "
      "<prefix>/share/rocksph/reference beside the binary, else the source tree's reference/");
}

}  // namespace rocksph::cli
