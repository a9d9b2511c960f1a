#include "verification/documents/parameter_reference.hpp"

#include "solver/parameter_table.hpp"

namespace rocksph {

namespace {

std::string kind_text(const Parameter& e) {
  switch (e.kind()) {
    case ParamKind::number: return "number";
    case ParamKind::integer: return "integer";
    case ParamKind::boolean: return "boolean";
    case ParamKind::seed: return "unsigned 64-bit integer";
    case ParamKind::choice: {
      std::string s;
      for (std::size_t i = 0; i < e.names.size(); ++i) s += (i ? " \\| " : "") + std::string(e.names[i]);
      return s;
    }
  }
  return "";
}

std::string range_column(const Parameter& e) {
  std::string s = range_text(e.range);
  if (!e.range_note.empty()) s += " (" + std::string(e.range_note) + ")";
  return s;
}

}  // namespace

std::string parameter_reference_markdown() {
  std::string out = "| parameter | kind | default | unit | range | description |\n|---|---|---|---|---|---|\n";
  for (const Parameter& e : parameter_table()) {
    const std::string written = e.written == Written::unless_default ? " (written only when not the default)" : "";
    out += "| `" + e.field() + "` | " + kind_text(e) + " | " + value_text(e, e.default_value()) + " | " +
           std::string(e.unit) + " | " + range_column(e) + " | " + std::string(e.doc) + written + " |\n";
  }
  return out;
}

}  // namespace rocksph
