#pragma once
// Weibull-seed ensembles (issue 6): the paper ran one cohesion field; AE counts move by about +-30%
// between fields, so its trends (SPEC.md §9) are judged here over many seeds, with confidence.
//
// An ensemble is every (scheme, seed) pair of a list of Weibull shapes and a list of seeds. Each run
// writes its ordinary run files (result.json last, atomically) under DIR/<scheme>/seed<N>/, so that
// one can be re-made alone with `rocksph run --config` of its parameters block. DIR/ensemble.json
// (schema rocksph.ensemble/1) holds, per scheme and summary metric, n, mean, sd, min, max, the 95%
// t-interval of the mean and the per-seed values; the mean/sd/min/max sigma_a-eps_a curve; and per
// trend the paired comparison of consecutive schemes over the same seeds with a verdict. It is a
// function of the result.json files' summaries, curves and final states only (no timings, dates or
// hosts), so it has the same bytes whatever the job count, MPI or local, fresh or resumed.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/params.hpp"
#include "verification/paper.hpp"

namespace rocksph {

inline constexpr const char* ensemble_schema = "rocksph.ensemble/1";

// ------------------------------------------------------------------------------------ the plan
struct EnsembleScheme {
  std::string label;  // the folder under DIR: "scheme2" (from --schemes) or "m2.5" (from --shapes)
  int scheme = 0;     // the paper's scheme 1..4; 0 when given as a shape
  double m = 0;       // Weibull shape
};

struct EnsembleRun {
  std::size_t scheme_index = 0;  // into EnsemblePlan::schemes
  std::uint64_t seed = 0;
  std::string dir;               // relative to DIR, e.g. "scheme2/seed7"
  RunParams params;              // the base with this shape and seed; validated
};

struct EnsemblePlan {
  RunParams base;                       // the --config / --steps parameters (shape and seed vary)
  std::vector<EnsembleScheme> schemes;  // ascending m
  std::vector<std::uint64_t> seeds;     // ascending
  std::vector<EnsembleRun> runs;        // sorted by (m, seed): scheme-major
};

// "1,2,3,4" -> schemes; InputError("--schemes") naming a bad or repeated entry.
std::vector<EnsembleScheme> parse_scheme_list(const std::string& text);
// "2.5,3" -> shapes labelled m2.5, m3; InputError("--shapes").
std::vector<EnsembleScheme> parse_shape_list(const std::string& text);
// "1,7,99" -> seeds; InputError("--seed-list").
std::vector<std::uint64_t> parse_seed_list(const std::string& text);
// 1..n; InputError("--seeds") unless n >= 1.
std::vector<std::uint64_t> seeds_up_to(long n);

// Sorts schemes by m and seeds ascending, refuses repeats, validates every run's parameters and
// refuses a uniform cohesion (every seed would be the same field). InputError naming the field.
EnsemblePlan plan_ensemble(const RunParams& base, std::vector<EnsembleScheme> schemes,
                           std::vector<std::uint64_t> seeds);

// ------------------------------------------------------------------------------------ resume
// Whether DIR/<run>/result.json may be kept: it reads back complete (read_result) and its parameters
// block equals the planned parameters. reason says why not ("missing", "unreadable: ...",
// "parameters differ: numerics.steps is 200, planned 300").
struct ExistingRun {
  bool keep = false;
  std::string reason;
  nlohmann::json result;  // the document read back, when keep (so that it is parsed once)
};
ExistingRun check_existing_run(const std::filesystem::path& result_json, const RunParams& planned);

// Indices into plan.runs of the runs to (re)do, in plan order. reasons (optional): one line per run
// to redo that had a result.json ("scheme1/seed3: parameters differ: ...").
std::vector<std::size_t> runs_to_do(const EnsemblePlan& plan, const std::filesystem::path& out,
                                    std::vector<std::string>* reasons = nullptr);

// ------------------------------------------------------------------------------------ statistics
struct SampleStats {
  std::size_t n = 0;
  double mean = std::numeric_limits<double>::quiet_NaN();
  double sd = std::numeric_limits<double>::quiet_NaN();  // sample (n - 1); NaN when n < 2
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
  double t = std::numeric_limits<double>::quiet_NaN();   // gsl_cdf_tdist_Pinv(0.975, n - 1)
  double ci_lo = std::numeric_limits<double>::quiet_NaN();  // mean -+ t sd / sqrt(n); NaN when n < 2
  double ci_hi = std::numeric_limits<double>::quiet_NaN();
};
SampleStats sample_stats(const std::vector<double>& x);

// One-sided sign test: P(K >= holds) for K ~ Binomial(n, 1/2) (GSL); 1 when holds = 0 or n = 0.
double sign_test_p(int holds, int n);

enum class Verdict { robust, on_average_only, not_reproduced };
// "robust", "on average only", "not reproduced".
const char* verdict_name(Verdict v);
// direction +1: the trend says the difference is positive (rises), -1: negative (falls).
// robust: the 95% interval excludes zero on the trend's side; on average only: the mean is on that
// side but the interval includes zero (or there is no interval, n = 1); else not reproduced.
Verdict judge(const SampleStats& difference, int direction);

struct Comparison {
  int n = 0;      // paired seeds
  int holds = 0;  // seeds where the difference is strictly on the trend's side
  int ties = 0;   // seeds with difference exactly 0 (left out of the sign test)
  SampleStats difference;
  double sign_p = 1;  // sign test on n - ties seeds
  Verdict verdict = Verdict::not_reproduced;
};
// Differences to[i] - from[i] over the same seeds (equal lengths).
Comparison paired_comparison(const std::vector<double>& from, const std::vector<double>& to, int direction);
// Differences d[i] as given (e.g. the strain of the max AE rate minus the peak strain).
Comparison one_sample_comparison(const std::vector<double>& d, int direction);

// ------------------------------------------------------------------------------------ metrics
// The per-run numbers summarised per scheme: result.json's summary keys plus a few derived ones.
struct MetricInfo {
  const char* name;
  const char* what;
};
const std::vector<MetricInfo>& ensemble_metrics();

struct RunMetrics {
  std::vector<double> values;  // in ensemble_metrics() order
  std::vector<double> strain;  // the sigma_a-eps_a curve
  std::vector<double> stress_MPa;
  std::string fingerprint;
};
// From a result.json document (as read_result returns it).
RunMetrics run_metrics(const nlohmann::json& result);

// The paper's trends (SPEC.md §9). across_schemes: a paired comparison of consecutive schemes on
// `metric`; otherwise per scheme, one-sample on metric (the max AE rate comes after the peak).
using TrendInfo = PaperTrend;
const std::vector<TrendInfo>& ensemble_trends();

// The ensemble document. per_run[i] belongs to plan.runs[i]. Throws std::runtime_error when the
// curves of one scheme are not sampled on the same strain grid.
nlohmann::ordered_json ensemble_json(const EnsemblePlan& plan, const std::vector<RunMetrics>& per_run);
// Small objects and every array of numbers on one line; ends with a newline.
std::string ensemble_json_text(const nlohmann::ordered_json& ensemble);

// ------------------------------------------------------------------------------------ running
// The runs left to do, as every rank needs them (rank 0 decides, the others receive the text).
struct EnsembleTodo {
  std::size_t run = 0;  // index into EnsemblePlan::runs
  std::string dir;      // relative to DIR
  RunParams params;
  long work = 0;        // particles x steps
};
std::vector<EnsembleTodo> ensemble_todo(const EnsemblePlan& plan, const std::filesystem::path& out,
                                        std::vector<std::string>* redo_reasons = nullptr);
std::string todo_to_text(const std::vector<EnsembleTodo>& todo);
std::vector<EnsembleTodo> todo_from_text(const std::string& text);

// How the runs of one process are spread and where their files go. Locally: rank 0 of 1. Under MPI
// (verification/cli/cmd_ensemble.cpp) each rank takes the to-do entries k with k % size == rank;
// ranks > 0 hand each finished run's files, packed as one string, to `send` (to rank 0); rank 0
// polls `receive` for them and writes every file. Both are called from the calling thread only.
struct EnsembleTransport {
  int rank = 0, size = 1;
  std::function<void(const std::string&)> send;
  std::function<std::optional<std::string>()> receive;
};

struct EnsembleExecution {
  int jobs = 1;                     // worker threads on this rank
  int threads = 1;                  // OpenMP threads per run
  nlohmann::json provenance;        // of this process (provenance()); "threads" is set per run
  std::string host;                 // recorded in each result.json's provenance.ensemble_run
  std::function<void(const std::string&)> say;  // progress lines (rank 0; may be empty)
  int progress_every_s = 5;         // between progress lines while no run finishes
};

// Runs this rank's share of `todo`, each with run_specimen(params, threads) on one of `jobs` worker
// threads, and (rank 0) writes DIR/<run>/{curve.csv, ae.csv, result.json} as results arrive, each
// atomically, result.json last. Returns, on rank 0, one entry per run done
// {dir, rank, host, wall_seconds}. The first error stops the workers and is rethrown.
// A test hook: ROCKSPH_ENSEMBLE_FAIL_RANK=R makes rank R's first run fail.
nlohmann::json execute_ensemble(const std::vector<EnsembleTodo>& todo, const std::filesystem::path& out,
                                const EnsembleExecution& exec, const EnsembleTransport& transport = {});

// Reads back every run's result.json (each must be complete with the planned parameters), writes
// DIR/ensemble.json and returns its text. hashes (optional): {dir: sha256 of result.json}.
std::string write_ensemble_json(const EnsemblePlan& plan, const std::filesystem::path& out,
                                nlohmann::json* hashes = nullptr);

// gethostname(), "unknown" when it fails.
std::string host_name();

// DIR/provenance.json: `provenance` with an "ensemble" block: mode ("local" or "mpi"), ranks,
// jobs_per_rank, threads_per_run, hosts, runs, kept, done_now, wall_seconds, particle_steps_done_now,
// particle_steps_per_second, done (from execute_ensemble), ensemble_json_sha256, result_json_sha256,
// and history: the timings of the earlier invocations on DIR, from the provenance.json it replaces.
struct EnsembleRecord {
  std::string mode = "local";
  int ranks = 1, jobs = 1, threads = 1;
  std::size_t runs = 0, done_now = 0;
  long work_done = 0;       // particle-steps of the runs done now
  double wall_seconds = 0;
  nlohmann::json done = nlohmann::json::array();
};
void write_ensemble_provenance(const std::filesystem::path& out, const nlohmann::json& provenance,
                               const EnsembleRecord& record, const std::string& ensemble_text,
                               const nlohmann::json& hashes);

// The local ensemble in one call (for `rocksph reproduce`): resume, run the rest on `jobs` threads,
// write ensemble.json and provenance.json (the provenance plus an "ensemble" block of timings).
// Returns ensemble.json's document.
nlohmann::json run_local_ensemble(const EnsemblePlan& plan, const std::filesystem::path& out, int jobs,
                                  const nlohmann::json& provenance,
                                  const std::function<void(const std::string&)>& say = {});

}  // namespace rocksph
