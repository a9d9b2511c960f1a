#include "verification/documents/parameter_reference.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "docs_section.hpp"
#include "solver/parameter_table.hpp"

namespace rocksph {
namespace {

std::string committed_parameter_reference() { return rocksph::docs_section("parameters.md", "<!-- parameter reference: begin", "<!-- parameter reference: end"); }

// docs/parameters.md cannot drift from the table: regenerate it with `rocksph params`.
TEST(ParameterReference, DocsSectionIsTheGeneratedTable) {
  EXPECT_EQ(committed_parameter_reference(), parameter_reference_markdown())
      << "docs/parameters.md's parameter reference differs from the table: paste the output of `rocksph params` "
         "between its markers";
}

TEST(ParameterReference, OneRowPerParameter) {
  const std::string md = parameter_reference_markdown();
  std::istringstream in(md);
  std::string line;
  std::size_t rows = 0;
  while (std::getline(in, line)) rows += line.rfind("| `", 0) == 0;
  EXPECT_EQ(rows, parameter_table().size());
  EXPECT_NE(md.find("| `numerics.steps` | integer | 9000 |  | [0, 1e8] | number of time steps |\n"), std::string::npos);
  EXPECT_NE(md.find("| `loading.contact` | bilateral \\| unilateral | bilateral |"), std::string::npos);
  EXPECT_NE(md.find("| `heterogeneity.cell` | number | 0 | m | >= 0 (0 = one draw per particle) |"), std::string::npos);
}

}  // namespace
}  // namespace rocksph
