// result.json's one validator and the part a golden shares with it: every refusal names its field,
// written once as a table and run over a real small run's result (tests/fuzz/corpus/result/) and its
// golden. Each row is what one check refuses; scripts/mutate.sh removes the checks one at a time.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/errors.hpp"
#include "verification/documents/json.hpp"
#include "verification/documents/result_validation.hpp"
#include "verification/golden/golden_validation.hpp"

namespace rocksph {
namespace {

using nlohmann::json;

json corpus_document(const char* name) {
  return read_json_file(std::filesystem::path(ROCKSPH_SOURCE_DIR) / "tests/fuzz/corpus/result" / name, "fixture");
}

struct Refusal {
  const char* what;
  std::function<void(json&)> tamper;
  std::string field, reason;  // the reason: a part of it
};

// Tamperings of the contents a result and its golden share (summary, parameters, provenance, series).
std::vector<Refusal> run_content_refusals() {
  return {
      {"a metric missing", [](json& d) { d["summary"].erase("ae_total"); }, "summary.ae_total", "missing"},
      {"a metric a string", [](json& d) { d["summary"]["ae_total"] = "many"; }, "summary.ae_total", "must be a number"},
      {"a NaN written as null", [](json& d) { d["summary"]["peak_strain"] = nullptr; }, "summary.peak_strain", "must be a number, not null"},
      {"a later metric not a number", [](json& d) { d["summary"]["ae_energy_J_per_m"] = "lots"; }, "summary.ae_energy_J_per_m",
       "must be a number"},
      {"a b-value neither number nor null", [](json& d) { d["summary"]["b_value"] = "1.0"; }, "summary.b_value", "must be a number"},
      {"a fingerprint not hex", [](json& d) { d["summary"]["fingerprint"] = "0123456789ABCDEF"; }, "summary.fingerprint",
       "16 lowercase hex digits"},
      {"a bad parameter", [](json& d) { d["parameters"]["geometry"]["dx"] = -1; }, "parameters.geometry.dx", ""},
      {"provenance not an object", [](json& d) { d["provenance"] = 3; }, "provenance", "must be an object"},
      {"the curve cut short", [](json& d) { d["curve"]["stress_MPa"].erase(d["curve"]["stress_MPa"].size() - 1); },
       "curve.stress_MPa", "entries, expected"},
      {"a stress not a number", [](json& d) { d["curve"]["stress_MPa"][2] = "x"; }, "curve.stress_MPa[2]", "must be a number"},
      {"steps going back", [](json& d) { d["curve"]["step"][2] = d["curve"]["step"][1].get<double>() - 1; }, "curve.step[2]",
       "not ascending"},
      {"a step not whole", [](json& d) { d["curve"]["step"][0] = 0.5; }, "curve.step[0]", "step number"},
      {"a step beyond the ints", [](json& d) { d["ae"]["step_end"].back() = 2147483648.0; }, "ae.step_end[" , "step number"},
      {"the AE bin not a number", [](json& d) { d["ae"]["bin_steps"] = "x"; }, "ae.bin_steps", "must be a number"},
      {"an AE column missing", [](json& d) { d["ae"].erase("events"); }, "ae.events", "missing"},
      {"an AE column of another length", [](json& d) { d["ae"]["cumulative"].push_back(1); }, "ae.cumulative", "entries, expected"},
  };
}

// What only a whole result holds: performance, the lattice, the events, the cohesion map, the state.
std::vector<Refusal> result_only_refusals() {
  return {
      {"another schema", [](json& d) { d["schema"] = "rocksph.result/0"; }, "schema", "expected \"rocksph.result/1\""},
      {"threads a string", [](json& d) { d["performance"]["threads"] = "one"; }, "performance.threads", "must be a number"},
      {"no lattice side", [](json& d) { d["lattice"]["nx"] = 0; }, "lattice.nx", "must lie in [1, 2147483647]"},
      {"a lattice beyond the particle limit",
       [](json& d) {
         d["lattice"]["nx"] = 2147483647;
         d["lattice"]["ny"] = 2;
       },
       "lattice", "exceeds 2147483647 particles"},
      {"an event's particle off the lattice", [](json& d) { d["events"][0]["particle"] = 50; }, "events[0].particle",
       "particle index in [0, 50)"},
      {"an event of no mode", [](json& d) { d["events"][0]["mode"] = "sideways"; }, "events[0].mode", "\"tensile\" or \"shear\""},
      {"an event's step negative", [](json& d) { d["events"][0]["step"] = -1; }, "events[0].step", "step number"},
      {"an event's strain null", [](json& d) { d["events"][0]["strain"] = nullptr; }, "events[0].strain", "must be a number"},
      {"a cohesion missing", [](json& d) { d["cohesion_MPa"].erase(0); }, "cohesion_MPa", "has 49 entries, expected 50"},
      {"a final state short", [](json& d) { d["final_state"]["state"].erase(0); }, "final_state.state", "has 49 entries, expected 50"},
      {"the whole final state cut short",
       [](json& d) {
         for (auto& [key, column] : d["final_state"].items()) column.erase(0);
       },
       "final_state.", "has 49 entries, expected 50"},
  };
}

void expect_refused(void (*validate)(const json&), const json& good, const Refusal& r) {
  json d = good;
  r.tamper(d);
  try {
    validate(d);
    ADD_FAILURE() << r.what << ": accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field.substr(0, r.field.size()), r.field) << r.what << ": " << e.what();
    EXPECT_NE(e.reason.find(r.reason), std::string::npos) << r.what << ": " << e.what();
  }
}

TEST(ResultValidation, TheCorpusResultAndGoldenAreValid) {
  EXPECT_NO_THROW(validate_result_json(corpus_document("small_result.json")));
  EXPECT_NO_THROW(validate_golden_json(corpus_document("small_golden.json")));
}

TEST(ResultValidation, EachRefusalOfAResultNamesItsField) {
  const json good = corpus_document("small_result.json");
  for (const Refusal& r : run_content_refusals()) expect_refused(validate_result_json, good, r);
  for (const Refusal& r : result_only_refusals()) expect_refused(validate_result_json, good, r);
}

TEST(ResultValidation, AGoldenIsCheckedByTheSameRulesAsItsResult) {
  const json good = corpus_document("small_golden.json");
  for (const Refusal& r : run_content_refusals()) expect_refused(validate_golden_json, good, r);
  expect_refused(validate_golden_json, good, {"no scheme", [](json& d) { d.erase("scheme"); }, "scheme", "missing"});
  expect_refused(validate_golden_json, good,
                 {"a result's schema", [](json& d) { d["schema"] = "rocksph.result/1"; }, "schema", "expected \"rocksph.golden/1\""});
  expect_refused(validate_golden_json, corpus_document("small_result.json"),
                 {"a result given as the golden", [](json&) {}, "schema", "expected \"rocksph.golden/1\""});
}

}  // namespace
}  // namespace rocksph
