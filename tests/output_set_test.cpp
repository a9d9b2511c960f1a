#include "verification/documents/output_set.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "solver/params.hpp"
#include "verification/documents/atomic_file.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "rocksph_output_set.XXXXXX").string();
    path = ::mkdtemp(tmpl.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Names beside DIR that are not DIR itself: what a set leaves behind in its parent.
int siblings(const fs::path& parent) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(parent))
    if (e.path().filename() != "out") ++n;
  return n;
}

TEST(OutputSet, ReplacesTheSetAndKeepsOtherFiles) {
  TempDir t;
  const fs::path dir = t.path / "out";
  write_file_atomic(dir / "a.txt", "old a");
  write_file_atomic(dir / "b.txt", "old b");
  write_file_atomic(dir / "notes.md", "mine");
  write_file_atomic(dir / "sub" / "kept.txt", "kept");
  {
    OutputSet set(dir, {"a.txt", "b.txt"});
    set.write("a.txt", "new a");
    set.write("b.txt", "new b");
    EXPECT_EQ(read_file(dir / "a.txt"), "old a");  // nothing visible before the commit
    set.commit();
  }
  EXPECT_EQ(read_file(dir / "a.txt"), "new a");
  EXPECT_EQ(read_file(dir / "b.txt"), "new b");
  EXPECT_EQ(read_file(dir / "notes.md"), "mine");
  EXPECT_EQ(read_file(dir / "sub" / "kept.txt"), "kept");
  EXPECT_EQ(siblings(t.path), 0);
}

TEST(OutputSet, UncommittedLeavesTheOldSet) {
  TempDir t;
  const fs::path dir = t.path / "out";
  write_file_atomic(dir / "a.txt", "old a");
  {
    OutputSet set(dir, {"a.txt", "b.txt"});
    set.write("a.txt", "new a");
  }
  EXPECT_EQ(read_file(dir / "a.txt"), "old a");
  EXPECT_FALSE(fs::exists(dir / "b.txt"));
  EXPECT_EQ(siblings(t.path), 0);
}

TEST(OutputSet, AFailedFirstCommandLeavesNoFolder) {
  TempDir t;
  { OutputSet set(t.path / "out", {"a.txt"}); }
  EXPECT_FALSE(fs::exists(t.path / "out"));
}

TEST(OutputSet, SecondWriterIsRefusedWithThePid) {
  TempDir t;
  const fs::path dir = t.path / "out";
  OutputSet first(dir, {"a.txt"});
  // flock is per open file: another process (a fork) must be refused; the message names the holder.
  const pid_t child = ::fork();
  if (child == 0) {
    try {
      OutputSet second(dir, {"a.txt"});
      ::_exit(1);
    } catch (const InputError& e) {
      const std::string what = e.what();
      const bool ok = what.find("--out") != std::string::npos &&
                      what.find("is being written by another rocksph process (pid " + std::to_string(::getppid()) + ")") !=
                          std::string::npos;
      ::_exit(ok ? 0 : 2);
    }
    ::_exit(3);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  first.write("a.txt", "first");
  first.commit();
  EXPECT_EQ(read_file(dir / "a.txt"), "first");
}

TEST(OutputSet, LockIsReleasedAndKeptAcrossTheSwap) {
  TempDir t;
  const fs::path dir = t.path / "out";
  {
    OutputSet a(dir, {"a.txt"});
    a.write("a.txt", "1");
    a.commit();
  }
  OutputSet b(dir, {"a.txt"});  // the first released its lock
  b.write("a.txt", "2");
  b.commit();
  const pid_t child = ::fork();
  if (child == 0) {
    try {
      OutputSet c(dir, {"a.txt"});  // b still holds it, through the swapped-in folder
      ::_exit(1);
    } catch (const InputError&) {
      ::_exit(0);
    }
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

TEST(OutputSet, StaleStagingOfAKilledProcessIsRemoved) {
  TempDir t;
  const fs::path dir = t.path / "out";
  fs::create_directories(dir);
  fs::create_directories(t.path / ".out.rocksph-new.abcdef" / "vtk");
  write_file_atomic(t.path / ".outer.rocksph-new.abcdef", "not ours");
  {
    OutputSet set(dir, {"a.txt"});
    set.write("a.txt", "x");
    set.commit();
  }
  EXPECT_FALSE(fs::exists(t.path / ".out.rocksph-new.abcdef"));
  EXPECT_TRUE(fs::exists(t.path / ".outer.rocksph-new.abcdef"));
}

TEST(OutputSet, SymlinkedFolderKeepsItsLink) {
  TempDir t;
  fs::create_directories(t.path / "real");
  fs::create_directory_symlink(t.path / "real", t.path / "link");
  {
    OutputSet set(t.path / "link", {"a.txt"});
    set.write("a.txt", "x");
    set.commit();
  }
  EXPECT_TRUE(fs::is_symlink(t.path / "link"));
  EXPECT_EQ(read_file(t.path / "real" / "a.txt"), "x");
}

TEST(OutputSet, UnwritableFolderIsAnInputError) {
  TempDir t;
  write_file_atomic(t.path / "a_file", "");
  EXPECT_THROW(OutputSet(t.path / "a_file" / "run", {"a.txt"}), InputError);
}

}  // namespace
}  // namespace rocksph
