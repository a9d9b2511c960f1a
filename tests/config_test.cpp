#include "verification/documents/config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <unistd.h>

#include "solver/parameter_table.hpp"

namespace rocksph {
namespace {

// The field that a config throws on, or "" if it is accepted.
std::string field_of_config(const std::string& json_text) {
  try {
    params_from_json(nlohmann::json::parse(json_text));
    return "";
  } catch (const InputError& e) {
    return e.field;
  }
}

RunParams unusual() {
  RunParams p;
  p.geometry.width = 0.02;
  p.geometry.height = 0.04;
  p.geometry.dx = 1.0e-3;
  p.geometry.h_over_dx = 1.0 + 1.0 / 3.0;
  p.geometry.skin_over_dx = 0.1 + 0.2;  // 0.30000000000000004
  p.geometry.lateral_roller = true;
  p.material.density = 2700.0000000000005;
  p.material.youngs = 25e9 * (1 + 1e-15);
  p.material.poisson = 0.2999999999999999;
  p.material.phi0_deg = 30.000000000000004;
  p.material.phi1_deg = std::nextafter(5.0, 6.0);
  p.material.k1 = 1.0 / 1.8;
  p.material.k2 = 1.0 / 3.0;
  p.material.failure = false;
  p.heterogeneity.weibull_m = M_PI;
  p.heterogeneity.weibull_x0 = 33e6 / std::tgamma(1 + 1 / M_PI);
  p.heterogeneity.mean_matched = true;
  p.heterogeneity.seed = std::numeric_limits<std::uint64_t>::max();
  p.heterogeneity.uniform_cohesion = 1.2345678901234567e7;
  p.heterogeneity.cell = 0.1e-3 + 0.2e-3;  // not a round decimal in binary
  p.loading.platen_velocity = 0.1 * 3;
  p.loading.platen = Platen::bonded;
  p.loading.contact = Contact::unilateral;
  p.loading.bottom_contact = Contact::unilateral;
  p.numerics.dt = 1.0e-7 / 3.0;
  p.numerics.steps = 12345;
  p.numerics.av_alpha = 0.7;
  p.numerics.av_beta = 2.0 / 3.0;
  p.numerics.av_eta = 0.01;
  p.numerics.gradient_correction = true;
  p.numerics.jaumann = true;
  p.numerics.curve_every = 7;
  p.numerics.ae_bin = 11;
  p.material.rule = static_cast<FailureRuleIndex>(1);
  p.material.band_h = 2.4e-3 / 3.0;
  p.material.onset_length = 1e-2 / 3.0;
  p.ae.cluster_radius = 4e-3;
  p.ae.cluster_duration = 2e-6;
  return p;
}

TEST(Config, EveryParamsFieldHasAKey) {
  // The table covers every member (tests/parameter_table_test.cpp); the file holds every entry, less
  // those written only when not the default, which unusual() sets.
  std::size_t always = 0;
  for (const Parameter& e : parameter_table()) always += e.written == Written::always;
  const auto j = params_to_json(RunParams{});
  std::size_t keys = 0;
  for (const auto& [group, obj] : j.items()) keys += obj.size();
  EXPECT_EQ(keys, always);
  std::size_t unusual_keys = 0;
  const auto ju = params_to_json(unusual());
  for (const auto& [group, obj] : ju.items()) unusual_keys += obj.size();
  EXPECT_EQ(unusual_keys, parameter_table().size());
}

TEST(Config, RoundTripIsExact) {
  const RunParams p = unusual();
  ASSERT_NO_THROW(validate(p));
  ASSERT_FALSE(params_equal(p, RunParams{}));
  const auto j = params_to_json(p);
  // Through the text, as a config file would go.
  const RunParams q = params_from_json(nlohmann::json::parse(j.dump()));
  EXPECT_TRUE(params_equal(p, q));
  EXPECT_EQ(params_to_json(q).dump(), j.dump());
  EXPECT_EQ(q.heterogeneity.seed, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(q.geometry.skin_over_dx, 0.1 + 0.2);
  // Defaults, too, and into a different base: every key but those that the default leaves out
  // (loading.contact, loading.bottom_contact, heterogeneity.cell, material.rule, material.band_h,
  // material.onset_length, the ae group),
  // which keep the base's value.
  RunParams expected;
  expected.ae = p.ae;
  expected.heterogeneity.cell = p.heterogeneity.cell;
  expected.material.rule = p.material.rule;
  expected.material.band_h = p.material.band_h;
  expected.material.onset_length = p.material.onset_length;
  expected.loading.contact = p.loading.contact;
  expected.loading.bottom_contact = p.loading.bottom_contact;
  EXPECT_TRUE(params_equal(params_from_json(params_to_json(RunParams{}), p), expected));
}

TEST(Config, LayoutAndUnits) {
  const auto j = params_to_json(RunParams{});
  EXPECT_EQ(j.at("loading").at("platen"), "frictionless");
  EXPECT_EQ(j.at("geometry").at("dx").get<double>(), 1.0e-3);
  EXPECT_EQ(j.at("material").at("youngs").get<double>(), 25.0e9);
  EXPECT_TRUE(j.at("heterogeneity").at("seed").is_number_unsigned());
  EXPECT_TRUE(j.at("numerics").at("steps").is_number_integer());
  EXPECT_TRUE(j.at("material").at("failure").is_boolean());
}

TEST(Config, PartialObjectsKeepTheBase) {
  RunParams base;
  base.numerics.steps = 77;
  const RunParams p = params_from_json(nlohmann::json::parse(R"({"material":{"poisson":0.25}})"), base);
  EXPECT_EQ(p.material.poisson, 0.25);
  EXPECT_EQ(p.numerics.steps, 77);
  EXPECT_EQ(p.material.youngs, 25.0e9);
  EXPECT_TRUE(params_equal(params_from_json(nlohmann::json::object()), RunParams{}));
  // An integer where a double is expected is a number, not a type error.
  EXPECT_EQ(params_from_json(nlohmann::json::parse(R"({"material":{"density":2700}})")).material.density, 2700.0);
}

TEST(Config, UnknownKeysAreNamed) {
  try {
    params_from_json(nlohmann::json::parse(R"({"material":{"phii0":30}})"));
    FAIL() << "unknown key accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "material.phii0");
    EXPECT_EQ(std::string(e.what()).rfind("material.phii0: unknown key", 0), 0u) << e.what();
  }
  EXPECT_EQ(field_of_config(R"({"numerix":{}})"), "numerix");
  EXPECT_EQ(field_of_config(R"({"loading":{"velocity":0.1}})"), "loading.velocity");
}

TEST(Config, WrongTypesAreNamed) {
  EXPECT_EQ(field_of_config(R"({"numerics":{"steps":1.5}})"), "numerics.steps");
  EXPECT_EQ(field_of_config(R"({"numerics":{"steps":"100"}})"), "numerics.steps");
  EXPECT_EQ(field_of_config(R"({"numerics":{"steps":1e12}})"), "numerics.steps");
  EXPECT_EQ(field_of_config(R"({"numerics":{"steps":99999999999}})"), "numerics.steps");
  EXPECT_EQ(field_of_config(R"({"geometry":{"dx":"1mm"}})"), "geometry.dx");
  EXPECT_EQ(field_of_config(R"({"material":{"failure":1}})"), "material.failure");
  EXPECT_EQ(field_of_config(R"({"heterogeneity":{"seed":-1}})"), "heterogeneity.seed");
  EXPECT_EQ(field_of_config(R"({"heterogeneity":{"seed":2.5}})"), "heterogeneity.seed");
  EXPECT_EQ(field_of_config(R"({"geometry":[1,2]})"), "geometry");
  EXPECT_EQ(field_of_config(R"([1,2])"), "config");
}

TEST(Config, OutOfRangeValuesAreNamedByValidate) {
  EXPECT_EQ(field_of_config(R"({"geometry":{"dx":-1}})"), "geometry.dx");
  EXPECT_EQ(field_of_config(R"({"numerics":{"dt":1e-6}})"), "numerics.dt");
  EXPECT_EQ(field_of_config(R"({"numerics":{"steps":-5}})"), "numerics.steps");
  EXPECT_EQ(field_of_config(R"({"material":{"poisson":0.5}})"), "material.poisson");
  EXPECT_EQ(field_of_config(R"({"heterogeneity":{"weibull_m":0}})"), "heterogeneity.weibull_m");
}

// read_params reads and type-checks only: the caller validates what it runs, once, after its own
// changes; params_from_json is read_params and validate().
TEST(Config, ReadParamsLeavesTheRangesToTheCaller) {
  const auto j = nlohmann::json::parse(R"({"geometry":{"dx":-1}, "numerics":{"steps":-5}})");
  const RunParams p = read_params(j);
  EXPECT_EQ(p.geometry.dx, -1);
  EXPECT_EQ(p.numerics.steps, -5);
  EXPECT_EQ(field_of_config(j.dump()), "geometry.dx");
  EXPECT_THROW(read_params(nlohmann::json::parse(R"({"numerics":{"steps":"many"}})")), InputError);
  EXPECT_THROW(read_params(nlohmann::json::parse(R"({"material":{"phii0":30}})")), InputError);
}

TEST(Config, PlatenMustBeNamed) {
  EXPECT_EQ(field_of_config(R"({"loading":{"platen":"glued"}})"), "loading.platen");
  EXPECT_EQ(field_of_config(R"({"loading":{"platen":1}})"), "loading.platen");
  EXPECT_EQ(params_from_json(nlohmann::json::parse(R"({"loading":{"platen":"bonded"}})")).loading.platen,
            Platen::bonded);
}

// Unilateral walls. The default writes no key, so the parameters of the goldens and of
// every result from before the option compare equal key for key, and a missing key reads as
// bilateral, so their ensembles resume.
TEST(Config, ContactKeysOnlyWhenUnilateral) {
  const auto j = params_to_json(RunParams{});
  EXPECT_FALSE(j.at("loading").contains("contact"));
  EXPECT_FALSE(j.at("loading").contains("bottom_contact"));
  const RunParams d = params_from_json(nlohmann::json::parse(R"({"loading":{"platen_velocity":0.2}})"));
  EXPECT_EQ(d.loading.contact, Contact::bilateral);
  EXPECT_EQ(d.loading.bottom_contact, Contact::bilateral);
  const RunParams u = params_from_json(nlohmann::json::parse(R"({"loading":{"contact":"unilateral"}})"));
  EXPECT_EQ(u.loading.contact, Contact::unilateral);
  EXPECT_EQ(u.loading.bottom_contact, Contact::bilateral);
  EXPECT_FALSE(params_equal(u, RunParams{}));
  EXPECT_EQ(params_to_json(u).at("loading").at("contact"), "unilateral");
  EXPECT_FALSE(params_to_json(u).at("loading").contains("bottom_contact"));
  const RunParams b = params_from_json(nlohmann::json::parse(R"({"loading":{"bottom_contact":"unilateral"}})"));
  EXPECT_EQ(b.loading.bottom_contact, Contact::unilateral);
  EXPECT_FALSE(params_equal(b, u));
  // Naming the default explicitly is the default.
  EXPECT_TRUE(params_equal(params_from_json(nlohmann::json::parse(R"({"loading":{"contact":"bilateral"}})")),
                           RunParams{}));
  EXPECT_EQ(field_of_config(R"({"loading":{"contact":"sticky"}})"), "loading.contact");
  EXPECT_EQ(field_of_config(R"({"loading":{"bottom_contact":true}})"), "loading.bottom_contact");
}

TEST(Config, FilesMissingOrMalformed) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("rocksph_config_test." + std::to_string(::getpid()));
  fs::create_directories(dir);
  try {
    load_config(dir / "absent.json");
    FAIL() << "missing file accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "config");
    EXPECT_NE(std::string(e.what()).find("cannot read"), std::string::npos) << e.what();
  }
  {
    std::ofstream(dir / "bad.json") << R"({"numerics": {"steps": 10,}})";
  }
  try {
    load_config(dir / "bad.json");
    FAIL() << "malformed JSON accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "config");
    EXPECT_NE(std::string(e.what()).find("malformed JSON at byte 27"), std::string::npos) << e.what();
  }
  {
    std::ofstream(dir / "good.json") << params_to_json(unusual()).dump(2);
  }
  EXPECT_TRUE(params_equal(load_config(dir / "good.json"), unusual()));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rocksph

namespace rocksph {
namespace {

std::string field_of_config(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.field + " | " + e.what();
  }
  return "(accepted)";
}

TEST(Config, DeepNestingIsRefusedNamingTheKey) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::string text = "{\"geometry\": {\"width\": " + deep + "}}";
  const std::string got = field_of_config([&] { parse_json(text, "config"); });
  EXPECT_EQ(got.rfind("geometry.width | ", 0), 0u) << got.substr(0, 300);
  EXPECT_NE(got.find("nested deeper than 64 levels"), std::string::npos) << got.substr(0, 300);
  EXPECT_LT(got.size(), 300u);
  // 64 levels are fine, 65 are not.
  EXPECT_NO_THROW(parse_json(std::string(64, '[') + std::string(64, ']'), "x"));
  EXPECT_THROW(parse_json(std::string(65, '[') + std::string(65, ']'), "x"), InputError);
}

TEST(Config, DuplicatedKeysAreRefusedNamingTheKey) {
  EXPECT_EQ(field_of_config([] { parse_json(R"({"numerics": {"steps": 3, "steps": 4}})", "config"); })
                .rfind("numerics.steps | ", 0),
            0u);
  EXPECT_EQ(field_of_config([] { parse_json(R"({"a": 1, "b": {"a": 2}, "a": 3})", "config"); }).rfind("a | ", 0), 0u);
  // The same key in sibling objects is no duplicate.
  EXPECT_NO_THROW(parse_json(R"({"x": [{"a": 1}, {"a": 2}], "y": {"a": 3}})", "config"));
}

TEST(Config, NulBytesAndHugeNumbersAreRefused) {
  const std::string nul = std::string(R"({"sx": 1})") + '\0' + R"({"junk": 1})";
  EXPECT_NE(field_of_config([&] { parse_json(nul, "line"); }).find("NUL byte at byte 9"), std::string::npos);
  const std::string big = field_of_config([] { parse_json(R"({"sx": 1e400})", "line"); });
  EXPECT_EQ(big.rfind("sx | ", 0), 0u) << big;
  // Invalid UTF-8: a parse error whose message is valid UTF-8 (it is echoed into JSON lines).
  const std::string utf = field_of_config([] { parse_json("{\"s\": \"\xff\"}", "line"); });
  EXPECT_NE(utf.find("malformed JSON"), std::string::npos) << utf;
  EXPECT_NO_THROW(nlohmann::json(utf).dump());
}

TEST(Config, EchoesAreBounded) {
  EXPECT_EQ(json_echo(nlohmann::json("abc")), "\"abc\"");
  EXPECT_EQ(json_echo(nlohmann::json(std::string(1000, 'x'))).size(), 83u);
  nlohmann::json big = nlohmann::json::array();
  for (int i = 0; i < 100000; ++i) big.push_back(i);
  EXPECT_LE(json_echo(big).size(), 83u);
  EXPECT_NO_THROW(nlohmann::json(json_echo(nlohmann::json("\xff\xfe"))).dump());
}

TEST(Config, DuplicatedKeyInAConfigFileNamesIt) {
  namespace fs = std::filesystem;
  const fs::path f = fs::temp_directory_path() / ("rocksph_dup." + std::to_string(::getpid()) + ".json");
  { std::ofstream(f) << R"({"material": {"phi0_deg": 30, "phi0_deg": 40}})"; }
  const std::string got = field_of_config([&] { load_config(f); });
  EXPECT_EQ(got.rfind("material.phi0_deg | ", 0), 0u) << got;
  EXPECT_NE(got.find("duplicated key"), std::string::npos) << got;
  fs::remove(f);
}

// A huge key or choice is named by its first 40 bytes: the message stays a line (issue 24: a 10 MB
// string was echoed whole on stderr). 1 MB here: under the sanitizers 10 MB took 105 s.
TEST(Config, AHugeKeyOrValueIsShownCutShort) {
  const std::string huge(1'000'000, 'x');
  for (const nlohmann::json& j : {nlohmann::json{{"geometry", {{huge, 1}}}}, nlohmann::json{{huge, nlohmann::json::object()}},
                                  nlohmann::json{{"loading", {{"platen", huge}}}}}) {
    try {
      params_from_json(j);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_LT(std::string(e.what()).size(), 400u);
      EXPECT_NE(std::string(e.what()).find("..."), std::string::npos) << std::string(e.what()).substr(0, 200);
    }
  }
}

}  // namespace
}  // namespace rocksph
