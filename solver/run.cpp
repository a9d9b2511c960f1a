#include "solver/run.hpp"

#include <stdexcept>

namespace rocksph {
// Placeholder while the integrator is written (issue 3).
RunResult run_specimen(const RunParams&, int, const RunObserver&) {
  throw std::runtime_error("run_specimen: not built yet");
}
}  // namespace rocksph
