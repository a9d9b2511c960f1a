#pragma once
// One verification check: what it compares with what, and the verdict.
#include <string>
#include <vector>

namespace rocksph {

struct Check {
  std::string name;       // stable identifier, e.g. "p_wave_speed"
  double expected = 0;    // independent expected value (analytic or discretisation-corrected)
  double measured = 0;
  double tolerance = 0;   // absolute, in `unit`
  std::string unit;
  bool pass = false;
  std::string note;       // what is compared with what, and why this tolerance
};

// Fills pass = |measured - expected| <= tolerance (and finite).
Check make_check(std::string name, double expected, double measured, double tolerance, std::string unit,
                 std::string note);

}  // namespace rocksph
