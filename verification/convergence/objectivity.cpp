#include "verification/convergence/objectivity.hpp"

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <set>

#include "solver/errors.hpp"
#include "verification/convergence/convergence.hpp"
#include "verification/documents/json.hpp"

namespace rocksph {
namespace {

using ojson = nlohmann::ordered_json;

std::string rule_of(const ojson& study) {
  const ojson& base = study.at("settings").at("base_parameters");
  const auto m = base.find("material");
  return m != base.end() && m->contains("rule") ? m->at("rule").get<std::string>() : "shu2020";
}

std::vector<double> level_dx(const ojson& schemes) {
  std::vector<double> out;
  if (!schemes.empty() && !schemes[0].at("quantities").empty())
    for (const auto& l : schemes[0].at("quantities")[0].at("levels")) out.push_back(l.at("dx_mm").get<double>());
  return out;
}

// One path of one rule: per scheme, each named quantity's levels and verdict, judged again on the
// levels `common` (those every rule's study of the path has).
ojson path_json(const std::string& path, const ojson& given, const std::vector<double>& common, const std::string& source) {
  ojson schemes = ojson::array();
  for (const auto& s : given) {
    for (const std::string& name : objectivity_quantities())
      if (std::none_of(s.at("quantities").begin(), s.at("quantities").end(), [&](const ojson& q) { return q.at("quantity") == name; }))
        throw InputError("--study", source + ": scheme " + s.at("scheme").dump() + " has no quantity " + name);
    const FailureScheme rebuilt = failure_scheme_from_json(s, common);
    ojson again = failure_study_json({rebuilt}, false)[0];
    schemes.push_back(again);
  }
  ojson out = {{"path", path}, {"dx_mm", common}, {"schemes", ojson::array()}};
  for (const auto& s : schemes) {
    ojson qs = ojson::array();
    for (const std::string& name : objectivity_quantities()) {
      const ojson* q = nullptr;
      for (const auto& c : s.at("quantities"))
        if (c.at("quantity") == name) q = &c;
      ojson levels = ojson::array();
      for (const auto& l : q->at("levels"))
        levels.push_back({{"dx_mm", l.at("dx_mm")}, {"mean", l.at("mean")}, {"min", l.at("min")}, {"max", l.at("max")}});
      const ObjectivityVerdict v = objectivity_verdict(*q);
      qs.push_back({{"quantity", name},
                    {"unit", q->at("unit")},
                    {"levels", levels},
                    {"behaviour", q->contains("richardson_finest") ? q->at("richardson_finest").at("behaviour") : ojson("n/a")},
                    {"objective", v.objective},
                    {"why", v.why}});
    }
    out["schemes"].push_back({{"scheme", s.at("scheme")}, {"m", s.at("m")}, {"quantities", qs}});
  }
  return out;
}

const ojson* find_verdict(const ojson& rule, const std::string& path, int scheme, const std::string& quantity) {
  for (const auto& p : rule.at("paths"))
    if (p.at("path") == path)
      for (const auto& s : p.at("schemes"))
        if (s.at("scheme").get<int>() == scheme)
          for (const auto& q : s.at("quantities"))
            if (q.at("quantity") == quantity) return &q;
  return nullptr;
}

}  // namespace

const std::vector<std::string>& objectivity_quantities() {
  static const std::vector<std::string> q = {"peak_stress",         "peak_strain",        "post_peak_slope",
                                             "drop_energy_per_cm2", "ae_energy_per_cm2",  "ae_clusters_per_cm2",
                                             "b_value",             "band_width",         "band_width_over_h",
                                             "ae_total_per_cm2"};
  return q;
}

namespace {

// Each study a convergence study with a failure part, one per rule.
void check_studies(const std::vector<RuleStudy>& studies) {
  std::set<std::string> seen;
  for (const RuleStudy& r : studies) {
    if (!r.study.is_object() || r.study.value("schema", "") != convergence_schema)
      throw InputError("--study", r.source + ": not a convergence study (schema " + std::string(convergence_schema) + ")");
    if (!r.study.contains("failure") || r.study.at("failure").empty())
      throw InputError("--study", r.source + ": has no failure study");
    const std::string rule = read_document(r.source, "--study", [&] { return rule_of(r.study); });
    if (!seen.insert(rule).second) throw InputError("--study", r.source + ": a second study of the rule " + rule);
  }
}

// The levels every study has on one path: the rules are judged on the same lattices.
std::vector<double> common_levels(const std::vector<RuleStudy>& studies, bool fixed_h) {
  std::vector<double> common;
  bool first = true;
  for (const RuleStudy& r : studies) {
    if (fixed_h && !r.study.contains("failure_fixed_h")) continue;
    const std::vector<double> mine = read_document(r.source, "--study", [&] {
      return level_dx(fixed_h ? r.study.at("failure_fixed_h").at("schemes") : r.study.at("failure"));
    });
    if (first) common = mine;
    else
      std::erase_if(common, [&](double d) { return std::none_of(mine.begin(), mine.end(), [&](double e) { return std::abs(d - e) < 1e-9; }); });
    first = false;
  }
  return common;
}

// One rule's verdicts on both paths.
ojson rule_entry(const RuleStudy& r, const std::vector<double>& common_ratio, const std::vector<double>& common_h) {
  return read_document(r.source, "--study", [&] {
    ojson entry = {{"rule", rule_of(r.study)}, {"source", r.source}, {"paths", ojson::array()}};
    ojson fixed_ratio = path_json("fixed h/dx", r.study.at("failure"), common_ratio, r.source);
    fixed_ratio["h_over_dx"] = r.study.at("settings").at("base_parameters").at("geometry").value("h_over_dx", 1.2);
    entry["paths"].push_back(fixed_ratio);
    if (r.study.contains("failure_fixed_h")) {
      ojson fixed_h = path_json("fixed h", r.study.at("failure_fixed_h").at("schemes"), common_h, r.source);
      fixed_h["h_mm"] = r.study.at("failure_fixed_h").at("h_mm");
      entry["paths"].push_back(fixed_h);
    }
    return entry;
  });
}

// The negative control: the paper's rule's AE count per area at fixed h/dx, in every scheme.
ojson negative_control(const ojson& rules) {
  ojson control = {{"rule", "shu2020"}, {"path", "fixed h/dx"}, {"quantity", "ae_total_per_cm2"}};
  const ojson* paper = nullptr;
  for (const auto& r : rules)
    if (r.at("rule") == "shu2020") paper = &r;
  if (!paper) {
    control["passed"] = nullptr;
    control["statement"] = "no study of the paper's rule: the control cannot be run";
    return control;
  }
  bool all_not = true;
  std::string detail;
  for (const auto& s : paper->at("paths").at(0).at("schemes")) {
    const ojson* q = find_verdict(*paper, "fixed h/dx", s.at("scheme").get<int>(), "ae_total_per_cm2");
    all_not = all_not && q && !q->at("objective").get<bool>();
    detail += std::string(detail.empty() ? "" : "; ") + "scheme " + s.at("scheme").dump() + ": " + (q ? q->at("why").get<std::string>() : "missing");
  }
  control["passed"] = all_not;
  control["statement"] = std::string(all_not ? "passed: the paper's AE count per area is not objective in every scheme, as measured before ("
                                             : "FAILED: the study finds the paper's AE count per area objective somewhere; it cannot tell a "
                                               "lattice count from a property of the rock (") +
                         detail + ")";
  return control;
}

// Power: per path, scheme and quantity, the verdicts of the first rule and another that differ.
ojson verdicts_that_differ(const ojson& rules) {
  ojson differ = ojson::array();
  if (rules.size() < 2) return differ;
  const ojson& a = rules[0];
  for (std::size_t k = 1; k < rules.size(); ++k) {
    const ojson& b = rules[k];
    for (const auto& p : a.at("paths"))
      for (const auto& s : p.at("schemes"))
        for (const auto& q : s.at("quantities")) {
          const ojson* other = find_verdict(b, p.at("path"), s.at("scheme").get<int>(), q.at("quantity"));
          if (other && other->at("objective") != q.at("objective"))
            differ.push_back({{"path", p.at("path")}, {"scheme", s.at("scheme")}, {"quantity", q.at("quantity")},
                              {a.at("rule").get<std::string>(), q.at("objective")}, {b.at("rule").get<std::string>(), other->at("objective")}});
        }
  }
  return differ;
}

// Per rule and path, which quantities are objective in every scheme.
ojson summary_of(const ojson& rules) {
  ojson summary = ojson::array();
  for (const auto& r : rules)
    for (const auto& p : r.at("paths")) {
      std::string yes, no;
      for (const std::string& name : objectivity_quantities()) {
        bool all = true;
        for (const auto& s : p.at("schemes"))
          for (const auto& q : s.at("quantities"))
            if (q.at("quantity") == name) all = all && q.at("objective").get<bool>();
        (all ? yes : no) += std::string((all ? yes : no).empty() ? "" : ", ") + name;
      }
      summary.push_back(r.at("rule").get<std::string>() + ", " + p.at("path").get<std::string>() +
                        ": objective in every scheme: " + (yes.empty() ? "none" : yes) + "; not: " + (no.empty() ? "none" : no));
    }
  return summary;
}

}  // namespace

ojson objectivity_document(const std::vector<RuleStudy>& studies) {
  ojson doc = {{"schema", objectivity_schema},
               {"criterion",
                "objective: the Richardson sequence of the three finest levels' seed means monotone with a GCI of the "
                "finest below 10%, and the paired change over the last refinement not resolved beyond 10% of the "
                "finest mean (its 95% interval over the seeds not wholly beyond +-10%); not objective otherwise"},
               {"quantities", objectivity_quantities()},
               {"rules", ojson::array()}};
  check_studies(studies);
  const std::vector<double> common_ratio = common_levels(studies, false), common_h = common_levels(studies, true);
  for (const RuleStudy& r : studies) doc["rules"].push_back(rule_entry(r, common_ratio, common_h));
  doc["negative_control"] = negative_control(doc["rules"]);
  const ojson differ = verdicts_that_differ(doc["rules"]);
  doc["verdicts_that_differ"] = differ;
  doc["power"] = doc["rules"].size() < 2
                     ? "one rule: nothing to tell apart"
                     : differ.empty() ? "the study gives every rule the same verdict on every path, scheme and quantity: it cannot tell "
                                        "the rules apart (no power to distinguish them at these levels and seeds)"
                                      : std::to_string(differ.size()) + " verdicts differ between the rules: the study tells them apart";
  doc["summary"] = summary_of(doc["rules"]);
  return doc;
}

}  // namespace rocksph
