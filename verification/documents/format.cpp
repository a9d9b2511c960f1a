#include "verification/documents/format.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <sstream>

namespace rocksph {

std::string printf_text(const char* pattern, ...) {
  std::va_list args, again;  // a va_list is used up by one pass; the retry reads its copy
  va_start(args, pattern);
  va_copy(again, args);
  std::string out(128, '\0');
  const int n = std::vsnprintf(out.data(), out.size(), pattern, args);
  va_end(args);
  bool ok = n >= 0;
  if (ok && static_cast<std::size_t>(n) >= out.size()) {
    out.assign(static_cast<std::size_t>(n) + 1, '\0');
    ok = std::vsnprintf(out.data(), out.size(), pattern, again) == n;
  }
  va_end(again);
  if (!ok) return {};
  out.resize(static_cast<std::size_t>(n));
  return out;
}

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

std::string md_cell(std::string s) {
  std::string out;
  for (char ch : s) {
    if (ch == '|') out += "\\|";
    else if (ch == '\n') out += ' ';
    else out += ch;
  }
  return out;
}

std::string html_escape(std::string_view s) {
  std::string o;
  for (char ch : s) {
    switch (ch) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += ch;
    }
  }
  return o;
}

}  // namespace rocksph
