#pragma once
// Numbers as text for notes, tables and messages. Each call names its printf pattern, so every
// output keeps the exact digits it was written with.
#include <cstdio>
#include <string>
#include <string_view>

namespace rocksph {

// snprintf(pattern, args...) into a string of whatever length it needs.
template <class... Args>
std::string printf_text(const char* pattern, Args... args) {
  char small[128];
  const int n = std::snprintf(small, sizeof small, pattern, args...);
  if (n < 0) return {};
  if (static_cast<std::size_t>(n) < sizeof small) return std::string(small, static_cast<std::size_t>(n));
  std::string out(static_cast<std::size_t>(n) + 1, '\0');
  // Its count is read, not dropped: g++ warns of truncation on a bounded call whose count is unused.
  if (std::snprintf(out.data(), out.size(), pattern, args...) != n) return {};
  out.resize(static_cast<std::size_t>(n));
  return out;
}

// v through a pattern of one double conversion; a NaN of either sign is "nan" (printf would give
// "-nan" for some).
std::string format_number(double v, const char* pattern);
// The same, with a NaN or an infinity written as `nonfinite` (a table's "-", "–" or "—").
std::string format_number(double v, const char* pattern, const char* nonfinite);

// v as an ostream writes it with 15 significant digits ("2.5", "3", "0.1"): for names and labels.
std::string short_number(double v);

// v with `digits` decimals (std::fixed).
std::string fixed(double v, int digits);

// Text for one cell of a Markdown pipe table: '|' escaped, a newline as a space.
std::string md_cell(std::string s);

// &, <, > and " as entities: for HTML text and attributes, and for XML (the gate's JUnit file).
std::string html_escape(std::string_view s);

}  // namespace rocksph
