// Rendering goes through temporaries made exclusively: a file or symlink planted at a guessable
// name is never written through, and nothing temporary is left.
#include "verification/report/gnuplot.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "verification/documents/atomic_file.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;

TEST(Gnuplot, NeverWritesThroughAPlantedTemporary) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  std::string tmpl = (fs::temp_directory_path() / "rocksph_gnuplot.XXXXXX").string();
  const fs::path root = ::mkdtemp(tmpl.data());
  const fs::path dir = root / "figures";
  fs::create_directories(dir);
  write_file_atomic(root / "victim.txt", "keep me");
  const std::string pid = std::to_string(::getpid());
  fs::create_symlink(root / "victim.txt", dir / ("fig.png.tmp." + pid));
  fs::create_symlink(root / "victim.txt", dir / ("fig.log.tmp." + pid));
  Gnuplot g(dir, "the test");
  const fs::path png = g.render("fig", 200, 150, "# test\n", "plot x\n");
  EXPECT_TRUE(fs::is_regular_file(png));
  EXPECT_GT(fs::file_size(png), 0u);
  EXPECT_EQ(read_file(root / "victim.txt"), "keep me");
  int left = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp.") != std::string::npos && name.find(pid) == std::string::npos) ++left;  // ours, not planted
  }
  EXPECT_EQ(left, 0);
  fs::remove_all(root);
}

}  // namespace
}  // namespace rocksph
