#pragma once
// A long job's progress lines. The layers that run long jobs (the ensemble, the gate's calibration,
// the convergence study, the paper's reproduction) take one of these and never print: the command
// line decides where the lines go (cli/command.hpp: stderr, "COMMAND: line"), a test may collect
// them, and an empty one says nothing.
#include <functional>
#include <string>

namespace rocksph {

using Say = std::function<void(const std::string&)>;

}  // namespace rocksph
