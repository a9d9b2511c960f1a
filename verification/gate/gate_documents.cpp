#include "verification/gate/gate_documents.hpp"

#include "verification/documents/format.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace rocksph {

namespace {

using ojson = nlohmann::ordered_json;

// A number not measured is "-" in the gate's documents.
std::string num(double v, const char* f) { return format_number(v, f, "-"); }

ojson number_or_null(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }

double percent(double v, double scale) { return scale != 0 ? 100 * v / std::abs(scale) : NAN; }


const char* procedure_text =
    "paired differences (candidate minus golden, same seed); per scheme and metric a two-sided t-test "
    "(difference), two one-sided t-tests against the margin (equivalence) and a one-sided test against it "
    "(beyond); Holm's step-down over all schemes x metrics for the difference tests; the interval shown is the "
    "1 - 2 alpha one these decide on; alpha spent over the planned looks by O'Brien-Fleming's spending function, "
    "stopping at the first look that is not inconclusive";

// The level of the interval that decides at a look of level alpha: 1 - 2 alpha, in %.
std::string ci_label(double alpha) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g%% CI", 100 * (1 - 2 * alpha));
  return b;
}

constexpr CellVerdict all_verdicts[] = {CellVerdict::beyond_margin, CellVerdict::changed, CellVerdict::shifted_within_margin,
                                        CellVerdict::inconclusive, CellVerdict::equivalent, CellVerdict::identical};

std::string elastic_text(const ElasticCell& e) {
  return std::string(cell_verdict_name(e.verdict)) + " (max |d sigma_a| / peak " + num(e.max_difference, "%.2e") +
         " over " + std::to_string(e.samples) + " samples; first AE step moved by up to " +
         std::to_string(e.max_first_ae_shift) + ")";
}

}  // namespace

std::string verdict_counts_text(const GateLook& l) {
  std::string out;
  for (CellVerdict v : all_verdicts)
    if (const std::size_t n = l.count(v))
      out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + cell_verdict_name(v);
  return out.empty() ? "no cells" : out;
}

std::string effect_text(const GateCell& c) {
  const auto& t = c.test;
  return num(t.mean, "%+.4g") + " [" + num(t.ci_lo, "%+.4g") + ", " + num(t.ci_hi, "%+.4g") + "] = " +
         num(percent(t.mean, c.scale), "%+.2f") + "% [" + num(percent(t.ci_lo, c.scale), "%+.2f") + ", " +
         num(percent(t.ci_hi, c.scale), "%+.2f") + "]";
}

ojson gate_json(const GateRecord& r) {
  const GateLook& f = r.final_look;
  ojson j;
  j["schema"] = gate_result_schema;
  j["verdict"] = cell_verdict_name(f.overall);
  j["expect"] = r.expect_changed ? "changed" : "unchanged";
  j["exit_status"] = r.exit_status;
  j["change"] = r.change.empty() ? ojson(nullptr) : ojson(r.change);
  j["changed_parameters"] = r.changed_parameters;
  j["seeds"] = f.seeds;
  j["alpha"] = r.settings.alpha;
  j["looks_planned"] = r.looks_planned;
  j["alpha_per_look"] = f.alpha;
  j["procedure"] = procedure_text;
  j["ci_level"] = 1 - 2 * f.alpha;
  j["runs_identical"] = f.runs_identical;
  ojson counts = ojson::object();
  for (CellVerdict v : all_verdicts) counts[cell_verdict_name(v)] = f.count(v);
  j["counts"] = counts;
  ojson elastic = ojson::array();
  for (const auto& e : f.elastic)
    elastic.push_back({{"scheme", e.scheme},
                       {"verdict", cell_verdict_name(e.verdict)},
                       {"samples", e.samples},
                       {"max_difference_of_peak", e.max_difference},
                       {"tolerance", r.settings.elastic_tolerance},
                       {"max_first_ae_step_shift", e.max_first_ae_shift}});
  j["elastic"] = elastic;
  ojson cells = ojson::array();
  for (const auto& c : f.cells) {
    const auto& t = c.test;
    cells.push_back({{"scheme", c.scheme},
                     {"metric", c.metric},
                     {"verdict", cell_verdict_name(c.verdict)},
                     {"n", t.n},
                     {"golden_mean", c.reference_mean},
                     {"candidate_mean", c.candidate_mean},
                     {"mean_difference", number_or_null(t.mean)},
                     {"sd_difference", number_or_null(t.sd)},
                     {"ci", {number_or_null(t.ci_lo), number_or_null(t.ci_hi)}},
                     {"mean_difference_percent", number_or_null(percent(t.mean, c.scale))},
                     {"ci_percent", {number_or_null(percent(t.ci_lo, c.scale)), number_or_null(percent(t.ci_hi, c.scale))}},
                     {"margin", t.margin},
                     {"margin_percent", number_or_null(percent(t.margin, c.scale))},
                     {"p_difference", t.p_difference},
                     {"p_difference_holm", c.p_adjusted},
                     {"p_equivalence", t.p_equivalence},
                     {"p_beyond", t.p_beyond}});
  }
  j["cells"] = cells;
  ojson looks = ojson::array();
  for (const auto& l : r.looks) {
    ojson c = ojson::object();
    for (CellVerdict v : all_verdicts) c[cell_verdict_name(v)] = l.count(v);
    looks.push_back({{"seeds", l.seeds}, {"alpha", l.alpha}, {"verdict", cell_verdict_name(l.overall)}, {"counts", c}});
  }
  j["looks"] = looks;
  j["golden"] = ojson::parse(r.golden.dump());
  j["margins_file"] = r.margins_file;
  j["work_dir"] = r.work_dir;
  j["runs"] = {{"done_now", r.runs_done}, {"kept", r.runs_kept}};
  j["wall_seconds"] = r.wall_seconds;
  return j;
}

