#pragma once
// Numbers as text for notes, tables and messages. Each call names its printf pattern, so every
// output keeps the exact digits it was written with.
#include <string>
#include <string_view>

namespace rocksph {

// Whether text is a decimal number as the command line reads one: [-+]? (digits [. digits*] | .
// digits) [(e|E) [-+]? digits]; no hexadecimal, inf, nan or blanks. A scan, not std::regex, which
// recurses per character (a 50,000-digit argument overflowed the stack, issue 24).
bool decimal_number_text(std::string_view s);

// snprintf(pattern, ...) into a string of whatever length it needs. Compiled once in format.cpp,
// so the compiler checks each call's arguments against its pattern (the format attribute) but does
// not guess at the length of a text the function sizes for itself (g++ 12 warned of truncations
// into the first buffer that the retry mends).
std::string printf_text(const char* pattern, ...) __attribute__((format(printf, 1, 2)));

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
