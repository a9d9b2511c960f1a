// The reference folder's resolution order and digest.
#include "verification/documents/reference_dir.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "solver/params.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/documents/provenance.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;

struct TempDirReferenceDir {
  fs::path path;
  TempDirReferenceDir() {
    std::string tmpl = (fs::temp_directory_path() / "rocksph_reference.XXXXXX").string();
    path = fs::canonical(::mkdtemp(tmpl.data()));
  }
  ~TempDirReferenceDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Sets (or unsets, value nullptr) an environment variable for the scope.
struct Env {
  std::string name, saved;
  bool had;
  Env(const char* n, const char* value) : name(n) {
    const char* old = std::getenv(n);
    had = old != nullptr;
    if (had) saved = old;
    if (value) ::setenv(n, value, 1);
    else ::unsetenv(n);
  }
  ~Env() {
    if (had) ::setenv(name.c_str(), saved.c_str(), 1);
    else ::unsetenv(name.c_str());
  }
};

TEST(ReferenceDir, OptionThenEnvironmentThenSourceTree) {
  TempDirReferenceDir a, b;
  Env src("ROCKSPH_SOURCE_DIR", ROCKSPH_SOURCE_DIR);
  {
    Env env("ROCKSPH_REFERENCE_DIR", nullptr);
    const ReferenceDir r = reference_dir();
    EXPECT_EQ(r.chosen_by, "source tree");  // the test binary is not installed
    EXPECT_EQ(r.path, fs::canonical(fs::path(ROCKSPH_SOURCE_DIR) / "reference"));
  }
  Env env("ROCKSPH_REFERENCE_DIR", b.path.c_str());
  EXPECT_EQ(reference_dir().chosen_by, "environment");
  EXPECT_EQ(reference_dir().path, b.path);
  set_reference_option(a.path.string());
  EXPECT_EQ(reference_dir().chosen_by, "option");
  EXPECT_EQ(reference_dir().path, a.path);
  EXPECT_EQ(reference_provenance().at("chosen_by"), "option");
  EXPECT_EQ(reference_provenance().at("path"), a.path.string());
  set_reference_option("");
}

// A folder whose name is not UTF-8 cannot be written into a provenance block: refused by its name,
// not as nlohmann's [json.exception.type_error.316] (issue 24), even when the folder exists.
TEST(ReferenceDir, ANameThatIsNotUtf8NamesTheOptionOrVariable) {
  TempDirReferenceDir t;
  const fs::path odd = t.path / "R\xe9" "f";  // split: "\xe9f" would be one (out of range) escape
  fs::create_directories(odd);
  Env env("ROCKSPH_REFERENCE_DIR", odd.c_str());
  try {
    reference_dir();
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "ROCKSPH_REFERENCE_DIR");
    EXPECT_NE(e.reason.find("UTF-8"), std::string::npos) << e.reason;
  }
  set_reference_option(odd.string());
  try {
    reference_dir();
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "--reference");
  }
  set_reference_option("");
}

TEST(ReferenceDir, AFolderThatIsNotThereNamesTheOptionOrVariable) {
  TempDirReferenceDir t;
  set_reference_option((t.path / "missing").string());
  try {
    reference_dir();
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--reference"), std::string::npos) << e.what();
  }
  set_reference_option("");
  Env env("ROCKSPH_REFERENCE_DIR", (t.path / "missing").c_str());
  try {
    reference_dir();
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ROCKSPH_REFERENCE_DIR"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(reference_provenance().contains("error"));  // provenance still made
}

TEST(ReferenceDir, DigestCoversNamesAndContents) {
  TempDirReferenceDir t;
  write_file_atomic(t.path / "tolerances.json", "{}");
  write_file_atomic(t.path / "golden" / "scheme1.json", "1");
  const std::string d = reference_digest(t.path);
  EXPECT_EQ(d.size(), 64u);
  EXPECT_EQ(reference_digest(t.path), d);
  write_file_atomic(t.path / "golden" / "scheme1.json", "2");
  const std::string d2 = reference_digest(t.path);
  EXPECT_NE(d2, d);
  fs::rename(t.path / "golden" / "scheme1.json", t.path / "golden" / "scheme2.json");
  EXPECT_NE(reference_digest(t.path), d2);
}

TEST(ReferenceDir, ProvenanceRecordsTheFolder) {
  Env src("ROCKSPH_SOURCE_DIR", ROCKSPH_SOURCE_DIR);
  Env env("ROCKSPH_REFERENCE_DIR", nullptr);
  const auto j = provenance(1, "x");
  ASSERT_TRUE(j.contains("reference"));
  EXPECT_EQ(j["reference"].at("chosen_by"), "source tree");
  EXPECT_EQ(j["reference"].at("sha256").get<std::string>().size(), 64u);
  EXPECT_GT(j["reference"].at("files").get<long>(), 3);
}

TEST(ReferenceDir, TheTestBinaryRunsFromItsBuildTree) {
  Env src("ROCKSPH_SOURCE_DIR", nullptr);
  EXPECT_TRUE(runs_from_build_tree());
}

}  // namespace
}  // namespace rocksph