std::string gate_table(const GateRecord& r) {
  const GateLook& f = r.final_look;
  std::ostringstream os;
  char line[512];
  const std::string head = "difference [" + ci_label(f.alpha) + "] = % [CI]";
  std::snprintf(line, sizeof line, "%-7s %-20s %-21s %12s %12s %34s %9s %9s %9s\n", "scheme", "metric", "verdict",
                "golden", "candidate", head.c_str(), "margin%", "p_holm", "p_equiv");
  os << line;
  for (const auto& e : f.elastic) {
    std::snprintf(line, sizeof line, "%-7d %-20s %s\n", e.scheme, "elastic layer", elastic_text(e).c_str());
    os << line;
  }
  for (const auto& c : f.cells) {
    std::snprintf(line, sizeof line, "%-7d %-20s %-21s %12s %12s %34s %9s %9s %9s\n", c.scheme, c.metric.c_str(),
                  cell_verdict_name(c.verdict), num(c.reference_mean, "%.5g").c_str(),
                  num(c.candidate_mean, "%.5g").c_str(), effect_text(c).c_str(),
                  num(percent(c.test.margin, c.scale), "%.2f").c_str(), num(c.p_adjusted, "%.2g").c_str(),
                  num(c.test.p_equivalence, "%.2g").c_str());
    os << line;
  }
  os << "gate: " << cell_verdict_name(f.overall) << " on " << f.seeds << " seeds (expected "
     << (r.expect_changed ? "changed" : "unchanged") << "; alpha " << r.settings.alpha << " over " << r.looks_planned
     << " look(s), this one at " << f.alpha << "): " << verdict_counts_text(f) << "; exit " << r.exit_status << "\n";
  return os.str();
}

