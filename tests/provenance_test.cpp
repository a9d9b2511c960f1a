#include "verification/documents/provenance.hpp"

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

// The recorded flags are the ones the build passes (one CMake list, cmake/provenance.cmake), and the
// compiler's own macros agree: no fast-math in the normal build, optimised in Release.
TEST(Provenance, RecordedFlagsAreTheBuildsFlags) {
  const auto j = provenance(1, "test");
  const std::string flags = j.at("cxx_flags").get<std::string>();
  for (const char* f : {"-ffp-contract=off", "-fno-fast-math", "-fno-trapping-math", "-fno-math-errno"})
    EXPECT_NE(flags.find(f), std::string::npos) << f << " not in " << flags;
  EXPECT_EQ(flags.find("-ffast-math"), std::string::npos) << flags;
  EXPECT_EQ(flags.find("-ffp-contract=fast"), std::string::npos) << flags;
  ASSERT_TRUE(j.contains("compiler_macros"));
  const auto& m = j.at("compiler_macros");
  EXPECT_EQ(m.at("__FAST_MATH__"), false);
  EXPECT_EQ(m.at("__FINITE_MATH_ONLY__"), 0);
  EXPECT_EQ(m.at("__NO_MATH_ERRNO__"), true);  // -fno-math-errno reached the compiler
  EXPECT_EQ(m.at("__FLT_EVAL_METHOD__"), 0);
  EXPECT_TRUE(m.at("__VERSION__").is_string());
  for (const char* k : {"__OPTIMIZE__", "__FMA__", "__FP_FAST_FMA", "__AVX2__", "__SANITIZE_ADDRESS__"})
    EXPECT_TRUE(m.at(k).is_boolean()) << k;
  if (j.at("build_type") == "Release") {
    EXPECT_EQ(m.at("__OPTIMIZE__"), true);
  }
  EXPECT_EQ(m.at("__SANITIZE_ADDRESS__"), j.at("sanitized"));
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
