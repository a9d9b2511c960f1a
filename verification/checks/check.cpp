#include "verification/checks/check.hpp"

#include <cmath>

namespace rocksph {

Check make_check(std::string name, double expected, double measured, double tolerance, std::string unit,
                 std::string note) {
  Check c{std::move(name), expected, measured, tolerance, std::move(unit), false, std::move(note)};
  c.pass = std::isfinite(measured) && std::abs(measured - expected) <= tolerance;
  return c;
}

}  // namespace rocksph