std::string gate_markdown(const GateRecord& r) {
  const GateLook& f = r.final_look;
  std::ostringstream os;
  os << "## rocksph gate: **" << cell_verdict_name(f.overall) << "**";
  os << (r.exit_status == 0 ? " (as expected)" : r.exit_status == 3 ? " (inconclusive at the cap)" : " (not as expected)")
     << "\n\n";
  os << "Change: " << (r.change.empty() ? std::string("none (the build as it is)") : "`" + r.change + "`");
  if (!r.changed_parameters.empty()) {
    os << " (";
    for (std::size_t i = 0; i < r.changed_parameters.size(); ++i) os << (i ? ", " : "") << r.changed_parameters[i];
    os << ")";
  }
  os << ". Judged on " << f.seeds << " paired seeds x " << f.elastic.size() << " schemes against the golden ensemble ("
     << r.golden.value("blessed_utc", "") << "), alpha " << r.settings.alpha << " over " << r.looks_planned
     << " look(s); expected: " << (r.expect_changed ? "changed" : "unchanged") << ".\n\n";
  if (f.runs_identical) {
    os << "Every run is bitwise identical to its golden (final state, every metric, the elastic curve): nothing "
          "moved.\n";
    return os.str();
  }
  auto list = [&](CellVerdict v, const char* heading) {
    bool any = false;
    for (const auto& c : f.cells) {
      if (c.verdict != v) continue;
      if (!any)
        os << "**" << heading << "**\n\n| scheme | metric | golden mean | difference [" << ci_label(f.alpha)
           << "] | in % | margin |\n|---|---|---|---|---|---|\n";
      any = true;
      os << "| " << c.scheme << " | " << c.metric << " | " << num(c.reference_mean, "%.5g") << " | "
         << num(c.test.mean, "%+.4g") << " [" << num(c.test.ci_lo, "%+.4g") << ", " << num(c.test.ci_hi, "%+.4g")
         << "] | " << num(percent(c.test.mean, c.scale), "%+.2f") << "% [" << num(percent(c.test.ci_lo, c.scale), "%+.2f")
         << ", " << num(percent(c.test.ci_hi, c.scale), "%+.2f") << "] | ±" << num(percent(c.test.margin, c.scale), "%.2f")
         << "% |\n";
    }
    if (any) os << "\n";
  };
  list(CellVerdict::beyond_margin, "Beyond the margin (a detected shift whose interval lies wholly outside the margin):");
  list(CellVerdict::changed, "Changed, size unresolved (a detected shift whose interval crosses the margin):");
  list(CellVerdict::shifted_within_margin, "Shifted within the margin (a detected shift, shown inside its margin):");
  list(CellVerdict::inconclusive, "Inconclusive (no shift detected, not shown inside the margin: more seeds needed):");
  std::size_t eq = 0;
  std::string names;
  for (const auto& c : f.cells)
    if (c.verdict == CellVerdict::equivalent || c.verdict == CellVerdict::identical) {
      ++eq;
      names += (names.empty() ? "" : ", ") + std::string("s") + std::to_string(c.scheme) + " " + c.metric;
    }
  os << "**What stayed** (" << eq << " of " << f.cells.size() << " with no detected shift, inside their margins): "
     << (names.empty() ? "none" : names) << ".\n\n";
  os << "**Looks:**";
  for (std::size_t i = 0; i < r.looks.size(); ++i)
    os << (i ? ";" : "") << " " << r.looks[i].seeds << " seeds at alpha " << num(r.looks[i].alpha, "%.4g") << ": "
       << cell_verdict_name(r.looks[i].overall);
  os << " (" << r.looks.size() << " of " << r.looks_planned << " planned).\n\n";
  os << "**Elastic layer** (sigma_a before the first AE event, tolerance " << num(r.settings.elastic_tolerance, "%.0e")
     << " of the peak):\n\n";
  for (const auto& e : f.elastic) os << "- scheme " << e.scheme << ": " << elastic_text(e) << "\n";
  os << "\nProcedure: " << procedure_text << ". Every number: `gate.json`.\n";
  return os.str();
}

std::string gate_junit(const GateRecord& r) {
  const GateLook& f = r.final_look;
  std::size_t tests = 0, failures = 0, skipped = 0;
  std::ostringstream cases;
  auto add = [&](const std::string& cls, const std::string& name, const std::string& failure,
                 const std::string& skip, const std::string& out) {
    ++tests;
    cases << "    <testcase classname=\"" << html_escape(cls) << "\" name=\"" << html_escape(name) << "\">\n";
    if (!failure.empty()) {
      ++failures;
      cases << "      <failure message=\"" << html_escape(failure) << "\"/>\n";
    } else if (!skip.empty()) {
      ++skipped;
      cases << "      <skipped message=\"" << html_escape(skip) << "\"/>\n";
    }
    cases << "      <system-out>" << html_escape(out) << "</system-out>\n    </testcase>\n";
  };
  const bool strict = !r.expect_changed;  // each cell is a test only when nothing should change
  for (const auto& e : f.elastic) {
    const std::string t = elastic_text(e);
    add("gate.scheme" + std::to_string(e.scheme), "elastic_layer",
        strict && fails_unchanged(e.verdict) ? t : "", "", t);
  }
  for (const auto& c : f.cells) {
    const std::string t = std::string(cell_verdict_name(c.verdict)) + ": " + effect_text(c) + ", margin ±" +
                          num(percent(c.test.margin, c.scale), "%.2f") + "%";
    add("gate.scheme" + std::to_string(c.scheme), c.metric, strict && fails_unchanged(c.verdict) ? t : "",
        c.verdict == CellVerdict::inconclusive ? t : "", t);
  }
  const std::string overall = std::string(cell_verdict_name(f.overall)) + " (expected " +
                              (r.expect_changed ? "changed" : "unchanged") + ")";
  add("gate", "overall", r.exit_status == 1 ? overall : "", r.exit_status == 3 ? overall : "", overall);
  std::ostringstream os;
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  os << "<testsuites name=\"rocksph gate\" tests=\"" << tests << "\" failures=\"" << failures << "\" skipped=\"" << skipped
     << "\">\n";
  os << "  <testsuite name=\"rocksph.gate\" tests=\"" << tests << "\" failures=\"" << failures << "\" skipped=\""
     << skipped << "\" time=\"" << num(r.wall_seconds, "%.1f") << "\">\n";
  os << cases.str() << "  </testsuite>\n</testsuites>\n";
  return os.str();
}

}  // namespace rocksph
