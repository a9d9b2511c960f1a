#pragma once
// The parameter table (solver/parameter_table.hpp) as the README's Markdown reference.
#include <string>

namespace rocksph {

// One row per parameter (| parameter | kind | default | unit | range | description |), each line
// ending in '\n'. The README's section "Parameter reference" holds exactly this text
// (tests/parameter_reference_test.cpp), and `rocksph params` prints it.
std::string parameter_reference_markdown();

}  // namespace rocksph
