#pragma once
// The plan of an ensemble: every (scheme, seed) pair of a list of Weibull shapes and a list of seeds,
// each run's folder under DIR and its parameters; and resume: which runs DIR already holds complete.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/params.hpp"

namespace rocksph {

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

// ------------------------------------------------------------------------------------ the to-do list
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

}  // namespace rocksph
