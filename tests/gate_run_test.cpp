// One gate run as a library (verification/gate/gate_run.hpp): its setup from files on disk, the
// looks it plans, the change it names, what it refuses (each refusal by option or field), and the
// record of a run judged from run folders; and the whole gate, its runs and documents, on one local
// rank (run_gate, gate_looks.hpp). The golden here is three small runs of scheme 4.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "solver/parameter_table.hpp"
#include "solver/run.hpp"
#include "verification/checks/paper.hpp"
#include "verification/documents/config.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/gate/gate_looks.hpp"
#include "verification/gate/gate_run.hpp"
#include "refused_field.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

RunParams small() {
  RunParams p;
  p.geometry.width = 0.012;
  p.geometry.height = 0.024;
  p.numerics.steps = 120;
  p.loading.platen_velocity = 2.0;
  return p;
}

class GateRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rocksph_gate_run." + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    GoldenEnsemble g;
    g.base = small();
    g.schemes = {4};
    g.seeds = {1, 2, 3};
    g.reason = "test";
    g.members.emplace_back();
    for (auto s : g.seeds)
      g.members[0].push_back(member_of_result(result_to_json(run_specimen(seed_params(s), 1), json::object())));
    write("golden.json", golden_ensemble_json(g).dump());
    write("margins.json", R"({"schema": "rocksph.gate/1", "alpha": 0.05, "elastic": {"tolerance": 1e-4, "why": "t"},
      "margins": [{"metric": "peak_stress_MPa", "kind": "relative", "value": 0.02, "why": "t"},
                  {"metric": "ae_total", "kind": "relative", "value": 0.1, "why": "t"}]})");
    write("base.json", params_to_json(small()).dump());
    request_.golden_file = dir_ / "golden.json";
    request_.margins_file = dir_ / "margins.json";
    request_.base_file = (dir_ / "base.json").string();
  }
  void TearDown() override { fs::remove_all(dir_); }
  static RunParams seed_params(std::uint64_t seed) {
    RunParams p = scheme_params(4, small());
    p.heterogeneity.seed = seed;
    return p;
  }
  void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ / name) << text; }
  // The field of the InputError gate_setup throws, "" when it accepts the request.
  static std::string refused(const GateRequest& r) { return refused_field([&] { gate_setup(r); }); }
  fs::path dir_;
  GateRequest request_;
};

TEST_F(GateRun, TheBuildItselfIsNoChangeAndPlansOneLookOfAllSeeds) {
  const GateSetup s = gate_setup(request_);
  EXPECT_TRUE(s.changed.empty());
  EXPECT_EQ(s.looks, std::vector<std::size_t>{3});
  EXPECT_EQ(s.scheme_index, std::vector<std::size_t>{0});
  const EnsemblePlan plan = gate_look_plan(s, 0);
  ASSERT_EQ(plan.runs.size(), 3u);
  EXPECT_TRUE(params_diff(plan.runs[2].params, seed_params(3)).empty());
  EXPECT_EQ(gate_look_alpha(s, 0), 0.05);
}

TEST_F(GateRun, SequentialLooksAddSeedsPerLookUpToTheCapAndSpendAlphaOverThem) {
  request_.max_seeds = 3;
  request_.seeds_per_look = 2;
  const GateSetup s = gate_setup(request_);
  EXPECT_EQ(s.looks, (std::vector<std::size_t>{2, 3}));
  // O'Brien-Fleming at the fractions 2/3 and 1: alpha(2/3) = 2 Q(1.959964 sqrt(3/2)) = 0.0163747.
  EXPECT_NEAR(gate_look_alpha(s, 0), 0.0163747, 1e-7);
  EXPECT_NEAR(gate_look_alpha(s, 0) + gate_look_alpha(s, 1), 0.05, 1e-15);
  GateLook open;
  open.overall = CellVerdict::inconclusive;
  EXPECT_TRUE(gate_goes_on(s, 0, open));
  EXPECT_FALSE(gate_goes_on(s, 1, open));  // no look left
  // A look that detected a change stops there, inconclusive cells or not: more seeds could only
  // un-detect it (issue 23).
  for (CellVerdict v : {CellVerdict::identical, CellVerdict::equivalent, CellVerdict::changed, CellVerdict::beyond_margin,
                        CellVerdict::shifted_within_margin}) {
    GateLook settled;
    settled.overall = v;
    EXPECT_FALSE(gate_goes_on(s, 0, settled)) << cell_verdict_name(v);
  }
}

