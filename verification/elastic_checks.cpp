#include "verification/elastic_checks.hpp"

namespace rocksph {
// Placeholder while the solver is written (issue 3).
std::vector<Check> elastic_checks(int, const RunParams&) { return {}; }
}  // namespace rocksph
