#include "verification/checks/drop_batch.hpp"

#include <gtest/gtest.h>

#include <string>

namespace rocksph {
namespace {

// The answer to one line, and whether it counted as bad.
std::pair<nlohmann::ordered_json, bool> answer(const std::string& line, long number = 7) {
  bool bad = false;
  nlohmann::ordered_json out = drop_batch_answer(line, DropRecord{}, number, bad);
  return {out, bad};
}

TEST(DropBatch, AGoodLineGetsTheMapsNineKeysInOrder) {
  const auto [out, bad] = answer(R"({"sx": -10, "sy": -40, "txy": 5, "c": 8})");
  EXPECT_FALSE(bad);
  std::string keys;
  for (const auto& [k, v] : out.items()) keys += k + " ";
  EXPECT_EQ(keys, "state event sx sy txy k r0 r1 capped ");
}

TEST(DropBatch, ABadLineNamesItsFieldAndLine) {
  const auto [out, bad] = answer(R"({"sx": "a", "sy": 0, "txy": 0, "c": 30})", 12);
  EXPECT_TRUE(bad);
  EXPECT_EQ(out["field"], "sx");
  EXPECT_EQ(out["line"], 12);
  EXPECT_EQ(out["error"].get<std::string>().rfind("sx: must be a number", 0), 0u) << out.dump();
}

// The stress is checked before the strength is built, so a line bad in both names the stress, and a
// line bad in two strength fields names the first of c, phi0, phi1, k1, k2.
TEST(DropBatch, ALineBadInTwoPlacesNamesTheStressThenTheStrengthInOrder) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"sx": 1e300, "sy": 0, "txy": 0, "c": -1, "phi0": 95})", "sx"},
      {R"({"sx": 0, "sy": 0, "txy": 2e100, "c": 30, "k1": 0})", "txy"},
      {R"({"sx": 0, "sy": 0, "txy": 0, "c": 0, "phi0": 95})", "c"},
      {R"({"sx": 0, "sy": 0, "txy": 0, "c": 30, "phi0": 90, "phi1": 95})", "phi0"},
      {R"({"sx": 0, "sy": 0, "txy": 0, "c": 30, "phi1": 40, "k2": 2})", "phi1"},
      {R"({"sx": 0, "sy": 0, "txy": 0, "c": 30, "k1": 1.5, "k2": 0})", "k1"},
  };
  for (const auto& [line, field] : cases) {
    const auto [out, bad] = answer(line);
    EXPECT_TRUE(bad) << line;
    EXPECT_EQ(out["field"], field) << line << " -> " << out.dump();
  }
}

TEST(DropBatch, TextThatIsNotAnObjectHasNoField) {
  for (const char* line : {"not json", "[1, 2]", "{\"sx\": 0,\x01}"}) {
    const auto [out, bad] = answer(line);
    EXPECT_TRUE(bad) << line;
    EXPECT_TRUE(out["field"].is_null()) << out.dump();
    EXPECT_NE(out["error"].get<std::string>().rfind(": ", 0), 0u) << out.dump();
  }
}

// A nonlocal onset's average (onset_sx, onset_sy, onset_txy) reaches drop_nonlocal: an intact
// particle under the surface with an average beyond it fails and keeps its own stress where that is
// inside the failed surface; an average inside leaves a stress beyond the surface untouched; without
// one the map is local. The average is refused for a rule that would ignore it, and in part.
TEST(DropBatch, AnOnsetAverageReachesTheNonlocalRule) {
  const std::string stress = R"("sx": -10, "sy": -20, "txy": 0, "c": 30, "rule": "nonlocal_onset")";
  auto [failed, bad1] = answer("{" + stress + R"(, "onset_sx": -5, "onset_sy": -200, "onset_txy": 0})");
  EXPECT_FALSE(bad1) << failed.dump();
  EXPECT_EQ(failed["state"], "shear");
  EXPECT_EQ(failed["event"], "shear");
  EXPECT_EQ(failed["sy"], -20.0);
  const std::string beyond = R"("sx": -10, "sy": -200, "txy": 0, "c": 30, "rule": "nonlocal_onset")";
  auto [held, bad2] = answer("{" + beyond + R"(, "onset_sx": -5, "onset_sy": -60, "onset_txy": 0})");
  EXPECT_EQ(held["state"], "intact") << held.dump();
  EXPECT_EQ(held["sy"], -200.0);
  auto [local, bad3] = answer("{" + beyond + "}");
  EXPECT_EQ(local["state"], "shear") << local.dump();
  EXPECT_FALSE(bad2 || bad3);
  auto [paper, bad4] = answer(R"({"sx": -10, "sy": -20, "txy": 0, "c": 30, "onset_sx": -5, "onset_sy": -200, "onset_txy": 0})");
  EXPECT_TRUE(bad4);
  EXPECT_EQ(paper["field"], "onset_sx") << paper.dump();
  auto [part, bad5] = answer("{" + stress + R"(, "onset_sx": -5, "onset_txy": 0})");
  EXPECT_TRUE(bad5);
  EXPECT_EQ(part["field"], "onset_sy") << part.dump();
  auto [huge, bad6] = answer("{" + stress + R"(, "onset_sx": -5, "onset_sy": 0, "onset_txy": 2e100})");
  EXPECT_TRUE(bad6);
  EXPECT_EQ(huge["field"], "onset_txy") << huge.dump();
}

TEST(DropBatch, BlankLinesAreNotRecords) {
  EXPECT_TRUE(drop_blank_line(""));
  EXPECT_TRUE(drop_blank_line(" \t\r"));
  EXPECT_FALSE(drop_blank_line(" {}"));
}

}  // namespace
}  // namespace rocksph
