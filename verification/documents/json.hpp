#pragma once
// The one JSON reader of rocksph: every JSON text it reads (files, --batch lines, documents) is parsed
// here, under limits that keep a hostile text from crashing or exhausting the process, and errors
// name the field. Echoes of a value in an error line are bounded.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "solver/errors.hpp"

namespace rocksph {

// The limits of every JSON text rocksph reads (files and --batch lines): deeper nesting would make
// the recursive parts of nlohmann::json (dump, ==) overflow the stack, so it is refused when parsed.
constexpr int kMaxJsonDepth = 64;

// Parses JSON text under the limits above. InputError(field, "...") when it does not parse, is nested
// deeper than kMaxJsonDepth, holds a key twice in one object, or holds a NUL byte (nlohmann would stop
// reading at it); `origin` (e.g. "in PATH") is appended to the message when not empty. The error's
// field is `field`, or, when the problem lies under a key, `field_prefix` + the dotted key path
// (e.g. "numerics.steps": a duplicated key or a value nested too deep).
nlohmann::json parse_json(std::string_view text, const std::string& field, const std::string& origin = "",
                          const std::string& field_prefix = "");

// A JSON value for an error message: compact, invalid UTF-8 replaced, at most `max` bytes (longer
// values are cut and end in "...").
std::string json_echo(const nlohmann::json& v, std::size_t max = 80);

// The member `key` of the object j, or InputError naming where: `at` when j is not an object,
// "at.key" when the member is missing. The readers of documents check their fields through it.
const nlohmann::json& json_member(const nlohmann::json& j, const char* key, const std::string& at);

// InputError("schema", ...) unless doc is an object whose "schema" is exactly `schema`: the first
// check of every versioned document rocksph reads back (result.json, a golden, tolerances.json).
void require_schema(const nlohmann::json& doc, const char* schema);

// A nlohmann::json exception's message without its "[json.exception.type_error.302] " tag.
std::string json_error_text(const std::exception& e);

// Reads a document rocksph wrote and reads back (a study, a golden, a committed reference document)
// through `read`. Its readers take fields with at() and get<>(), so a field missing or of another
// type raises a nlohmann::json exception: that becomes InputError(field, "FILE: not as this build
// writes it (why)"), exit 2 naming the file, where it once reached the user raw, "[json.exception...]"
// with exit 1 (issue 24).
template <class Read>
decltype(auto) read_document(const std::string& file, const std::string& field, Read&& read) {
  try {
    return read();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(field, file + ": not as this build writes it (" + json_error_text(e) + ")");
  }
}

// Parses a JSON file (read_file, then parse_json). InputError(field, "cannot read PATH") when
// missing, unreadable or too large, InputError(field, "malformed JSON at byte N: ...") when it does not
// parse; duplicated keys and nesting deeper than kMaxJsonDepth are refused naming the key.
nlohmann::json read_json_file(const std::filesystem::path& path, const char* field = "config",
                              const std::string& field_prefix = "");

}  // namespace rocksph
