#pragma once
// What `rocksph bless` decides about the scheme goldens, apart from running the schemes: who may
// bless (a person, with a reason: never under CI), each run's result as its golden, what changed
// against the golden it replaces (said to the person blessing; never a refusal), and the writes,
// which come only after every run has finished, so that a failed run leaves the old goldens in
// place. The command (verification/cli/cmd_bless.cpp) runs the schemes and prints.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rocksph {

// InputError("CI") when the environment's CI is set (any value but "", "false" and "0"), and
// InputError("--reason") when the reason is empty or blank.
void check_bless_allowed(const std::string& reason);

struct SchemeGolden {
  int scheme = 0;
  nlohmann::json golden;       // rocksph.golden/1
  std::filesystem::path file;  // DIR/scheme<N>.json
  // Against the golden in `file` now: "unchanged within tolerance (bitwise identical)", "moved:
  // summary.ae_total, ...", "old golden not comparable (why)"; empty when there is none or the
  // tolerances cannot be read.
  std::string against_old;
};

// The goldens of results[k] as scheme schemes[k] in `dir`, each compared with the golden it would
// replace under the tolerance rules of `tolerances_file`. Writes nothing; InputError as make_golden.
std::vector<SchemeGolden> scheme_goldens(const std::vector<nlohmann::json>& results, const std::vector<int>& schemes,
                                         const std::string& reason, const std::filesystem::path& dir,
                                         const std::filesystem::path& tolerances_file);

// Each golden into its file, atomically.
void write_scheme_goldens(const std::vector<SchemeGolden>& goldens);

}  // namespace rocksph
