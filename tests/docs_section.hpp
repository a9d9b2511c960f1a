#pragma once
// The lines of a docs page between two marker lines: the generated sections (the parameter
// reference, the rule reference) that a test holds to the text the command prints.
#include <filesystem>
#include <fstream>
#include <string>

namespace rocksph {

inline std::string docs_section(const char* page, const char* begin, const char* end) {
  std::ifstream in(std::filesystem::path(ROCKSPH_SOURCE_DIR) / "docs" / page);
  std::string line, section;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind(end, 0) == 0) return section;
    if (inside) section += line + "\n";
    if (line.rfind(begin, 0) == 0) inside = true;
  }
  return "(no section between \"" + std::string(begin) + "\" and \"" + end + "\")";
}

}  // namespace rocksph
