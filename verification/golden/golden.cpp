#include "verification/golden/golden.hpp"

#include "verification/documents/provenance.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <rocksph/build_info.hpp>

#include "solver/parameter_table.hpp"
#include "solver/params.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/documents/config.hpp"
#include "verification/documents/format.hpp"
#include "verification/documents/json.hpp"
#include "verification/checks/paper.hpp"

namespace rocksph {
namespace {

using nlohmann::json;


std::string fmt_json(const json& v) {
  if (v.is_null()) return "(missing)";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number_float()) return format_number(v.get<double>(), "%.10g");
  return json_echo(v);
}

struct Rule {
  std::string metric, kind, why;
  double value = 0, floor = 0;
  bool informational = false;
};

std::vector<Rule> parse_rules(const json& t) {
  std::vector<Rule> rules;
  for (const auto& r : t.at("rules")) {
    Rule rule;
    rule.metric = r.at("metric").get<std::string>();
    rule.kind = r.at("kind").get<std::string>();
    rule.value = r.contains("value") ? r.at("value").get<double>() : 0.0;
    rule.floor = r.contains("floor") ? r.at("floor").get<double>() : 0.0;
    rule.informational = r.value("informational", false);
    rule.why = r.value("why", "");
    rules.push_back(rule);
  }
  return rules;
}

std::string describe(const Rule& r) {
  if (r.kind == "exact") return "exact";
  if (r.kind == "absolute") return "absolute " + format_number(r.value, "%g");
  if (r.kind == "relative") return "relative " + format_number(r.value, "%g") + " (floor " + format_number(r.floor, "%g") + ")";
  return "curve " + format_number(r.value, "%g") + " of scale (floor " + format_number(r.floor, "%g") + ")";
}

// Scalars: numbers by the rule's kind, anything else (the fingerprint string) by equality.
GoldenRow compare_scalar(const Rule& rule, const json* g, const json* a) {
  GoldenRow row;
  row.metric = rule.metric;
  row.tolerance = describe(rule);
  row.informational = rule.informational;
  row.golden = g ? fmt_json(*g) : "(missing)";
  row.actual = a ? fmt_json(*a) : "(missing)";
  row.difference = std::numeric_limits<double>::quiet_NaN();
  if (!g || !a) {
    row.pass = false;
    row.note = !g ? "missing in the golden (re-bless)" : "missing in the result";
    return row;
  }
  if (g->is_number() && a->is_number()) {
    double gv = g->get<double>(), av = a->get<double>();
    // Integers compared as integers (exact beyond 2^53 too).
    bool ints = (g->is_number_integer() || g->is_number_unsigned()) &&
                (a->is_number_integer() || a->is_number_unsigned());
    row.difference = av - gv;
    bool equal = ints ? (*g == *a) : (av == gv);
    if (!std::isfinite(av)) {
      row.pass = false;
      row.note = "not finite";
    } else if (rule.kind == "exact") {
      row.pass = equal;
    } else if (rule.kind == "absolute") {
      row.pass = equal || std::abs(av - gv) <= rule.value;
    } else if (rule.kind == "relative") {
      row.pass = equal || std::abs(av - gv) <= rule.value * std::max(std::abs(gv), rule.floor);
    } else {
      row.pass = equal;
      row.note = "a curve rule on a scalar: compared exactly";
    }
    return row;
  }
  if (g->is_null() || a->is_null()) {
    // A NaN or an infinity is written as null: a non-finite metric never passes, even against a null golden.
    row.pass = false;
    row.note = "not finite (null)";
    return row;
  }
  row.pass = (*g == *a);
  if (rule.kind != "exact") row.note = "not numeric: compared exactly";
  return row;
}

// Sampled series y(step), compared sample by sample on the golden's steps.
struct SeriesDiff {
  int compared = 0;
  double max_abs = 0;
  int max_step = 0;
  std::vector<CurvePointDiff> points;
};

// The result's series against the golden's, sample by sample: the caller has checked that both are
// sampled on the same steps (same_steps), so there is nothing to interpolate and nothing to skip.
SeriesDiff diff_series(const json& gx, const json& gy, const json* gstrain, const json& ay) {
  SeriesDiff d;
  for (std::size_t i = 0; i < gx.size(); ++i) {
    const double s = gx[i].get<double>(), gv = gy[i].get<double>(), av = ay[i].get<double>();
    double diff = av - gv;
    if (!std::isfinite(diff)) diff = std::numeric_limits<double>::infinity();
    ++d.compared;
    if (std::abs(diff) > d.max_abs) {
      d.max_abs = std::abs(diff);
      d.max_step = static_cast<int>(s);
    }
    if (diff != 0) {
      CurvePointDiff p;
      p.step = static_cast<int>(s);
      p.strain = gstrain ? (*gstrain)[i].get<double>() : 0.0;
      p.golden = gv;
      p.actual = av;
      p.difference = diff;
      d.points.push_back(p);
    }
  }
  return d;
}

// Empty when the two step series are the same samples; else what differs, for the row's note. A
// result cut short, with samples missing or added, or sampled on other steps is a different run
// (issue 24: a curve cut to 3 of 11 samples passed when only the common samples were compared).
std::string structural_difference(const json& gx, const json& ax, const std::string& xkey) {
  if (gx.size() != ax.size())
    return xkey + " has " + std::to_string(ax.size()) + " samples, the golden " + std::to_string(gx.size());
  for (std::size_t i = 0; i < gx.size(); ++i)
    if (!ax[i].is_number() || ax[i].get<double>() != gx[i].get<double>())
      return xkey + "[" + std::to_string(i) + "] is " + json_echo(ax[i]) + ", the golden's " + json_echo(gx[i]);
  return {};
}

GoldenRow compare_curve(const Rule& rule, const json& result, const json& golden, GoldenComparison* out) {
  GoldenRow row;
  row.metric = rule.metric;
  row.tolerance = describe(rule);
  row.informational = rule.informational;
  std::string group = rule.metric.substr(0, rule.metric.find('.'));
  std::string xkey = group == "ae" ? "ae.step_end" : "curve.step";
  const json* gy = lookup(golden, rule.metric);
  const json* ay = lookup(result, rule.metric);
  const json* gx = lookup(golden, xkey);
  const json* ax = lookup(result, xkey);
  auto numeric_array = [](const json* v) { return v && v->is_array(); };
  if (!numeric_array(gy) || !numeric_array(ay) || !numeric_array(gx) || !numeric_array(ax) ||
      gy->size() != gx->size() || ay->size() != ax->size()) {
    row.pass = false;
    row.golden = numeric_array(gy) ? std::to_string(gy->size()) + " samples" : "(missing)";
    row.actual = numeric_array(ay) ? std::to_string(ay->size()) + " samples" : "(missing)";
    row.difference = std::numeric_limits<double>::quiet_NaN();
    row.note = "series missing or not sampled on " + xkey;
    return row;
  }
  for (const json* arr : {gy, ay})
    for (std::size_t i = 0; i < arr->size(); ++i)
      if (!(*arr)[i].is_number())
        throw InputError(rule.metric + "[" + std::to_string(i) + "]", "not a number");
  if (const std::string different = structural_difference(*gx, *ax, xkey); !different.empty()) {
    row.pass = false;
    row.golden = std::to_string(gy->size()) + " samples";
    row.actual = std::to_string(ay->size()) + " samples";
    row.difference = std::numeric_limits<double>::quiet_NaN();
    row.note = "not the golden's samples (" + different + "): compared no values";
    return row;
  }
  // Scale: the golden peak stress for the stress curve, the golden final AE for AE series.
  double scale = 0;
  std::string scale_name;
  const json* sc = lookup(golden, group == "ae" ? "summary.ae_total" : "summary.peak_stress_MPa");
  if (sc && sc->is_number()) {
    scale = std::abs(sc->get<double>());
  } else {
    for (const auto& v : *gy) scale = std::max(scale, group == "ae" ? v.get<double>() : std::abs(v.get<double>()));
  }
  scale_name = group == "ae" ? "final AE " + format_number(scale, "%g") : "peak " + format_number(scale, "%.6g") + " MPa";
  const json* gstrain = lookup(golden, group == "ae" ? "ae.strain" : "curve.strain");
  if (gstrain && (!gstrain->is_array() || gstrain->size() != gx->size())) gstrain = nullptr;
  SeriesDiff d = diff_series(*gx, *gy, gstrain, *ay);
  double denom = std::max(scale, rule.floor);
  row.golden = std::to_string(gy->size()) + " samples, " + scale_name;
  row.actual = std::to_string(ay->size()) + " samples, max |d| " + format_number(d.max_abs, "%.4g") +
               (d.max_abs > 0 ? " at step " + std::to_string(d.max_step) : "");
  if (d.compared == 0) {  // both series empty: nothing was sampled, which no run does
    row.pass = false;
    row.difference = std::numeric_limits<double>::quiet_NaN();
    row.note = "no samples";
    return row;
  }
  row.difference = d.max_abs == 0 ? 0.0 : (denom > 0 ? d.max_abs / denom : std::numeric_limits<double>::infinity());
  row.pass = d.max_abs == 0 || (std::isfinite(row.difference) && row.difference <= rule.value);
  row.note = std::to_string(d.compared) + " samples compared";
  if (rule.metric == "curve.stress_MPa" && out) {
    out->curve_samples = d.compared;
    std::stable_sort(d.points.begin(), d.points.end(), [](const CurvePointDiff& a, const CurvePointDiff& b) {
      return std::abs(a.difference) > std::abs(b.difference);
    });
    if (d.points.size() > 5) d.points.resize(5);
    out->worst = d.points;
  }
  return row;
}

void flatten(const json& j, const std::string& prefix, std::map<std::string, json>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      flatten(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else {
    out[prefix] = j;
  }
}

// Key-by-key difference of two objects: the differing keys, "golden" and "actual" texts.
struct KeyDiff {
  std::vector<std::string> keys;
  std::string golden, actual;
};

KeyDiff diff_keys(const json& g, const json& a, const std::vector<std::string>& only = {}) {
  std::map<std::string, json> fg, fa;
  flatten(g, "", fg);
  flatten(a, "", fa);
  std::set<std::string> all;
  for (auto& [k, v] : fg) all.insert(k);
  for (auto& [k, v] : fa) all.insert(k);
  KeyDiff d;
  for (const auto& k : all) {
    if (!only.empty()) {
      bool keep = false;
      for (const auto& o : only)
        if (k == o || k.rfind(o + ".", 0) == 0) keep = true;
      if (!keep) continue;
    }
    auto ig = fg.find(k), ia = fa.find(k);
    bool same = ig != fg.end() && ia != fa.end() && ig->second == ia->second;
    // 5 and 5.0 are the same parameter.
    if (!same && ig != fg.end() && ia != fa.end() && ig->second.is_number() && ia->second.is_number())
      same = ig->second.get<double>() == ia->second.get<double>();
    if (same) continue;
    d.keys.push_back(k);
    auto text = [&](const std::map<std::string, json>& m, const std::string& key) {
      auto it = m.find(key);
      return key + "=" + (it == m.end() ? std::string("(missing)") : fmt_json(it->second));
    };
    if (!d.golden.empty()) {
      d.golden += ", ";
      d.actual += ", ";
    }
    d.golden += text(fg, k);
    d.actual += text(fa, k);
  }
  return d;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

}  // namespace


namespace {

void validate_inputs(const json& result, const json& golden, const json& tolerances) {
  try {
    validate_result_json(result);
  } catch (const InputError& e) {
    throw e.refiled("result." + e.field);
  }
  try {
    validate_golden_json(golden);
  } catch (const InputError& e) {
    throw e.refiled("golden." + e.field);
  }
  try {
    validate_tolerances_json(tolerances);
  } catch (const InputError& e) {
    throw e.refiled("tolerances." + e.field);
  }
}

// The parameters of one document, read through the parameter table (a key a file leaves out reads as
// its default); InputError naming the field under `side` ("result.parameters.numerics.steps").
RunParams document_params(const json& doc, const std::string& side) {
  try {
    return read_params(doc.at("parameters"));
  } catch (const InputError& e) {
    throw e.refiled(side + ".parameters." + e.field);
  }
}

// A configuration change shows as its parameters (every entry of the table, both sides), then as the
// metrics it moved.
GoldenRow parameters_row(const json& result, const json& golden) {
  const std::vector<ParamChange> d = params_diff(document_params(golden, "golden"), document_params(result, "result"));
  GoldenRow row;
  row.metric = "parameters";
  row.tolerance = "every parameter equal";
  row.difference = static_cast<double>(d.size());
  row.pass = d.empty();
  std::vector<std::string> fields, golden_side, actual_side;
  for (const auto& c : d) {
    fields.push_back(c.parameter->field());
    golden_side.push_back(c.parameter->field() + "=" + value_text(*c.parameter, c.from));
    actual_side.push_back(c.parameter->field() + "=" + value_text(*c.parameter, c.to));
  }
  row.golden = d.empty() ? "same" : join(golden_side, ", ");
  row.actual = d.empty() ? "same" : join(actual_side, ", ");
  row.note = d.empty() ? "" : "differing: " + join(fields, ", ");
  return row;
}

// One row per rule, then one per golden summary metric without a rule (compared exactly, and the
// row says so).
void metric_rows(GoldenComparison& c, const json& result, const json& golden, const json& tolerances) {
  std::vector<Rule> rules;
  try {
    rules = parse_rules(tolerances);
  } catch (const json::exception& e) {
    throw InputError("tolerances.rules", e.what());
  }
  std::set<std::string> covered;
  for (const Rule& rule : rules) {
    covered.insert(rule.metric);
    if (rule.kind == "curve") {
      c.rows.push_back(compare_curve(rule, result, golden, &c));
      continue;
    }
    const json* g = lookup(golden, rule.metric);
    if (!g && rule.metric == "summary.fingerprint") g = lookup(golden, "fingerprint");
    const json* a = lookup(result, rule.metric);
    c.rows.push_back(compare_scalar(rule, g, a));
  }
  for (auto it = golden["summary"].begin(); it != golden["summary"].end(); ++it) {
    std::string metric = "summary." + it.key();
    if (covered.count(metric)) continue;
    Rule rule{metric, "exact", "", 0, 0, metric == "summary.fingerprint"};
    GoldenRow row = compare_scalar(rule, &it.value(), lookup(result, metric));
    row.note = (row.note.empty() ? "" : row.note + "; ") + "no rule in the tolerance file: compared exactly";
    c.rows.push_back(row);
  }
}

// Informational: explains a moved result (another compiler, other flags).
void provenance_row(GoldenComparison& c, const json& result, const json& golden) {
  const json* gp = lookup(golden, "provenance");
  const json* ap = lookup(result, "provenance");
  if (!gp || !ap || !gp->is_object() || !ap->is_object()) return;
  KeyDiff d = diff_keys(*gp, *ap, {"version", "compiler", "cxx_flags", "fp_flags", "build_type", "libraries"});
  GoldenRow row;
  row.metric = "provenance";
  row.tolerance = "informational";
  row.informational = true;
  row.difference = static_cast<double>(d.keys.size());
  row.pass = d.keys.empty();
  row.golden = d.keys.empty() ? "same build" : d.golden;
  row.actual = d.keys.empty() ? "same build" : d.actual;
  row.note = d.keys.empty() ? "" : "build differs: " + join(d.keys, ", ");
  c.rows.push_back(row);
}

}  // namespace

GoldenComparison compare_to_golden(const json& result, const json& golden, const json& tolerances) {
  validate_inputs(result, golden, tolerances);
  GoldenComparison c;
  c.scheme = golden["scheme"].get<int>();
  c.weibull_m = golden.contains("weibull_m") && golden["weibull_m"].is_number() ? golden["weibull_m"].get<double>() : 0.0;
  c.rows.push_back(parameters_row(result, golden));
  metric_rows(c, result, golden, tolerances);

  const json* gf = lookup(golden, "summary.fingerprint");
  if (!gf) gf = lookup(golden, "fingerprint");
  const json* af = lookup(result, "summary.fingerprint");
  c.golden_fingerprint = gf ? fmt_json(*gf) : "";
  c.actual_fingerprint = af ? fmt_json(*af) : "";
  c.fingerprints_match = gf && af && *gf == *af;

  provenance_row(c, result, golden);
  for (const auto& row : c.rows)
    if (!row.pass && !row.informational) c.moved.push_back(row.metric);
  c.pass = c.moved.empty();
  return c;
}

std::string format_comparison(const GoldenComparison& c) {
  std::ostringstream os;
  os << "golden comparison: scheme " << c.scheme;
  if (c.weibull_m > 0) os << " (m = " << format_number(c.weibull_m, "%g") << ")";
  if (!c.label.empty()) os << ": " << c.label;
  os << "\n";
  auto clip = [](const std::string& s, std::size_t n) { return s.size() <= n ? s : s.substr(0, n - 3) + "..."; };
  std::vector<std::array<std::string, 6>> table;
  table.push_back({"metric", "golden", "actual", "difference", "tolerance", "result"});
  for (const auto& r : c.rows) {
    std::string verdict = r.pass ? "pass" : (r.informational ? "differs (informational)" : "FAIL");
    std::string diff = std::isnan(r.difference) ? "-" : format_number(r.difference, "%.3g");
    if (r.metric == "parameters" || r.metric == "provenance")
      diff = format_number(r.difference, "%g") + (r.difference == 1 ? " key" : " keys");
    table.push_back({r.metric, clip(r.golden, 44), clip(r.actual, 44), diff, r.tolerance, verdict});
  }
  std::array<std::size_t, 6> w{};
  for (const auto& row : table)
    for (std::size_t i = 0; i < 6; ++i) w[i] = std::max(w[i], row[i].size());
  for (std::size_t k = 0; k < table.size(); ++k) {
    for (std::size_t i = 0; i < 6; ++i) {
      os << table[k][i];
      if (i + 1 < 6) os << std::string(w[i] - table[k][i].size() + 2, ' ');
    }
    os << "\n";
    if (k == 0) {
      for (std::size_t i = 0; i < 6; ++i) os << std::string(w[i], '-') << (i + 1 < 6 ? "  " : "");
      os << "\n";
    }
  }
  for (const auto& r : c.rows)
    if (!r.note.empty()) os << "  " << r.metric << ": " << r.note << "\n";

  if (c.fingerprints_match)
    os << "fingerprint: bitwise identical (" << c.golden_fingerprint << ")\n";
  else
    os << "fingerprint: differs (golden " << (c.golden_fingerprint.empty() ? "(missing)" : c.golden_fingerprint)
       << ", actual " << (c.actual_fingerprint.empty() ? "(missing)" : c.actual_fingerprint)
       << "); informational: the metrics above decide\n";

  if (c.worst.empty()) {
    os << "worst curve points: none, sigma_a agrees at all " << c.curve_samples << " compared samples\n";
  } else {
    os << "worst curve points (sigma_a, MPa):\n";
    char buf[160];
    std::snprintf(buf, sizeof buf, "  %6s  %14s  %14s  %14s  %12s\n", "step", "strain (1e-3)", "golden", "actual",
                  "difference");
    os << buf;
    for (const auto& p : c.worst) {
      std::snprintf(buf, sizeof buf, "  %6d  %14.6f  %14.8g  %14.8g  %12.4g\n", p.step, p.strain * 1e3, p.golden,
                    p.actual, p.difference);
      os << buf;
    }
  }
  if (c.pass)
    os << "verdict: PASS: every metric within tolerance\n";
  else
    os << "verdict: FAIL: moved beyond tolerance: " << join(c.moved, ", ") << "\n";
  return os.str();
}

json comparison_to_json(const GoldenComparison& c) {
  json j;
  j["scheme"] = c.scheme;
  j["weibull_m"] = c.weibull_m;
  j["label"] = c.label;
  j["pass"] = c.pass;
  j["moved"] = c.moved;
  j["fingerprints_match"] = c.fingerprints_match;
  j["golden_fingerprint"] = c.golden_fingerprint;
  j["actual_fingerprint"] = c.actual_fingerprint;
  j["curve_samples"] = c.curve_samples;
  j["rows"] = json::array();
  for (const auto& r : c.rows) {
    json row = {{"metric", r.metric},       {"golden", r.golden}, {"actual", r.actual},
                {"tolerance", r.tolerance}, {"pass", r.pass},     {"informational", r.informational},
                {"note", r.note}};
    row["difference"] = std::isfinite(r.difference) ? json(r.difference) : json(nullptr);
    j["rows"].push_back(row);
  }
  j["worst"] = json::array();
  for (const auto& p : c.worst)
    j["worst"].push_back({{"step", p.step},
                          {"strain", p.strain},
                          {"golden_MPa", p.golden},
                          {"actual_MPa", p.actual},
                          {"difference_MPa", p.difference}});
  return j;
}

json make_golden(const json& result, int scheme, const std::string& reason) {
  validate_result_json(result);
  if (reason.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError("reason", "a golden needs a non-empty reason");
  double m = scheme_shape(scheme);
  const json* rm = lookup(result, "parameters.heterogeneity.weibull_m");
  if (!rm || !rm->is_number()) throw InputError("parameters.heterogeneity.weibull_m", "missing");
  if (rm->get<double>() != m)
    throw InputError("parameters.heterogeneity.weibull_m", "is " + fmt_json(*rm) + ", scheme " +
                                                               std::to_string(scheme) + " has m = " + format_number(m, "%g"));
  json g;
  g["schema"] = golden_schema;
  g["scheme"] = scheme;
  g["weibull_m"] = m;
  g["summary"] = result["summary"];
  g["curve"] = result["curve"];
  g["ae"] = result["ae"];
  const json* f = lookup(result, "summary.fingerprint");
  g["fingerprint"] = f ? *f : json("");
  g["parameters"] = result["parameters"];
  json prov = result.contains("provenance") && result["provenance"].is_object() ? result["provenance"] : json::object();
  prov["blessed_utc"] = utc_now();
  prov["reason"] = reason;
  g["provenance"] = prov;
  return g;
}

std::filesystem::path default_tolerances_path() { return reference_dir().path / "tolerances.json"; }

}  // namespace rocksph

