// rocksph drop: apply the stress-drop map (SPEC.md §5) to one stress, or to a stream of them.
//
// Units: stresses and c in MPa, tension-positive; angles in degrees (the map is homogeneous in stress
// and cohesion, so MPa in gives MPa out). Output: one JSON object
//   {"state", "event" (null | "tensile" | "shear" | "mode_change"), "sx", "sy", "txy", "k", "r0", "r1",
//    "capped"}
// whose numbers round-trip to the same doubles.
//
// --rule NAME picks the failure rule (rocksph rules; default the paper's). The rules' parameters
// (--phi0, --phi1, --k1, --k2) are the parameter table's entries the rules read, by their short names.
//
// --onset-sx, --onset-sy, --onset-txy give the average a nonlocal onset reads (FailureRule::
// drop_nonlocal; the three or none, and only for a rule with one: nonlocal_onset); without them
// the map is local (for nonlocal_onset: the average is the stress itself).
//
// --batch reads JSON Lines from stdin, one object per line with keys sx, sy, txy, c (required) and
// state, rule, phi0, phi1, k1, k2, onset_sx, onset_sy, onset_txy (optional; the command-line values
// are their defaults, except the onset's, which belong to each stress). It writes one
// output line per input line, in order, flushed as it goes (nothing accumulates). A bad line gets
// {"error": "FIELD: why", "field": FIELD or null, "line": N}; the other lines are still answered and
// the exit status is 1. Line numbers count every physical line of stdin. Blank (whitespace-only)
// lines are skipped without output: they are not records. Unknown keys are errors, so that a typo
// (e.g. "phi_0") cannot silently fall back to a default. Hostile lines are answered like any bad line
// and the stream goes on: invalid UTF-8, numbers beyond the doubles (1e400), a NUL byte, nesting
// deeper than 64 levels, a duplicated key, or a line longer than 1 MiB (not echoed). Bad defaults on
// the command line (--phi0 95) are refused once, before any line is read (exit 2); a read error on
// stdin is exit 2 and a failed write to stdout exit 1.
#include <cerrno>
#include <cmath>
#include <cstring>
#include <string_view>
#include <unistd.h>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "solver/failure_rule.hpp"
#include "solver/parameter_table.hpp"
#include "solver/params.hpp"
#include "verification/cli/command.hpp"
#include "verification/documents/config.hpp"
#include "verification/documents/format.hpp"
#include "verification/checks/drop_batch.hpp"

namespace {

using rocksph::InputError;
using ordered_json = nlohmann::ordered_json;
using Record = rocksph::DropRecord;
using rocksph::drop_answer;

struct DropOpts {
  Record defaults;  // sx, sy, txy, c are set from the options in single mode only
  std::string rule = std::string(rocksph::failure_rules().front().name);
  CLI::Option* stress_opts[4] = {};
  rocksph::Stress2 onset;
  CLI::Option* onset_opts[3] = {};
  bool batch = false;
};

constexpr std::size_t kMaxLine = std::size_t{1} << 20;  // 1 MiB

// Lines of stdin through read(2): a read error is an error, not the end of input, and a line longer
// than kMaxLine is skipped to its end without being kept.
class LineReader {
 public:
  // false at the end of input. too_long: the line exceeded kMaxLine (`line` holds its start).
  bool next(std::string& line, bool& too_long) {
    line.clear();
    too_long = false;
    bool any = false;
    for (;;) {
      if (pos_ == len_) {
        if (eof_) return any;
        fill();
        continue;
      }
      any = true;
      const char* start = buf_ + pos_;
      const char* nl = static_cast<const char*>(std::memchr(start, '\n', len_ - pos_));
      const std::size_t n = nl ? static_cast<std::size_t>(nl - start) : len_ - pos_;
      if (line.size() + n > kMaxLine) {
        too_long = true;
        line.append(start, std::min(n, kMaxLine - std::min(kMaxLine, line.size())));
      } else if (!too_long) {
        line.append(start, n);
      }
      pos_ += n + (nl ? 1 : 0);
      if (nl) return true;
    }
  }