TEST_F(GateRun, EveryTableKeyIsAChangeItNamesButThePerRunOnes) {
  std::set<std::string> not_runnable;
  for (const Parameter& e : parameter_table()) {
    // A valid value other than the reference's: the reference's own x 1.01 for a number, else the next.
    RunParams changed = small();
    const ParamValue ref = e.value(changed);
    ParamValue v = ref;
    if (e.kind() == ParamKind::number) v = std::get<double>(ref) * 1.01 + (std::get<double>(ref) == 0 ? 1e6 : 0);
    else if (e.kind() == ParamKind::integer) v = std::get<int>(ref) + 1;
    else if (e.kind() == ParamKind::boolean) v = !std::get<bool>(ref);
    else if (e.kind() == ParamKind::seed) v = std::get<std::uint64_t>(ref) + 1;
    else v = Choice{(std::get<Choice>(ref).index + 1) % static_cast<int>(e.names.size())};
    e.access.set(changed, v);
    try {
      validate(changed);
    } catch (const InputError&) {
      not_runnable.insert(e.field());  // e.g. a width that is no whole number of dx
      continue;
    }
    // The change file holds that one key only: every other comes from the reference (--base).
    json doc = json::object();
    doc[std::string(e.group)] = json::object();
    doc[std::string(e.group)][std::string(e.key)] = params_to_json(changed)[std::string(e.group)].value(std::string(e.key), json());
    if (doc[std::string(e.group)][std::string(e.key)].is_null()) {
      // left out at its default: write it from the value itself
      const std::string text = value_text(e, v);
      doc[std::string(e.group)][std::string(e.key)] = e.kind() == ParamKind::choice ? json(text) : json::parse(text);
    }
    write("change.json", doc.dump());
    GateRequest r = request_;
    r.change_file = (dir_ / "change.json").string();
    const std::string field = e.field();
    if (field == "heterogeneity.weibull_m" || field == "heterogeneity.seed" || field == "heterogeneity.uniform_cohesion") {
      EXPECT_EQ(refused(r), "--config") << field;
      continue;
    }
    const GateSetup s = gate_setup(r);
    ASSERT_EQ(s.changed.size(), 1u) << field;
    EXPECT_EQ(s.changed[0].parameter, &e);
  }
  EXPECT_EQ(not_runnable, (std::set<std::string>{"geometry.width", "geometry.height", "geometry.dx"}));
}

TEST_F(GateRun, AStaleGoldenIsRefusedNamingTheParameter) {
  request_.base_file.clear();  // the defaults: the golden's 120 steps are not the reference's 9000
  EXPECT_EQ(refused(request_), "golden.base_parameters.geometry.width");
}

TEST_F(GateRun, ImpossibleLooksAreRefusedByOption) {
  GateRequest r = request_;
  r.seeds = 4;
  EXPECT_EQ(refused(r), "--seeds");
  r = request_;
  r.seeds = 1;
  EXPECT_EQ(refused(r), "--seeds");
  r = request_;
  r.max_seeds = 3;
  r.seeds_per_look = 1;
  EXPECT_EQ(refused(r), "--seeds-per-look");
  r.seeds_per_look = 4;
  EXPECT_EQ(refused(r), "--max-seeds");
  r = request_;
  r.max_seeds = 3;
  r.seeds = 3;
  EXPECT_EQ(refused(r), "--seeds");
  r = request_;
  r.schemes = "1";
  EXPECT_EQ(refused(r), "--schemes");
}

TEST_F(GateRun, AMarginOnAMetricTheGoldenLacksIsRefused) {
  json g = read_json_file(dir_ / "golden.json", "golden");
  json& names = g["metrics"];
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == "ae_total") names.erase(i);
  for (auto& run : g["runs"]["scheme4"]) run["metrics"].erase("ae_total");
  write("golden.json", g.dump());
  EXPECT_EQ(refused(request_), "margins[1].metric");
}

