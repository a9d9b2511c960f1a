// rocksph params: every run parameter (the --config file's keys) as the README's Markdown table.
#include <iostream>

#include "verification/cli/command.hpp"
#include "verification/documents/parameter_reference.hpp"

namespace rocksph::cli {
namespace {

const bool registered_params = register_command(
    "params", "List every run parameter (config key, kind, default, unit, range) as a Markdown table",
    [](CLI::App&) -> std::function<int()> {
      return [] {
        std::cout << parameter_reference_markdown() << std::flush;
        if (!std::cout) throw std::runtime_error("stdout: write failed");
        return 0;
      };
    });

}  // namespace
}  // namespace rocksph::cli
