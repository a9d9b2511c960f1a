#include "verification/report/alternatives_section.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace rocksph {
namespace {

namespace fs = std::filesystem;

// The committed study (reference/alternatives) makes the report's section: its table with the
// unilateral reading as a row, and the finding.
TEST(AlternativesSection, ReadsTheCommittedStudy) {
  const ReportSection s = alternatives_report_section(fs::path(ROCKSPH_SOURCE_DIR) / "reference" / "alternatives");
  EXPECT_FALSE(s.title.empty());
  EXPECT_NE(s.markdown.find("| unilateral_platens |"), std::string::npos);
  EXPECT_NE(s.markdown.find("| variant | what it tests |"), std::string::npos);
  EXPECT_EQ(s.markdown.find("# Alternatives study"), std::string::npos) << "the study's title line is the section's";
  EXPECT_NE(s.markdown.find("491"), std::string::npos) << "the finding states the paper's scheme-4 AE";
}

TEST(AlternativesSection, MissingStudySaysSo) {
  const fs::path dir = fs::temp_directory_path() / ("rocksph_alt_test." + std::to_string(::getpid()));
  fs::create_directories(dir);
  const ReportSection none = alternatives_report_section(dir);
  EXPECT_NE(none.markdown.find("No committed study result"), std::string::npos);
  std::ofstream(dir / "study.md") << "# Alternatives study: 3 seeds\n\n| variant | what it tests |\n";
  std::ofstream(dir / "findings.md") << "The finding.\n";
  const ReportSection some = alternatives_report_section(dir);
  EXPECT_EQ(some.markdown.find("No committed study result"), std::string::npos);
  EXPECT_EQ(some.markdown.find("# Alternatives study"), std::string::npos);
  EXPECT_NE(some.markdown.find("| variant | what it tests |\n\nThe finding.\n"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rocksph