 private:
  void fill() {
    pos_ = 0;
    for (;;) {
      const ssize_t n = ::read(STDIN_FILENO, buf_, sizeof buf_);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw InputError("stdin", std::string("cannot read: ") + std::strerror(errno));
      len_ = static_cast<std::size_t>(n);
      eof_ = n == 0;
      return;
    }
  }
  char buf_[65536];
  std::size_t pos_ = 0, len_ = 0;
  bool eof_ = false;
};

// One answer line; a failed write ends the run (exit 1): nobody reads the answers any more.
void emit(const ordered_json& out) {
  std::cout << out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n' << std::flush;
  if (!std::cout) throw std::runtime_error("stdout: write failed");
}

// The command-line defaults, checked once before any line (a bad --phi0 is not every line's error).
void check_defaults(const Record& defaults) {
  Record probe = defaults;
  probe.sx = probe.sy = probe.txy = 0;
  probe.c = 1;
  try {
    drop_answer(probe);
  } catch (const InputError& e) {
    throw InputError("--" + e.field, e.reason + " (the default of every --batch line)");
  }
}

int run_batch(const Record& defaults) {
  check_defaults(defaults);
  bool any_bad = false;
  long number = 0;
  std::string line;
  bool too_long = false;
  LineReader reader;
  while (reader.next(line, too_long)) {
    ++number;
    ordered_json out;
    if (too_long) {
      out = rocksph::drop_error_line("line longer than " + std::to_string(kMaxLine) + " bytes (not read)", std::nullopt, number);
      any_bad = true;
      emit(out);
      continue;
    }
    if (rocksph::drop_blank_line(line)) continue;
    out = rocksph::drop_batch_answer(line, defaults, number, any_bad);
    emit(out);  // streaming: a consumer sees each answer at once
  }
  return any_bad ? 1 : 0;
}

// The numbers of the command line are read as --batch reads them: decimal only (no 0x10, inf, nan).
const CLI::Validator decimal_number(
    [](std::string& s) { return rocksph::decimal_number_text(s) ? std::string() : "\"" + s.substr(0, 40) + "\" is not a decimal number"; },
    "NUMBER");

int run_single(const DropOpts& o) {
  static const char* names[] = {"sx", "sy", "txy", "c"};
  for (int i = 0; i < 4; ++i)
    if (o.stress_opts[i]->count() == 0) throw InputError(names[i], "required (or use --batch)");
  int given = 0;
  for (CLI::Option* opt : o.onset_opts) given += opt->count() > 0 ? 1 : 0;
  Record r = o.defaults;
  if (given > 0) {
    for (int i = 0; i < 3; ++i)
      if (o.onset_opts[i]->count() == 0)
        throw InputError(rocksph::kDropOnsetKeys[i], "required with the other --onset options (the average's three components, or none)");
    r.onset = o.onset;
  }
  std::cout << drop_answer(r).dump() << '\n';
  return 0;
}

const bool registered_drop = rocksph::cli::register_command(
    "drop", "Apply the stress-drop map to one stress (MPa, tension-positive) or a JSON Lines stream",
    [](CLI::App& sub) {
      auto o = std::make_shared<DropOpts>();
      Record& d = o->defaults;
      o->stress_opts[0] = sub.add_option("--sx", d.sx, "sigma_x, MPa, tension-positive")->check(decimal_number);
      o->stress_opts[1] = sub.add_option("--sy", d.sy, "sigma_y, MPa, tension-positive")->check(decimal_number);
      o->stress_opts[2] = sub.add_option("--txy", d.txy, "tau_xy, MPa")->check(decimal_number);
      o->stress_opts[3] = sub.add_option("--c", d.c, "cohesion, MPa (> 0)")->check(decimal_number);
      o->onset_opts[0] = sub.add_option("--onset-sx", o->onset.sx, "the onset's average of sigma_x, MPa (nonlocal_onset only)")->check(decimal_number);
      o->onset_opts[1] = sub.add_option("--onset-sy", o->onset.sy, "the onset's average of sigma_y, MPa")->check(decimal_number);
      o->onset_opts[2] = sub.add_option("--onset-txy", o->onset.txy, "the onset's average of tau_xy, MPa")->check(decimal_number);
      sub.add_option("--state", d.state, "failure state before the map: intact, tensile or shear")
          ->capture_default_str();
      sub.add_option("--rule", o->rule, "failure rule (rocksph rules): " + rocksph::failure_rule_list())
          ->capture_default_str();
      // The rules' parameters, from the parameter table: a new one reaches drop with no edit here.
      for (const rocksph::Parameter* e : rocksph::drop_parameters()) {
        const std::string unit = e->unit.empty() ? "" : ", " + std::string(e->unit);
        sub.add_option_function<double>(
               "--" + std::string(e->short_name()),
               [o, e](double v) { e->access.set(o->defaults.params, v); },
               std::string(e->doc) + unit + " (" + e->field() + ")")
            ->check(decimal_number)
            ->default_str(rocksph::value_text(*e, e->default_value()));
      }
      CLI::Option* batch = sub.add_flag("--batch", o->batch,
                                        "Read JSON Lines from stdin (keys sx, sy, txy, c; optional state, rule "
                                        "and the rule parameters default to the options); one line out per line in");
      for (CLI::Option* s : o->stress_opts) batch->excludes(s);
      for (CLI::Option* s : o->onset_opts) batch->excludes(s);
      return std::function<int()>([o] {
        o->defaults.params.material.rule = rocksph::parse_failure_rule(o->rule);
        return o->batch ? run_batch(o->defaults) : run_single(*o);
      });
    });

}  // namespace
