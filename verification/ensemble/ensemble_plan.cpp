#include "verification/ensemble/ensemble_plan.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

#include "verification/documents/config.hpp"
#include "verification/documents/format.hpp"
#include "verification/checks/paper.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/ensemble/runner.hpp"

namespace rocksph {

namespace {

namespace fs = std::filesystem;

// "a,b,c" -> {"a","b","c"}, spaces around entries allowed; an empty entry is an error.
std::vector<std::string> split_list(const std::string& text, const char* option) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    std::size_t comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    item = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    if (item.empty())
      throw InputError(option, "empty entry in \"" + text + "\" (expected a comma-separated list, e.g. 1,2,3)");
    out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// The first dotted key whose value differs between two parameter documents ("" when equal).
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b, const std::string& prefix) {
  if (a.is_object() && b.is_object()) {
    for (const auto& [k, v] : b.items()) {
      auto it = a.find(k);
      if (it == a.end()) return prefix + k + " is missing";
      std::string d = first_difference(*it, v, prefix + k + ".");
      if (!d.empty()) return d;
    }
    for (const auto& [k, v] : a.items())
      if (!b.contains(k)) return prefix + k + " is not planned";
    return "";
  }
  if (a == b) return "";
  std::string key = prefix.empty() ? "parameters" : prefix.substr(0, prefix.size() - 1);
  return key + " is " + a.dump() + ", planned " + b.dump();
}

}  // namespace

// ------------------------------------------------------------------------------------ the plan
std::vector<EnsembleScheme> parse_scheme_list(const std::string& text) {
  std::vector<EnsembleScheme> out;
  for (const auto& item : split_list(text, "--schemes")) {
    int n = 0;
    auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), n);
    if (ec != std::errc{} || ptr != item.data() + item.size() || n < 1 || n > kPaperSchemes)
      throw InputError("--schemes", "scheme \"" + item + "\": must be 1, 2, 3 or 4 (m = " + paper_shape_list() + ")");
    out.push_back({"scheme" + std::to_string(n), n, scheme_shape(n)});
  }
  return out;
}

std::vector<EnsembleScheme> parse_shape_list(const std::string& text) {
  std::vector<EnsembleScheme> out;
  for (const auto& item : split_list(text, "--shapes")) {
    double m = 0;
    auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), m);
    if (ec != std::errc{} || ptr != item.data() + item.size() || !std::isfinite(m) || m <= 0 || m > 100)
      throw InputError("--shapes", "shape \"" + item + "\": must be a number in (0, 100]");
    out.push_back({"m" + short_number(m), 0, m});
  }
  return out;
}

std::vector<std::uint64_t> parse_seed_list(const std::string& text) {
  std::vector<std::uint64_t> out;
  for (const auto& item : split_list(text, "--seed-list")) {
    std::uint64_t v = 0;
    auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.front() < '0' || item.front() > '9' || ec != std::errc{} || ptr != item.data() + item.size())
      throw InputError("--seed-list", "seed \"" + item + "\": must be an integer in [0, 2^64)");
    out.push_back(v);
  }
  return out;
}

std::vector<std::uint64_t> seeds_up_to(long n) {
  if (n < 1) throw InputError("--seeds", "must be >= 1 (seeds 1..N), not " + std::to_string(n));
  if (n > 100000) throw InputError("--seeds", "must be <= 100000, not " + std::to_string(n));
  std::vector<std::uint64_t> out;
  for (long k = 1; k <= n; ++k) out.push_back(static_cast<std::uint64_t>(k));
  return out;
}

