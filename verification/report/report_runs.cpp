#include "verification/report/report_runs.hpp"

#include <algorithm>
#include <set>

#include "verification/checks/paper.hpp"

namespace rocksph {

using nlohmann::json;

double ReportRun::number(const std::string& path) const {
  const nlohmann::json* v = lookup(*j, path);
  if (!v || !v->is_number()) throw InputError(who + ": " + path, "missing or not a number");
  return v->get<double>();
}
std::vector<double> ReportRun::array(const std::string& path) const {
  const nlohmann::json* v = lookup(*j, path);
  if (!v || !v->is_array()) throw InputError(who + ": " + path, "missing or not an array");
  std::vector<double> out;
  out.reserve(v->size());
  for (std::size_t i = 0; i < v->size(); ++i) {
    if (!(*v)[i].is_number()) throw InputError(who + ": " + path + "[" + std::to_string(i) + "]", "not a number");
    out.push_back((*v)[i].get<double>());
  }
  return out;
}
std::vector<double> ReportRun::sized(const std::string& path, std::size_t n) const {
  auto a = array(path);
  if (a.size() != n)
    throw InputError(who + ": " + path, "has " + std::to_string(a.size()) + " values, expected " + std::to_string(n));
  return a;
}

std::vector<ReportRun> collect_runs(const ReportInputs& in) {
  std::vector<ReportRun> runs;
  std::set<int> seen;
  for (std::size_t k = 0; k < in.results.size(); ++k) {
    const SchemeResult& s = in.results[k];
    ReportRun r;
    r.j = &s.result;
    r.file = s.file;
    r.who = s.file.empty() ? "result " + std::to_string(k + 1) : s.file.string();
    const json* m = lookup(s.result, "parameters.heterogeneity.weibull_m");
    if (!m || !m->is_number()) throw InputError(r.who + ": parameters.heterogeneity.weibull_m", "missing or not a number");
    r.m = m->get<double>();
    r.scheme = s.scheme;
    if (r.scheme == 0)
      for (int n = 1; n <= kPaperSchemes; ++n)
        if (scheme_shape(n) == r.m) r.scheme = n;
    if (r.scheme < 1 || r.scheme > kPaperSchemes)
      throw InputError(r.who + ": parameters.heterogeneity.weibull_m",
                       "m = " + format_number(r.m, "%g") + " is none of the paper's schemes (" + paper_shape_list() + ")");
    if (!seen.insert(r.scheme).second)
      throw InputError(r.who, "a second result for scheme " + std::to_string(r.scheme));
    r.who = "scheme " + std::to_string(r.scheme) + " result (" + r.who + ")";
    runs.push_back(r);
  }
  std::sort(runs.begin(), runs.end(), [](const ReportRun& a, const ReportRun& b) { return a.scheme < b.scheme; });
  return runs;
}

}  // namespace rocksph
