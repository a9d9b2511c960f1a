// The structural checks of the golden comparison's inputs, and the loader that files a structural
// error under the file and the field, once, with the inner reason.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "solver/params.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/golden/golden_validation.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string field_of_golden_validation(void (*validate)(const json&), const json& doc) {
  try {
    validate(doc);
  } catch (const InputError& e) {
    return e.field;
  }
  return "no error";
}

TEST(GoldenValidation, EachCheckNamesTheField) {
  EXPECT_EQ(field_of_golden_validation(validate_result_json, json::array()), "schema");
  EXPECT_EQ(field_of_golden_validation(validate_result_json, {{"schema", "rocksph.golden/1"}}), "schema");
  EXPECT_EQ(field_of_golden_validation(validate_result_json, {{"schema", "rocksph.result/1"}}), "summary");
  EXPECT_EQ(field_of_golden_validation(validate_golden_json, {{"schema", "rocksph.golden/1"}}), "scheme");
  EXPECT_EQ(field_of_golden_validation(validate_tolerances_json, {{"schema", "rocksph.tolerances/1"}}), "rules");
  EXPECT_EQ(field_of_golden_validation(validate_tolerances_json, {{"schema", "rocksph.tolerances/1"}, {"rules", {{{"metric", 3}}}}}),
            "rules[0].metric");
}

// Each check of the tolerance rules refuses what it exists for, naming the rule's field.
TEST(GoldenValidation, EachToleranceCheckNamesTheRule) {
  const json rule = {{"metric", "summary.ae_total"}, {"kind", "absolute"}, {"value", 1}, {"floor", 0}, {"why", "w"}};
  auto with = [&](const std::function<void(json&)>& tamper) {
    json t = {{"schema", "rocksph.tolerances/1"}, {"rules", {rule, rule}}};
    t["rules"][1]["metric"] = "summary.peak_stress_MPa";
    tamper(t["rules"][1]);
    return field_of_golden_validation(validate_tolerances_json, t);
  };
  EXPECT_EQ(with([](json&) {}), "no error");
  json other = {{"schema", "rocksph.golden/1"}, {"rules", {rule}}};
  EXPECT_EQ(field_of_golden_validation(validate_tolerances_json, other), "schema");
  EXPECT_EQ(with([](json& r) { r["metric"] = "summary.ae_total"; }), "rules[1].metric");  // a duplicate
  EXPECT_EQ(with([](json& r) { r["value"] = -0.5; }), "rules[1].value");
  EXPECT_EQ(with([](json& r) { r.erase("floor"); }), "rules[1].floor");
  EXPECT_EQ(with([](json& r) { r["kind"] = "curve"; }), "rules[1].metric");  // a curve rule on a scalar
  EXPECT_EQ(with([](json& r) { r["informational"] = "yes"; }), "rules[1].informational");
  EXPECT_EQ(with([](json& r) { r["why"] = ""; }), "rules[1].why");
}

TEST(GoldenValidation, LookupFollowsADottedPath) {
  const json j = {{"a", {{"b", {{"c", 7}}}}}};
  ASSERT_NE(lookup(j, "a.b.c"), nullptr);
  EXPECT_EQ(*lookup(j, "a.b.c"), 7);
  EXPECT_EQ(lookup(j, "a.x.c"), nullptr);
}

TEST(GoldenValidation, ALoadedFileFilesTheErrorUnderItsPathAndFieldOnce) {
  const fs::path file = fs::temp_directory_path() / ("rocksph_golden_validation." + std::to_string(::getpid()) + ".json");
  write_file_atomic(file, R"({"schema": "rocksph.result/0"})");
  try {
    load_checked_json(file, validate_result_json);
    ADD_FAILURE() << "a wrong schema was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, file.string() + ": schema");
    EXPECT_EQ(e.reason, "expected \"rocksph.result/1\", got \"rocksph.result/0\"");
    EXPECT_EQ(std::string(e.what()), file.string() + ": schema: " + e.reason);
  }
  fs::remove(file);
}

}  // namespace
}  // namespace rocksph
