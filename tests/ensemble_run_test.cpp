// rocksph ensemble's work as a library (verification/ensemble/ensemble_run.hpp) on one local rank:
// the runs, the documents and the resume; and the to-do list's sharing over the ranks
// (verification/ensemble/ranks.hpp), here with a stand-in for MPI that plays rank 1 of 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "verification/ensemble/ensemble_plan.hpp"
#include "verification/ensemble/ensemble_run.hpp"
#include "verification/ensemble/ranks.hpp"
#include "refused_field.hpp"
#include "small_specimen.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

class EnsembleRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rocksph_ensemble_run." + std::to_string(::getpid()));
    fs::remove_all(dir_);
    job_.out = dir_ / "out";
    job_.jobs = 2;
    job_.say = [this](const std::string& line) { lines_.push_back(line); };
  }
  void TearDown() override { fs::remove_all(dir_); }
  static EnsemblePlan plan() {
    RunParams base = small_specimen(1);
    base.numerics.steps = 60;
    return plan_ensemble(base, parse_scheme_list("1,4"), {1, 2});
  }
  fs::path dir_;
  EnsembleJob job_;
  std::vector<std::string> lines_;
};

TEST_F(EnsembleRun, RunsEveryRunWritesTheDocumentsAndAResumeRunsNothing) {
  Ranks local;
  const std::optional<EnsembleDone> done = run_ensemble(plan, job_, local);
  ASSERT_TRUE(done);
  EXPECT_EQ(done->record.runs, 4u);
  EXPECT_EQ(done->record.done_now, 4u);
  EXPECT_EQ(done->record.mode, "local");
  for (const auto& r : done->plan.runs) EXPECT_TRUE(fs::is_regular_file(job_.out / r.dir / "result.json")) << r.dir;
  EXPECT_EQ(json::parse(std::ifstream(job_.out / "ensemble.json")), done->document);
  EXPECT_TRUE(fs::is_regular_file(job_.out / "provenance.json"));
  ASSERT_FALSE(lines_.empty());
  EXPECT_NE(lines_.front().find("2 schemes x 2 seeds = 4 runs of 288 particles x 60 steps; 0 complete, 4 to do on 2 job(s)"),
            std::string::npos)
      << lines_.front();

  const std::optional<EnsembleDone> again = run_ensemble(plan, job_, local);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->record.done_now, 0u);
  EXPECT_EQ(again->document, done->document);  // ensemble.json is the statistics only: the same
}

TEST_F(EnsembleRun, ThePlansAndTheOptionsErrorsAreThrownByFieldBeforeAnyRun) {
  Ranks local;
  EXPECT_EQ(refused_field([&] { run_ensemble([]() -> EnsemblePlan { throw InputError("--seeds", "bad"); }, job_, local); }),
            "--seeds");
  EXPECT_FALSE(fs::exists(job_.out));
  job_.jobs = 0;
  EXPECT_EQ(refused_field([&] { run_ensemble(plan, job_, local); }), "--jobs");
  job_.jobs = 1;
  std::ofstream(dir_.string() + ".file") << "x";  // a file where the folder should be
  job_.out = dir_.string() + ".file";
  EXPECT_EQ(refused_field([&] { run_ensemble(plan, job_, local); }), "--out");
  fs::remove(dir_.string() + ".file");
}

// Rank 1 of 2 under a stand-in for MPI: rank 0's broadcasts are what `status` and `message` hold.
class RankOne : public Ranks {
 public:
  int status = 0;
  std::string message;
  bool active() const override { return true; }
  int rank() const override { return 1; }
  int size() const override { return 2; }
  void broadcast(std::string& s) override { s = message; }
  void broadcast(int& v) override { v = status; }
};

TEST(Ranks, EveryRankGetsRankZerosToDoListAndAnErrorIsRankZerosAlone) {
  const EnsemblePlan p = plan_ensemble(small_specimen(1), parse_scheme_list("4"), {1, 2, 3});
  const fs::path nowhere = fs::temp_directory_path() / ("rocksph_ranks_none." + std::to_string(::getpid()));
  const std::vector<EnsembleTodo> todo = ensemble_todo(p, nowhere);
  ASSERT_EQ(todo.size(), 3u);

  Ranks local;  // rank 0 of 1: the plan's list itself; its error rethrown as it was
  const auto mine = share_todo(local, [&] { return todo; });
  ASSERT_TRUE(mine);
  EXPECT_EQ(todo_to_text(*mine), todo_to_text(todo));
  EXPECT_EQ(refused_field([&] { share_todo(local, []() -> std::vector<EnsembleTodo> { throw InputError("--out", "x"); }); }),
            "--out");
  EXPECT_THROW(share_todo(local, []() -> std::vector<EnsembleTodo> { throw std::runtime_error("x"); }), std::runtime_error);

  RankOne other;  // rank 1 never plans: it reads rank 0's list, and ends quietly on rank 0's error
  other.message = todo_to_text(todo);
  bool planned = false;
  const auto theirs = share_todo(other, [&] { planned = true; return std::vector<EnsembleTodo>{}; });
  EXPECT_FALSE(planned);
  ASSERT_TRUE(theirs);
  ASSERT_EQ(theirs->size(), 3u);
  EXPECT_EQ(todo_to_text(*theirs), todo_to_text(todo));
  other.status = 2;
  EXPECT_FALSE(share_todo(other, [] { return std::vector<EnsembleTodo>{}; }));

  EXPECT_GE(default_jobs(local), 1);
  EXPECT_EQ(default_jobs(other), 1);  // one job per MPI rank
  const EnsembleTransport t = transport_of(other);
  EXPECT_EQ(t.rank, 1);
  EXPECT_EQ(t.size, 2);
}

}  // namespace
}  // namespace rocksph
