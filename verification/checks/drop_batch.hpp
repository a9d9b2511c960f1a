#pragma once
// The stress-drop map on one record, and one line of `rocksph drop --batch` turned into its answer:
// the part of the command that reads untrusted text, callable on its own (the fuzz targets and the
// tests call exactly what the command calls).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/parameter_table.hpp"
#include "solver/params.hpp"
#include "solver/stress_drop.hpp"

namespace rocksph {

// The names of an onset average's components: a line's keys, and (with - for _) drop's options.
inline constexpr const char* kDropOnsetKeys[] = {"onset_sx", "onset_sy", "onset_txy"};

// One input record, in the units of the command line (MPa, degrees).
struct DropRecord {
  double sx = 0, sy = 0, txy = 0, c = 0;
  std::string state = "intact";
  // The average a nonlocal onset reads (MPa; FailureRule::drop_nonlocal), for a rule that has one
  // (FailureRuleInfo::onset_length); none: the local map.
  std::optional<Stress2> onset;
  // material.rule and the parameters the rules read (drop_parameters()), at the table's defaults
  // (the paper's strength, SPEC.md §2) unless a record or option sets them.
  RunParams params;
};

// The parameter-table entries drop takes, by their short names (--phi0, "k1"): every field a
// registered rule reads, in table order. Numbers only (a rule reading another kind is a logic_error).
std::vector<const Parameter*> drop_parameters();

// Validates (InputError names the field) and applies the record's rule, with its onset average if
// given (refused for a rule without a nonlocal onset): {"state", "event", "sx", "sy", "txy", "k",
// "r0", "r1", "capped"}.
nlohmann::ordered_json drop_answer(const DropRecord& r);

// One JSON Lines record: an object with keys sx, sy, txy, c (required) and state, rule, the short
// names of drop_parameters() (optional, taken from `defaults`) and onset_sx, onset_sy, onset_txy
// (optional, the three or none). Throws InputError (the key, or an
// empty field for text that is not JSON) or std::invalid_argument (not an object).
DropRecord parse_drop_record(const std::string& line, const DropRecord& defaults);

// {"error": what, "field": field or null, "line": line}.
nlohmann::ordered_json drop_error_line(const std::string& what, std::optional<std::string> field, long line);

// A blank (whitespace-only) line is not a record: it gets no answer.
bool drop_blank_line(const std::string& line);

// The answer to one non-blank input line numbered `line`: the map's output, or an error line (then
// `bad` is set). Bad input never throws.
nlohmann::ordered_json drop_batch_answer(const std::string& text, const DropRecord& defaults, long line, bool& bad);

}  // namespace rocksph
