#pragma once
// Golden comparison: a run's result.json ("rocksph.result/1") against a blessed golden
// ("rocksph.golden/1", reference/golden/scheme<N>.json) under the reviewed tolerance rules of
// reference/tolerances.json ("rocksph.tolerances/1"). The goldens hold values, the tolerance file
// holds the rules: blessing never touches the rules.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "verification/golden/golden_validation.hpp"
#include "verification/documents/reference_dir.hpp"

namespace rocksph {

// One compared metric (or the "parameters" / "provenance" rows).
struct GoldenRow {
  std::string metric;          // "summary.peak_stress_MPa", "curve.stress_MPa", "parameters", ...
  std::string golden, actual;  // the values as printed (parameters: "key=value, ...")
  double difference = 0;       // actual - golden; curves: the max normalised |difference|;
                               // parameters: number of differing keys; NaN where not numeric
  std::string tolerance;       // the rule in words: "relative 1e-09 (floor 1)"
  bool pass = false;
  bool informational = false;  // reported, never fails the comparison (the fingerprint, provenance)
  std::string note;            // e.g. "450 samples compared"
};

// One sample of the σ_a-ε_a curve where actual and golden differ.
struct CurvePointDiff {
  int step = 0;
  double strain = 0;      // ε_a of the golden sample
  double golden = 0;      // σ_a, MPa
  double actual = 0;      // σ_a, MPa
  double difference = 0;  // actual - golden, MPa
};

struct GoldenComparison {
  int scheme = 0;           // from the golden
  double weibull_m = 0;     // from the golden
  std::string label;        // free text for reports (e.g. the file names); set by the caller
  std::vector<GoldenRow> rows;
  std::vector<CurvePointDiff> worst;  // up to 5 samples of largest |difference|, nonzero only
  int curve_samples = 0;              // golden samples compared
  bool fingerprints_match = false;
  std::string golden_fingerprint, actual_fingerprint;
  std::vector<std::string> moved;  // metrics beyond tolerance (failing, non-informational rows)
  bool pass = false;               // moved.empty()
};


// Compares `result` with `golden` under `tolerances`. Throws InputError (field prefixed with
// "result.", "golden." or "tolerances.") on malformed input; a moved result is not an error but a
// comparison with pass == false. Every summary metric of the golden is compared: one without a rule
// is compared exactly and says so. Parameters are compared key by key (the seed included: another
// seed is another specimen); provenance differences (compiler, flags, build type) are informational.
GoldenComparison compare_to_golden(const nlohmann::json& result, const nlohmann::json& golden,
                                   const nlohmann::json& tolerances);

// The table, then the fingerprint line ("bitwise identical" or "differs"), then the worst curve
// points, then the verdict line naming the metrics that moved beyond tolerance.
std::string format_comparison(const GoldenComparison& c);

// Machine-readable form of a comparison (for reports and provenance).
nlohmann::json comparison_to_json(const GoldenComparison& c);

// A golden ("rocksph.golden/1") from a result: summary, curve, AE series, fingerprint, parameters,
// provenance plus "blessed_utc" and "reason". Throws InputError if the result is malformed, the
// reason empty, or the result's Weibull shape is not scheme_shape(scheme).
nlohmann::json make_golden(const nlohmann::json& result, int scheme, const std::string& reason);

// The default tolerance file: tolerances.json in the reference folder (verification/documents/reference_dir.hpp).
std::filesystem::path default_tolerances_path();

}  // namespace rocksph

