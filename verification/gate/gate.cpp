#include "verification/gate/gate.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "verification/documents/config.hpp"
#include "verification/ensemble/ensemble.hpp"

namespace rocksph {

namespace {

using json = nlohmann::json;

std::size_t metric_named(const std::string& name, const std::string& field) {
  if (const Metric* m = find_metric(name)) return metric_index(m->name);
  throw InputError(field, "unknown metric \"" + name + "\" (known: " + metric_names() + ")");
}

double positive(const json& j, const char* key, const std::string& field) {
  auto it = j.find(key);
  if (it == j.end()) throw InputError(field + "." + key, "missing");
  if (!it->is_number()) throw InputError(field + "." + key, "must be a number");
  const double v = it->get<double>();
  if (!std::isfinite(v) || v <= 0) throw InputError(field + "." + key, "must be finite and > 0, not " + it->dump());
  return v;
}

// Bit for bit, so that a metric the golden lacks (NaN on both sides) compares equal.
bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

}  // namespace

GateSettings gate_settings_from_json(const json& j) {
  if (!j.is_object()) throw InputError("schema", "not a JSON object");
  if (j.value("schema", std::string()) != gate_settings_schema)
    throw InputError("schema", std::string("expected \"") + gate_settings_schema + "\"");
  GateSettings s;
  s.alpha = positive(j, "alpha", "gate");
  if (s.alpha >= 0.5) throw InputError("gate.alpha", "must lie in (0, 0.5)");
  if (!j.contains("elastic") || !j["elastic"].is_object()) throw InputError("elastic", "missing or not an object");
  s.elastic_tolerance = positive(j["elastic"], "tolerance", "elastic");
  s.elastic_why = j["elastic"].value("why", "");
  if (!j.contains("margins") || !j["margins"].is_array() || j["margins"].empty())
    throw InputError("margins", "must be a non-empty array of {metric, kind, value, why}");
  for (std::size_t i = 0; i < j["margins"].size(); ++i) {
    const std::string at = "margins[" + std::to_string(i) + "]";
    const json& m = j["margins"][i];
    if (!m.is_object()) throw InputError(at, "not an object");
    GateMargin g;
    if (!m.contains("metric") || !m["metric"].is_string()) throw InputError(at + ".metric", "missing or not a string");
    g.metric = m["metric"].get<std::string>();
    g.index = metric_named(g.metric, at + ".metric");
    for (const auto& other : s.margins)
      if (other.metric == g.metric) throw InputError(at + ".metric", "\"" + g.metric + "\" has a margin already");
    const std::string kind = m.value("kind", "");
    if (kind != "relative" && kind != "absolute")
      throw InputError(at + ".kind", "must be \"relative\" (of the golden mean) or \"absolute\" (metric's unit)");
    g.relative = kind == "relative";
    g.value = positive(m, "value", at);
    if (m.contains("floor")) g.floor = positive(m, "floor", at);
    if (!m.contains("why") || !m["why"].is_string() || m["why"].get<std::string>().empty())
      throw InputError(at + ".why", "every margin needs the measurement that justifies it");
    g.why = m["why"].get<std::string>();
    s.margins.push_back(g);
  }
  return s;
}

void check_margins_against_golden(const GateSettings& settings, const GoldenEnsemble& golden) {
  for (std::size_t i = 0; i < settings.margins.size(); ++i)
    if (!golden_has_metric(golden, settings.margins[i].index))
      throw InputError("margins[" + std::to_string(i) + "].metric",
                       "the golden ensemble has no values of \"" + settings.margins[i].metric +
                           "\" (blessed before the metric existed): bless it again (rocksph bless --ensemble)");
}

ElasticDifference elastic_difference(const EnsembleMember& golden, const EnsembleMember& candidate) {
  ElasticDifference d;
  static const std::size_t peak_stress = metric_index("peak_stress_MPa");
  const double peak = std::max(std::abs(golden.metrics.at(peak_stress)), 1e-12);
  d.samples = std::min(golden.elastic_step.size(), candidate.elastic_step.size());
  for (std::size_t k = 0; k < d.samples; ++k) {
    if (golden.elastic_step[k] != candidate.elastic_step[k])
      throw std::invalid_argument("elastic_difference: the elastic curves are sampled at different steps");
    d.bitwise = d.bitwise && candidate.elastic_stress_MPa[k] == golden.elastic_stress_MPa[k];
    d.max_of_peak = std::max(d.max_of_peak, std::abs(candidate.elastic_stress_MPa[k] - golden.elastic_stress_MPa[k]) / peak);
  }
  return d;
}

std::size_t GateLook::count(CellVerdict v) const {
  return static_cast<std::size_t>(std::count_if(cells.begin(), cells.end(), [&](const auto& c) { return c.verdict == v; })) +
         static_cast<std::size_t>(std::count_if(elastic.begin(), elastic.end(), [&](const auto& c) { return c.verdict == v; }));
}

GateLook judge_gate(const std::vector<SchemeSample>& samples, const GateSettings& settings, double alpha) {
  GateLook look;
  look.alpha = alpha;
  look.runs_identical = true;
  for (const auto& s : samples) {
    if (s.reference.size() != s.candidate.size() || s.reference.empty())
      throw std::invalid_argument("judge_gate: a scheme's two sides must be paired and non-empty");
    look.seeds = s.reference.size();
    ElasticCell e;
    e.scheme = s.scheme;
    bool bitwise = true;
    for (std::size_t i = 0; i < s.reference.size(); ++i) {
      const EnsembleMember& g = *s.reference[i];
      const EnsembleMember& c = *s.candidate[i];
      const ElasticDifference d = elastic_difference(g, c);
      // Identical only when nothing recorded moved: a change to the AE bookkeeping or the curve's
      // sampling leaves the final state alone (issue 23).
      look.runs_identical = look.runs_identical && g.fingerprint == c.fingerprint && bitwise_equal(g.metrics, c.metrics) &&
                            d.bitwise && g.elastic_step == c.elastic_step && g.first_ae_step == c.first_ae_step;
      bitwise = bitwise && d.bitwise;
      e.max_difference = std::max(e.max_difference, d.max_of_peak);
      e.samples += d.samples;
      e.max_first_ae_shift = std::max(e.max_first_ae_shift, std::abs(c.first_ae_step - g.first_ae_step));
    }
    e.verdict = bitwise ? CellVerdict::identical
                        : e.max_difference <= settings.elastic_tolerance ? CellVerdict::equivalent : CellVerdict::beyond_margin;
    look.elastic.push_back(e);

    for (const auto& m : settings.margins) {
      GateCell cell;
      cell.scheme = s.scheme;
      cell.metric = m.metric;
      cell.scale = s.scale.at(m.index);
      std::vector<double> d;
      double rsum = 0, csum = 0;
      for (std::size_t i = 0; i < s.reference.size(); ++i) {
        const double r = s.reference[i]->metrics.at(m.index), c = s.candidate[i]->metrics.at(m.index);
        if (!std::isfinite(r) || !std::isfinite(c))
          throw std::invalid_argument("judge_gate: metric " + m.metric + " is not finite");
        d.push_back(c - r);
        rsum += r, csum += c;
      }
      cell.reference_mean = rsum / static_cast<double>(d.size());
      cell.candidate_mean = csum / static_cast<double>(d.size());
      const double margin = m.in_unit(cell.scale);
      if (!(margin > 0))
        throw InputError("margins." + m.metric, "a relative margin of a metric whose golden mean is 0 (scheme " +
                                                    std::to_string(s.scheme) + ") needs a floor > 0");
      cell.test = paired_test(d, margin, alpha);
      look.cells.push_back(cell);
    }
  }
  std::vector<double> p;
  for (const auto& c : look.cells) p.push_back(c.test.p_difference);
  const std::vector<double> adjusted = holm_adjust(p);
  for (std::size_t i = 0; i < look.cells.size(); ++i) {
    look.cells[i].p_adjusted = adjusted[i];
    look.cells[i].verdict = cell_verdict(look.cells[i].test, adjusted[i], alpha);
  }
  look.overall = CellVerdict::equivalent;
  if (look.runs_identical) {
    look.overall = CellVerdict::identical;
  } else {
    for (CellVerdict v : {CellVerdict::beyond_margin, CellVerdict::changed, CellVerdict::inconclusive,
                          CellVerdict::shifted_within_margin})
      if (look.count(v) > 0) {
        look.overall = v;
        break;
      }
  }
  return look;
}

int gate_exit_status(CellVerdict overall, bool expect_changed) {
  if (overall == CellVerdict::inconclusive) return 3;
  if (expect_changed) return detected(overall) ? 0 : 1;
  return fails_unchanged(overall) ? 1 : 0;
}

}  // namespace rocksph
