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
  char small[128];  // most texts fit: a number, a table cell, a line of a note
  const int n = std::vsnprintf(small, sizeof small, pattern, args);
  va_end(args);
  std::string out;
  if (n >= 0 && static_cast<std::size_t>(n) < sizeof small) {
    out.assign(small, static_cast<std::size_t>(n));
  } else if (n >= 0) {
    out.assign(static_cast<std::size_t>(n) + 1, '\0');
    if (std::vsnprintf(out.data(), out.size(), pattern, again) == n)
      out.resize(static_cast<std::size_t>(n));
    else
      out.clear();
  }
  va_end(again);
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

bool decimal_number_text(std::string_view s) {
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t from = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i - from;
  };
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  const std::size_t whole = digits();
  std::size_t fraction = 0;
  if (i < s.size() && s[i] == '.') {
    ++i;
    fraction = digits();
  }
  if (whole == 0 && fraction == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
    if (digits() == 0) return false;
  }
  return i == s.size();
}

}  // namespace rocksph
