#include "verification/documents/rule_reference.hpp"

#include <stdexcept>

#include "solver/failure_rule.hpp"
#include "solver/parameter_table.hpp"

namespace rocksph {

std::string rule_reference_markdown() {
  std::string out;
  bool first = true;
  for (const FailureRuleInfo& rule : failure_rules()) {
    if (!first) out += "\n";
    out += "### `" + std::string(rule.name) + "`" + (first ? " (the default)" : "") + "\n\n";
    out += "- what it does: " + std::string(rule.meaning) + "\n";
    out += "- its own invariant: " + std::string(rule.invariant) + "\n";
    out += "- source: " + std::string(rule.source) + "\n\n";
    out += "| parameter it reads | default | unit | range | description |\n|---|---|---|---|---|\n";
    for (std::string_view field : rule.reads) {
      const Parameter* e = find_parameter(field);
      if (!e) throw std::logic_error("rule " + std::string(rule.name) + " reads " + std::string(field) + ", which is not in the parameter table");
      out += "| `" + e->field() + "` | " + value_text(*e, e->default_value()) + " | " + std::string(e->unit) + " | " +
             range_text(e->range) + " | " + std::string(e->doc) + " |\n";
    }
    first = false;
  }
  return out;
}

}  // namespace rocksph