EnsemblePlan plan_ensemble(const RunParams& base, std::vector<EnsembleScheme> schemes,
                           std::vector<std::uint64_t> seeds) {
  if (schemes.empty()) throw InputError("--schemes", "no schemes given");
  if (seeds.empty()) throw InputError("--seeds", "no seeds given");
  if (base.heterogeneity.uniform_cohesion > 0)
    throw InputError("heterogeneity.uniform_cohesion",
                     "an ensemble varies the Weibull cohesion field; a uniform cohesion makes every seed the same");
  std::stable_sort(schemes.begin(), schemes.end(), [](const auto& a, const auto& b) { return a.m < b.m; });
  for (std::size_t k = 1; k < schemes.size(); ++k)
    if (schemes[k].m == schemes[k - 1].m)
      throw InputError(schemes[k].scheme ? "--schemes" : "--shapes",
                       "m = " + short_number(schemes[k].m) + " given twice (" + schemes[k - 1].label + ", " +
                           schemes[k].label + ")");
  std::sort(seeds.begin(), seeds.end());
  for (std::size_t k = 1; k < seeds.size(); ++k)
    if (seeds[k] == seeds[k - 1])
      throw InputError("--seed-list", "seed " + std::to_string(seeds[k]) + " given twice");

  EnsemblePlan plan;
  plan.base = base;
  plan.schemes = std::move(schemes);
  plan.seeds = std::move(seeds);
  for (std::size_t s = 0; s < plan.schemes.size(); ++s) {
    for (std::uint64_t seed : plan.seeds) {
      EnsembleRun run;
      run.scheme_index = s;
      run.seed = seed;
      run.dir = plan.schemes[s].label + "/seed" + std::to_string(seed);
      run.params = plan.schemes[s].scheme ? scheme_params(plan.schemes[s].scheme, base) : shape_params(plan.schemes[s].m, base);
      run.params.heterogeneity.seed = seed;
      try {
        validate(run.params);
      } catch (const InputError& e) {
        if (e.field == "heterogeneity.weibull_m")
          throw e.refiled(plan.schemes[s].scheme ? "--schemes" : "--shapes");
        throw;
      }
      plan.runs.push_back(std::move(run));
    }
  }
  return plan;
}

// ------------------------------------------------------------------------------------ resume
ExistingRun check_existing_run(const fs::path& result_json, const RunParams& planned) {
  std::error_code ec;
  if (!fs::exists(result_json, ec)) return {false, "missing", {}};
  nlohmann::json r;
  try {
    r = read_result(result_json);
  } catch (const std::exception& e) {
    return {false, std::string("unreadable: ") + e.what(), {}};
  }
  RunParams found;
  try {
    found = params_from_json(r.at("parameters"));
  } catch (const std::exception& e) {
    return {false, std::string("unreadable parameters: ") + e.what(), {}};
  }
  if (!params_equal(found, planned)) {
    std::string d = first_difference(params_to_json(found), params_to_json(planned), "");
    return {false, "parameters differ: " + (d.empty() ? std::string("(field-by-field)") : d), {}};
  }
  return {true, "complete", std::move(r)};
}

std::vector<std::size_t> runs_to_do(const EnsemblePlan& plan, const fs::path& out, std::vector<std::string>* reasons) {
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const auto& run = plan.runs[i];
    ExistingRun e = check_existing_run(out / run.dir / "result.json", run.params);
    if (e.keep) continue;
    todo.push_back(i);
    if (reasons && e.reason != "missing") reasons->push_back(run.dir + ": " + e.reason);
  }
  return todo;
}

// ------------------------------------------------------------------------------------ the to-do list

std::vector<EnsembleTodo> ensemble_todo(const EnsemblePlan& plan, const fs::path& out,
                                        std::vector<std::string>* redo_reasons) {
  std::vector<EnsembleTodo> todo;
  for (std::size_t i : runs_to_do(plan, out, redo_reasons)) {
    const auto& r = plan.runs[i];
    todo.push_back({i, r.dir, r.params, particle_count(r.params) * r.params.numerics.steps});
  }
  return todo;
}

std::string todo_to_text(const std::vector<EnsembleTodo>& todo) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& t : todo) a.push_back({{"run", t.run}, {"dir", t.dir}, {"params", params_to_json(t.params)}});
  return a.dump();
}

std::vector<EnsembleTodo> todo_from_text(const std::string& text) {
  std::vector<EnsembleTodo> out;
  for (const auto& e : nlohmann::json::parse(text)) {
    EnsembleTodo t;
    t.run = e.at("run").get<std::size_t>();
    t.dir = e.at("dir").get<std::string>();
    t.params = params_from_json(e.at("params"));
    t.work = particle_count(t.params) * t.params.numerics.steps;
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace rocksph
