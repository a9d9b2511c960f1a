// rocksph rules: every failure rule material.rule can name, with what it does, what it holds, where it
// comes from and the parameters it reads (docs/failure-rules.md holds the same text).
#include <iostream>
#include <memory>

#include "solver/failure_rule.hpp"

#include "verification/cli/command.hpp"
#include "verification/documents/rule_reference.hpp"

namespace rocksph::cli {
namespace {

const bool registered_rules = register_command(
    "rules", "List every failure rule (material.rule) with its meaning, invariant, source and parameters",
    [](CLI::App& sub) -> std::function<int()> {
      auto names = std::make_shared<bool>(false);
      sub.add_flag("--names", *names, "Only the names, one per line, the default first (for scripts)");
      return [names] {
        if (*names) {
          for (const FailureRuleInfo& r : failure_rules()) std::cout << r.name << '\n';
        } else {
          std::cout << rule_reference_markdown();
        }
        std::cout << std::flush;
        if (!std::cout) throw std::runtime_error("stdout: write failed");
        return 0;
      };
    });

}  // namespace
}  // namespace rocksph::cli
