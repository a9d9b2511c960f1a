#include "verification/format.hpp"

#include <cmath>
#include <sstream>

namespace rocksph {

std::string format_number(double v, const char* pattern) {
  if (std::isnan(v)) return "nan";
  return printf_text(pattern, v);
}

std::string format_number(double v, const char* pattern, const char* nonfinite) {
  if (!std::isfinite(v)) return nonfinite;
  return printf_text(pattern, v);
}

std::string short_number(double v) {
  std::ostringstream os;
  os.precision(15);
  os << v;
  return os.str();
}

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(digits);
  os << v;
  return os.str();
}

}  // namespace rocksph
