#include "verification/gate/gate_run.hpp"

#include <algorithm>

#include "solver/parameter_table.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/documents/config.hpp"
#include "verification/documents/json.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/documents/result_io.hpp"

namespace rocksph {

namespace {

namespace fs = std::filesystem;

// The golden must be of the reference parameters (this build's defaults, or --base over them): the
// change under test is what --config (or the code) adds, never a stale golden.
void refuse_stale_golden(const RunParams& reference, const GoldenEnsemble& golden) {
  const std::vector<ParamChange> stale = params_diff(reference, golden.base);
  if (!stale.empty())
    throw InputError("golden.base_parameters." + stale.front().parameter->field(),
                     "the golden ensemble was blessed with other parameters (" + stale.front().text() +
                         " against the reference); bless it again (rocksph bless --ensemble) or pass the change "
                         "with --config");
}

// The parameters the gate sets per run itself.
void refuse_per_run_parameters(const std::vector<ParamChange>& changed) {
  for (const auto& d : changed) {
    const std::string field = d.parameter->field();
    if (field == "heterogeneity.weibull_m" || field == "heterogeneity.seed" || field == "heterogeneity.uniform_cohesion")
      throw InputError("--config", d.text() + ": the gate sets the shape and the seed of each run itself");
  }
}

std::vector<std::size_t> chosen_schemes(const GateRequest& r, const GoldenEnsemble& golden) {
  std::vector<std::size_t> out;
  for (const auto& w : parse_scheme_list(r.schemes.empty() ? "1,2,3,4" : r.schemes)) {
    auto it = std::find(golden.schemes.begin(), golden.schemes.end(), w.scheme);
    if (it == golden.schemes.end()) {
      if (r.schemes.empty()) continue;
      throw InputError("--schemes", "scheme " + std::to_string(w.scheme) + " is not in the golden ensemble");
    }
    out.push_back(static_cast<std::size_t>(it - golden.schemes.begin()));
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::size_t> planned_looks(const GateRequest& r, const GoldenEnsemble& golden) {
  const long have = static_cast<long>(golden.seeds.size());
  const std::string seeds_text = std::to_string(have) + " seeds (" + std::to_string(golden.seeds.front()) + ".." +
                                 std::to_string(golden.seeds.back()) + ")";
  std::vector<std::size_t> looks;
  if (r.max_seeds) {
    if (r.seeds) throw InputError("--seeds", "give --seeds N (fixed) or --max-seeds N (sequential), not both");
    if (r.seeds_per_look < 2) throw InputError("--seeds-per-look", "must be >= 2 (a paired test needs two seeds)");
    if (*r.max_seeds < r.seeds_per_look)
      throw InputError("--max-seeds", "must be >= --seeds-per-look (" + std::to_string(r.seeds_per_look) + ")");
    if (*r.max_seeds > have)
      throw InputError("--max-seeds", "the golden ensemble has " + seeds_text + ", not " + std::to_string(*r.max_seeds));
    for (long n = r.seeds_per_look; n < *r.max_seeds; n += r.seeds_per_look) looks.push_back(static_cast<std::size_t>(n));
    looks.push_back(static_cast<std::size_t>(*r.max_seeds));
  } else {
    const long n = r.seeds.value_or(std::min<long>(16, have));
    if (n < 2) throw InputError("--seeds", "must be >= 2 (a paired test needs two seeds), not " + std::to_string(n));
    if (n > have) throw InputError("--seeds", "the golden ensemble has " + seeds_text + ", not " + std::to_string(n));
    looks.push_back(static_cast<std::size_t>(n));
  }
  return looks;
}

}  // namespace

// A margins file of one's own judges at least every metric the reviewed margins judge: a file without one stopped judging it, 24 cells instead of 28, and said
// nothing (issue 24). It may judge more.
void check_margins_cover_the_reviewed(const GateSettings& settings, const fs::path& margins_file, const fs::path& reviewed) {
  std::error_code ec;
  if (reviewed.empty() || !fs::exists(reviewed, ec) || fs::equivalent(reviewed, margins_file, ec)) return;
  const GateSettings r = gate_settings_from_json(read_json_file(reviewed, "the reviewed margins"));
  for (const GateMargin& m : r.margins)
    if (std::none_of(settings.margins.begin(), settings.margins.end(), [&](const GateMargin& g) { return g.metric == m.metric; }))
      throw InputError("--margins", margins_file.string() + " has no margin for \"" + m.metric + "\", which the reviewed margins (" +
                                        reviewed.string() + ") judge: a gate judges every reviewed metric");
}

GateReference read_gate_reference(const fs::path& golden_file, const fs::path& margins_file, const std::string& base_file,
                                  const fs::path& reviewed_margins_file) {
  GateReference g;
  g.golden_file = golden_file;
  g.margins_file = margins_file;
  g.settings = read_document(margins_file.string(), "--margins",
                             [&] { return gate_settings_from_json(read_json_file(margins_file, "--margins")); });
  check_margins_cover_the_reviewed(g.settings, margins_file, reviewed_margins_file);
  g.golden = read_document(golden_file.string(), "--golden",
                           [&] { return golden_ensemble_from_json(read_json_file(golden_file, "--golden")); });
  check_margins_against_golden(g.settings, g.golden);
  g.reference = base_file.empty() ? RunParams{} : params_from_json(read_json_file(base_file, "--base"));
  refuse_stale_golden(g.reference, g.golden);
  return g;
}

GateSetup gate_setup(const GateRequest& r) {
  GateSetup s;
  static_cast<GateReference&>(s) = read_gate_reference(r.golden_file, r.margins_file, r.base_file, r.reviewed_margins_file);
  const RunParams& reference = s.reference;
  s.candidate = r.change_file.empty() ? reference : read_params(read_json_file(r.change_file, "--config"), reference);
  validate(s.candidate);  // the change over the reference: the parameters every run of the gate gets
  s.changed = params_diff(s.golden.base, s.candidate);
  refuse_per_run_parameters(s.changed);
  s.scheme_index = chosen_schemes(r, s.golden);
  s.looks = planned_looks(r, s.golden);
  s.golden_info = {{"file", s.golden_file.string()},
                   {"sha256", sha256_file(s.golden_file)},
                   {"seeds", s.golden.seeds.size()},
                   {"blessed_utc", s.golden.blessed_utc},
                   {"reason", s.golden.reason}};
  return s;
}

EnsemblePlan gate_look_plan(const GateSetup& s, std::size_t look) {
  std::vector<EnsembleScheme> schemes;
  for (std::size_t si : s.scheme_index) schemes.push_back(parse_scheme_list(std::to_string(s.golden.schemes[si])).front());
  const auto n = static_cast<long>(s.looks.at(look));
  return plan_ensemble(s.candidate, schemes, std::vector<std::uint64_t>(s.golden.seeds.begin(), s.golden.seeds.begin() + n));
}

double gate_look_alpha(const GateSetup& s, std::size_t look) {
  std::vector<double> fractions;
  for (std::size_t n : s.looks) fractions.push_back(static_cast<double>(n) / static_cast<double>(s.looks.back()));
  return obrien_fleming_levels(s.settings.alpha, fractions).at(look);
}

GateLook judge_gate_look(const GateSetup& s, std::size_t look, const EnsemblePlan& plan, const fs::path& runs,
                         std::vector<std::vector<EnsembleMember>>& members) {
  const std::size_t n = plan.seeds.size();
  members.assign(s.scheme_index.size(), {});
  std::vector<SchemeSample> samples;
  for (std::size_t k = 0; k < s.scheme_index.size(); ++k) {
    for (std::size_t i = 0; i < n; ++i)
      members[k].push_back(member_of_result(read_result(runs / plan.runs[k * n + i].dir / "result.json")));
    const std::size_t si = s.scheme_index[k];
    SchemeSample sample;
    sample.scheme = s.golden.schemes[si];
    for (std::size_t i = 0; i < n; ++i) {
      sample.reference.push_back(&s.golden.members[si][i]);
      sample.candidate.push_back(&members[k][i]);
    }
    for (std::size_t m = 0; m < metric_table().size(); ++m) sample.scale.push_back(golden_mean(s.golden, si, m));
    samples.push_back(std::move(sample));
  }
  return judge_gate(samples, s.settings, gate_look_alpha(s, look));
}

bool gate_goes_on(const GateSetup& s, std::size_t look, const GateLook& judged) {
  return look + 1 < s.looks.size() && judged.overall == CellVerdict::inconclusive;
}

GateRecord gate_record(const GateRequest& r, const GateSetup& s, std::vector<GateLook> looks) {
  if (looks.empty()) throw std::invalid_argument("gate_record: no look was judged");
  GateRecord rec;
  rec.looks = std::move(looks);
  rec.final_look = rec.looks.back();
  rec.looks_planned = s.looks.size();
  rec.settings = s.settings;
  rec.expect_changed = r.expect_changed;
  rec.exit_status = gate_exit_status(rec.final_look.overall, rec.expect_changed);
  rec.change = r.change_file;
  for (const auto& c : s.changed) rec.changed_parameters.push_back(c.text());
  rec.golden = s.golden_info;
  rec.margins_file = s.margins_file.string();
  return rec;
}

void write_gate_documents(const GateRecord& rec, const nlohmann::json& provenance, const fs::path& out) {
  nlohmann::ordered_json doc = gate_json(rec);
  doc["provenance"] = nlohmann::ordered_json::parse(provenance.dump());
  write_file_atomic(out / "gate.json", doc.dump(2) + "\n");
  write_file_atomic(out / "gate.md", gate_markdown(rec));
  write_file_atomic(out / "gate.junit.xml", gate_junit(rec));
}

}  // namespace rocksph
