// Atomic writes never write through a planted file or symlink, and every read is bounded.
#include "verification/documents/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "solver/params.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / (name + "." + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(AtomicFile, NeverWritesThroughAPlantedSymlink) {
  const fs::path d = temp_dir("rocksph_atomic_symlink");
  const fs::path victim = d / "victim.txt";
  { std::ofstream(victim) << "precious"; }
  // The name an attacker could predict: PATH.tmp.<pid> (the old scheme), and a few variants.
  const fs::path target = d / "curve.csv";
  for (const std::string& suffix : {".tmp." + std::to_string(::getpid()), std::string(".tmp"), std::string(".tmp.0")}) {
    fs::path link = target;
    link += suffix;
    fs::create_symlink(victim, link);
  }
  write_file_atomic(target, "step,strain\n");
  EXPECT_EQ(slurp(victim), "precious");
  EXPECT_EQ(slurp(target), "step,strain\n");
  EXPECT_FALSE(fs::is_symlink(target));
  // No temporary left behind besides the planted links.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(d)) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 5);  // victim, target, three planted links
  fs::remove_all(d);
}

TEST(AtomicFile, TemporaryNamesAreUnpredictableAndFresh) {
  const fs::path d = temp_dir("rocksph_atomic_fresh");
  for (int i = 0; i < 20; ++i) write_file_atomic(d / "a.txt", std::to_string(i));
  EXPECT_EQ(slurp(d / "a.txt"), "19");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
  fs::remove_all(d);
}

TEST(AtomicFile, ReadsAreBounded) {
  const fs::path d = temp_dir("rocksph_atomic_read");
  { std::ofstream(d / "big.txt") << std::string(5000, 'x'); }
  EXPECT_EQ(read_file(d / "big.txt", "config").size(), 5000u);
  try {
    read_file(d / "big.txt", "config", 4096);
    FAIL() << "a file over the cap was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "config");
    EXPECT_NE(std::string(e.what()).find("larger than 4096 bytes"), std::string::npos) << e.what();
  }
  // An endless file (no size to stat) is cut at the cap too, not read until memory runs out.
  try {
    read_file("/dev/zero", "config", 1 << 20);
    FAIL() << "/dev/zero was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than"), std::string::npos) << e.what();
  }
  try {
    read_file(d, "config");
    FAIL() << "a directory was read as a file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos) << e.what();
  }
  fs::remove_all(d);
}

// An output that write_file_atomic could not write is refused up front, naming the option, and a
// writable one is left as it was (no file made, no temporary left).
TEST(AtomicFile, AnOutputThatCannotBeWrittenIsRefusedBeforehand) {
  const fs::path d = temp_dir("rocksph_atomic_check");
  { std::ofstream(d / "afile") << "x"; }
  fs::create_directories(d / "folder");
  for (const fs::path& bad : {d / "afile" / "out.json", d / "folder"}) {
    try {
      check_can_write_file(bad, "--out");
      ADD_FAILURE() << bad << " was taken for writable";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field, "--out");
    }
  }
  check_can_write_file(d / "new" / "out.json", "--out");
  EXPECT_FALSE(fs::exists(d / "new" / "out.json"));
  EXPECT_TRUE(fs::is_empty(d / "new"));
  // A bare file name, in the working folder, that does not exist yet.
  const fs::path here = fs::current_path();
  fs::current_path(d);
  EXPECT_NO_THROW(check_can_write_file("bare.json", "--out"));
  fs::current_path(here);
  EXPECT_FALSE(fs::exists(d / "bare.json"));
  fs::remove_all(d);
}

}  // namespace
}  // namespace rocksph
