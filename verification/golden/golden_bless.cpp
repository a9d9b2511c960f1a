#include "verification/golden/golden_bless.hpp"

#include <cstdlib>
#include <stdexcept>

#include "solver/errors.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/golden/golden.hpp"
#include "verification/golden/golden_validation.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;

// What changed against the old golden in `file` ("" when there is none): the run's whole result, as
// `rocksph compare` would judge it. (The new golden recast as a result would not do: a golden keeps
// only part of its result, and result.json's validator refuses the rest missing.)
std::string against_old_golden(const nlohmann::json& result, const fs::path& file, const nlohmann::json& tolerances) {
  if (!fs::exists(file) || tolerances.is_null()) return "";
  try {
    const nlohmann::json old = load_json_file(file);
    const GoldenComparison c = compare_to_golden(result, old, tolerances);
    std::string moved;
    for (const auto& m : c.moved) moved += (moved.empty() ? "" : ", ") + m;
    return (c.pass ? std::string("unchanged within tolerance") : "moved: " + moved) +
           (c.fingerprints_match ? " (bitwise identical)" : "");
  } catch (const std::exception& e) {
    return std::string("old golden not comparable (") + e.what() + ")";
  }
}

}  // namespace

void check_bless_allowed(const std::string& reason) {
  const char* ci = std::getenv("CI");
  // Any non-empty CI other than false/0 is CI (CI=1, CI=TRUE, CI=yes).
  if (ci && *ci && std::string(ci) != "false" && std::string(ci) != "0")
    throw InputError("CI", "bless refuses to run under CI (CI set): goldens are blessed by a person, with a reason");
  if (reason.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError("--reason", "a golden needs a non-empty reason (what changed and why the new result is right)");
}

std::vector<SchemeGolden> scheme_goldens(const std::vector<nlohmann::json>& results, const std::vector<int>& schemes,
                                         const std::string& reason, const fs::path& dir, const fs::path& tolerances_file) {
  if (results.size() != schemes.size()) throw std::invalid_argument("scheme_goldens: one result per scheme");
  // The comparison is for the person blessing: tolerances that cannot be read only leave it out.
  nlohmann::json tolerances;
  try {
    tolerances = load_json_file(tolerances_file);
    validate_tolerances_json(tolerances);
  } catch (const std::exception&) {
    tolerances = nullptr;
  }
  std::vector<SchemeGolden> out;
  for (std::size_t k = 0; k < results.size(); ++k) {
    SchemeGolden g;
    g.scheme = schemes[k];
    g.golden = make_golden(results[k], schemes[k], reason);
    g.file = dir / ("scheme" + std::to_string(schemes[k]) + ".json");
    g.against_old = against_old_golden(results[k], g.file, tolerances);
    out.push_back(std::move(g));
  }
  return out;
}

void write_scheme_goldens(const std::vector<SchemeGolden>& goldens) {
  for (const SchemeGolden& g : goldens) write_file_atomic(g.file, result_json_text(g.golden));
}

}  // namespace rocksph
