#include "verification/provenance.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <unistd.h>

#include "solver/params.hpp"

namespace rocksph {
namespace {

TEST(Provenance, Sha256KnownAnswers) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Provenance, Sha256OfAFile) {
  namespace fs = std::filesystem;
  const fs::path f = fs::temp_directory_path() / ("rocksph_sha_test." + std::to_string(::getpid()));
  std::string big(200000, 'x');  // more than one read buffer
  big += "abc";
  {
    std::ofstream(f, std::ios::binary) << big;
  }
  EXPECT_EQ(sha256_file(f), sha256_hex(big));
  fs::remove(f);
  EXPECT_THROW(sha256_file(f), InputError);
}

TEST(Provenance, EveryKeyIsPresent) {
  const auto j = provenance(3, "rocksph run --scheme 1");
  for (const char* k : {"version", "git_commit", "git_dirty", "source_dir", "compiler", "cxx_flags", "build_type",
                        "fp_flags", "sanitized", "libraries", "os", "cpu", "hardware_threads", "threads", "date_utc",
                        "command"})
    EXPECT_TRUE(j.contains(k)) << k;
  for (const char* k : {"eigen", "gsl", "nlohmann_json", "cli11", "openssl", "openmp"})
    EXPECT_TRUE(j.at("libraries").contains(k)) << k;
  EXPECT_EQ(j.at("threads"), 3);
  EXPECT_EQ(j.at("command"), "rocksph run --scheme 1");
  EXPECT_TRUE(std::regex_match(j.at("date_utc").get<std::string>(),
                               std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")));
  const auto commit = j.at("git_commit").get<std::string>();
  EXPECT_TRUE(commit == "unknown" || std::regex_match(commit, std::regex("[0-9a-f]{40}"))) << commit;
  EXPECT_TRUE(j.at("git_dirty").is_boolean() || j.at("git_dirty") == "unknown");
  EXPECT_GE(j.at("hardware_threads").get<int>(), 1);
}

TEST(Provenance, FloatingPointFlags) {
  const std::string s = fp_flags();
  EXPECT_NE(s.find("-ffp-contract=off"), std::string::npos) << s;
  EXPECT_NE(s.find("no -ffast-math"), std::string::npos) << s;
  EXPECT_NE(s.find("FLT_EVAL_METHOD=0"), std::string::npos) << s;
  EXPECT_NE(s.find("rounding=FE_TONEAREST"), std::string::npos) << s;
}

TEST(Provenance, NotAGitCheckout) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("rocksph_nogit." + std::to_string(::getpid()));
  fs::create_directories(dir);
  const char* old = std::getenv("ROCKSPH_SOURCE_DIR");
  const std::string saved = old ? old : "";
  ::setenv("ROCKSPH_SOURCE_DIR", dir.c_str(), 1);
  const auto j = provenance(1, "x");
  if (old) ::setenv("ROCKSPH_SOURCE_DIR", saved.c_str(), 1);
  else ::unsetenv("ROCKSPH_SOURCE_DIR");
  fs::remove_all(dir);
  EXPECT_EQ(j.at("git_commit"), "unknown");
  EXPECT_EQ(j.at("git_dirty"), "unknown");
}

}  // namespace
}  // namespace rocksph
