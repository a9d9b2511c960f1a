#pragma once
// Where the reference data (tolerances.json, golden/, gate.json, gate_calibration.json,
// alternatives/, convergence/) comes from, chosen in this order:
//   1. option       the --reference DIR option of the command (set_reference_option);
//   2. environment  $ROCKSPH_REFERENCE_DIR;
//   3. installed    <prefix>/share/rocksph/reference beside the running binary (<prefix>/bin/rocksph,
//                   found from /proc/self/exe), as `cmake --install` lays it out;
//   4. source tree  the reference/ folder of the source tree: $ROCKSPH_SOURCE_DIR when set, else
//                   the folder the build was configured from.
// Every output that records provenance names the folder, how it was chosen and a digest of its files.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace rocksph {

struct ReferenceDir {
  std::filesystem::path path;  // absolute where it exists
  std::string chosen_by;       // "option", "environment", "installed" or "source tree"
};

// The command's --reference value (empty: not given). Checked when the folder is resolved.
void set_reference_option(const std::string& dir);

// Resolves the reference folder. An option or environment value that is not a folder is an
// InputError naming the option or the variable.
ReferenceDir reference_dir();

// The source tree: $ROCKSPH_SOURCE_DIR when set, else the one the build was configured from.
std::filesystem::path source_dir();

// Whether this process runs the binary of the build tree it was configured in (or
// $ROCKSPH_SOURCE_DIR names a source tree explicitly): only then does the source tree's git state
// describe the binary.
bool runs_from_build_tree();

// SHA-256 over the folder's regular files, in sorted order of their relative paths: for each, the
// path, a NUL, the size in decimal, a NUL and the contents. Throws InputError on a read error.
std::string reference_digest(const std::filesystem::path& dir);

// {"path", "chosen_by", "sha256", "files"} of reference_dir(), computed once per process and
// folder; {"error": why} when no folder can be resolved (a command that reads none still runs).
nlohmann::json reference_provenance();

}  // namespace rocksph
