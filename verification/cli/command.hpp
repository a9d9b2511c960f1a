#pragma once
// Subcommands register themselves, so that each lives in its own file (cmd_NAME.cpp).
#include <CLI/CLI.hpp>
#include <functional>

namespace rocksph::cli {

// Declares the subcommand's options on `sub` and returns the action run when it is chosen.
// The action returns the exit status; it may throw InputError (exit 2) or std::exception (exit 1).
using Configure = std::function<std::function<int()>(CLI::App& sub)>;

bool register_command(const char* name, const char* description, Configure configure);

}  // namespace rocksph::cli
