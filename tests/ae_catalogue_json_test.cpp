// The energy balance and the AE catalogue in result.json (verification/documents/ae_catalogue_json.hpp):
// what is written, null (never a number) where a b-value has too few events, and the catalogue read
// back for pooling, refused in one line naming the field when tampered with.
#include "verification/documents/ae_catalogue_json.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "solver/errors.hpp"
#include "solver/run.hpp"
#include "small_specimen.hpp"

namespace rocksph {
namespace {

using json = nlohmann::json;

TEST(AeCatalogueJson, AnInsufficientBValueIsNullAndSaysSo) {
  BValue b;
  b.events = 37;
  b.completeness = -4.2;
  const json j = b_value_to_json(b);
  EXPECT_TRUE(j.at("b").is_null());
  EXPECT_TRUE(j.at("sigma").is_null());
  EXPECT_EQ(j.at("verdict"), "insufficient events");
  EXPECT_EQ(j.at("events"), 37);
  b.sufficient = true, b.b = 1.2, b.sigma = 0.1, b.mean_magnitude = -3.8;
  EXPECT_EQ(b_value_to_json(b).at("b"), 1.2);
  EXPECT_EQ(b_value_to_json(b).at("verdict"), "estimated");
}

TEST(AeCatalogueJson, TheEnergyColumnsAddUpToTheResidual) {
  const std::vector<EnergySample> e = {{0, 0, 0, 0, 0, 0, 0}, {20, 10.0, 0.5, 7.0, 2.0, -0.25, 0.7}};
  const json j = energy_to_json(e);
  EXPECT_EQ(j.at("step"), json::array({0, 20}));
  EXPECT_DOUBLE_EQ(j.at("residual_J_per_m")[1].get<double>(), 10.0 - 0.5 - 7.0 - 2.0 + 0.25 - 0.7);
}

json catalogue_of_a_run() {
  RunParams p = small_specimen(11, 2.5);
  p.numerics.steps = 600;
  const RunResult r = run_specimen(p, 1);
  return {{"ae_catalogue", catalogue_to_json(r.catalogue)}};
}

TEST(AeCatalogueJson, TheEventsReadBackAsWritten) {
  RunParams p = small_specimen(11, 2.5);
  p.numerics.steps = 600;
  const RunResult r = run_specimen(p, 1);
  const json j = {{"ae_catalogue", catalogue_to_json(r.catalogue)}};
  const auto back = read_catalogue_entries(j, "r.json");
  ASSERT_EQ(back.size(), r.catalogue.entries.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    const CatalogueEntry& a = r.catalogue.entries[i];
    EXPECT_TRUE(back[i].magnitude == a.magnitude || (std::isnan(back[i].magnitude) && std::isnan(a.magnitude)));
    EXPECT_EQ(back[i].stress_ratio, a.stress_ratio);
    EXPECT_EQ(back[i].pre_peak, a.pre_peak);
  }
  EXPECT_EQ(j.at("ae_catalogue").at("window").at("radius_mm"), 2.5);
}

TEST(AeCatalogueJson, ATamperedCatalogueIsRefusedNamingTheField) {
  const json good = catalogue_of_a_run();
  auto refused = [](const json& j) {
    try {
      read_catalogue_entries(j, "r.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refused(json::object()).find("missing object \"ae_catalogue\""), std::string::npos);
  json j = good;
  j["ae_catalogue"]["events"]["magnitude"][0] = "big";
  EXPECT_NE(refused(j).find("ae_catalogue.events[0].magnitude"), std::string::npos) << refused(j);
  j = good;
  j["ae_catalogue"]["events"]["pre_peak"][1] = 1;
  EXPECT_NE(refused(j).find("ae_catalogue.events[1].pre_peak"), std::string::npos) << refused(j);
  j = good;
  j["ae_catalogue"]["events"]["stress_ratio"].erase(0);
  EXPECT_NE(refused(j).find("columns of different lengths"), std::string::npos) << refused(j);
  j = good;
  j["ae_catalogue"]["events"].erase("stress_ratio");
  EXPECT_NE(refused(j).find("ae_catalogue.events.stress_ratio"), std::string::npos) << refused(j);
  EXPECT_EQ(refused(good), "accepted");
}

}  // namespace
}  // namespace rocksph