// A margins file of one's own that lacks a metric of the reviewed margins would judge 24 cells
// instead of 28 without a word (issue 24): refused, naming the option. One that judges more is fine.
TEST_F(GateRun, MarginsLackingAReviewedMetricAreRefused) {
  write("reviewed.json", R"({"schema": "rocksph.gate/1", "alpha": 0.05, "elastic": {"tolerance": 1e-4, "why": "t"},
    "margins": [{"metric": "peak_stress_MPa", "kind": "relative", "value": 0.02, "why": "t"},
                {"metric": "ae_total", "kind": "relative", "value": 0.1, "why": "t"}]})");
  write("fewer.json", R"({"schema": "rocksph.gate/1", "alpha": 0.05, "elastic": {"tolerance": 1e-4, "why": "t"},
    "margins": [{"metric": "peak_stress_MPa", "kind": "relative", "value": 0.02, "why": "t"}]})");
  GateRequest r = request_;
  r.reviewed_margins_file = dir_ / "reviewed.json";
  EXPECT_EQ(refused(r), "");  // margins.json judges both
  r.margins_file = dir_ / "fewer.json";
  EXPECT_EQ(refused(r), "--margins");
  r.margins_file = r.reviewed_margins_file;  // the reviewed file itself
  EXPECT_EQ(refused(r), "");
}

TEST_F(GateRun, TheGoldenAgainstItselfIsIdenticalAndTheRecordSaysSo) {
  const GateSetup s = gate_setup(request_);
  const EnsemblePlan plan = gate_look_plan(s, 0);
  for (const auto& run : plan.runs) write_result(dir_ / "runs" / run.dir, run_specimen(run.params, 1), json::object());
  std::vector<std::vector<EnsembleMember>> members;
  const GateLook look = judge_gate_look(s, 0, plan, dir_ / "runs", members);
  EXPECT_TRUE(look.runs_identical);
  EXPECT_EQ(look.overall, CellVerdict::identical);
  EXPECT_EQ(look.cells.size(), 2u);
  const GateRecord rec = gate_record(request_, s, {look});
  EXPECT_EQ(rec.exit_status, 0);
  EXPECT_TRUE(rec.changed_parameters.empty());
  GateRequest expect_change = request_;
  expect_change.expect_changed = true;
  EXPECT_EQ(gate_record(expect_change, s, {look}).exit_status, 1);
  EXPECT_THROW(gate_record(request_, s, {}), std::invalid_argument);
}

// run_gate from the request to the documents, as `rocksph gate` does on one process: the build
// against its own golden runs is identical, every run is made once, and a second gate in the same
// folder runs nothing (the runs are kept) and says the same.
TEST_F(GateRun, RunGateRunsTheLookWritesTheDocumentsAndAResumedGateRunsNothing) {
  std::vector<std::string> lines;
  GateExecution exec;
  exec.out = dir_ / "out";
  exec.jobs = 2;
  exec.say = [&](const std::string& line) { lines.push_back(line); };
  Ranks local;
  const std::optional<GateRecord> first = run_gate([&] { return request_; }, exec, local);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->exit_status, 0);
  EXPECT_EQ(first->final_look.overall, CellVerdict::identical);
  EXPECT_EQ(first->looks.size(), 1u);
  EXPECT_EQ(first->runs_done, 3);
  EXPECT_EQ(first->runs_kept, 0);
  for (const char* f : {"gate.json", "gate.md", "gate.junit.xml"}) EXPECT_TRUE(fs::is_regular_file(exec.out / f)) << f;
  EXPECT_EQ(json::parse(std::ifstream(exec.out / "gate.json")).at("verdict"), "identical");
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.front().find("look 1 of 1: 1 schemes x 3 seeds, 0 runs complete, 3 to do on 2 job(s)"), std::string::npos)
      << lines.front();
  EXPECT_NE(lines.back().find("wrote"), std::string::npos) << lines.back();

  const std::optional<GateRecord> again = run_gate([&] { return request_; }, exec, local);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->runs_done, 0);
  EXPECT_EQ(again->runs_kept, 3);
  EXPECT_EQ(again->final_look.overall, CellVerdict::identical);
}

// The request's and the options' errors are thrown by field before any run or folder is made.
TEST_F(GateRun, RunGateRefusesABadRequestBeforeAnyRun) {
  GateExecution exec;
  exec.out = dir_ / "never";
  Ranks local;
  EXPECT_EQ(refused_field([&] { run_gate([] () -> GateRequest { throw InputError("--expect", "bad"); }, exec, local); }),
            "--expect");
  exec.jobs = 0;
  EXPECT_EQ(refused_field([&] { run_gate([&] { return request_; }, exec, local); }), "--jobs");
  exec.jobs = 1;
  GateRequest stale = request_;
  stale.base_file.clear();  // the golden was blessed over base.json: stale against the defaults
  EXPECT_NE(refused_field([&] { run_gate([&] { return stale; }, exec, local); }), "");
  EXPECT_FALSE(fs::exists(exec.out));
}

}  // namespace
}  // namespace rocksph
