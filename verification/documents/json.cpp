#include "verification/documents/json.hpp"

#include <algorithm>
#include <vector>

#include "solver/errors.hpp"
#include "verification/documents/atomic_file.hpp"

namespace rocksph {

namespace {
// At most `max` bytes of `s`, one line, valid UTF-8 (invalid bytes and control characters escaped).
std::string bounded_text(const std::string& s, std::size_t max) {
  std::string q = nlohmann::json(s.substr(0, max)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  q = q.substr(1, q.size() - 2);
  return s.size() > max ? q + "..." : q;
}
}  // namespace

std::string json_echo(const nlohmann::json& v, std::size_t max) {
  // Bounded first: a huge array or string is cut element by element, never dumped whole.
  std::string out;
  if (v.is_array() || v.is_object()) {
    out = v.is_array() ? "[" : "{";
    bool first = true;
    for (auto it = v.begin(); it != v.end() && out.size() <= max; ++it) {
      if (!first) out += ",";
      first = false;
      if (v.is_object()) out += nlohmann::json(it.key()).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + ":";
      out += json_echo(*it, max);
    }
    out += v.is_array() ? "]" : "}";
  } else if (v.is_string()) {
    const auto& s = v.get_ref<const std::string&>();
    out = nlohmann::json(s.substr(0, max + 1)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  } else {
    out = v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
  if (out.size() > max) out = out.substr(0, max) + "...";
  return out;
}

nlohmann::json parse_json(std::string_view text, const std::string& field, const std::string& origin,
                          const std::string& field_prefix) {
  using json = nlohmann::json;
  auto with_origin = [&](std::string msg) { return origin.empty() ? msg : msg + " (" + origin + ")"; };
  if (const auto nul = text.find('\0'); nul != std::string_view::npos)
    throw InputError(field, with_origin("NUL byte at byte " + std::to_string(nul) + " (not JSON text)"));
  // The open objects, each with its keys so far and the key whose value is being read.
  struct Frame {
    bool object = false;
    std::vector<std::string> keys;
    std::string key;
  };
  std::vector<Frame> stack;
  auto key_path = [&]() {
    std::string p;
    for (const auto& f : stack)
      if (f.object && !f.key.empty()) p += (p.empty() ? "" : ".") + f.key;
    if (p.size() > 200) p = p.substr(0, 200) + "...";
    return p;
  };
  auto keyed_field = [&]() {
    const std::string p = key_path();
    return p.empty() ? field : field_prefix + p;
  };
  json::parser_callback_t cb = [&](int depth, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        if (depth + 1 > kMaxJsonDepth)
          throw InputError(keyed_field(), with_origin("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels"));
        stack.push_back({event == json::parse_event_t::object_start, {}, {}});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!stack.empty()) stack.pop_back();
        break;
      case json::parse_event_t::key: {
        Frame& f = stack.back();
        f.key = parsed.get<std::string>();
        if (std::find(f.keys.begin(), f.keys.end(), f.key) != f.keys.end())
          throw InputError(keyed_field(), with_origin("duplicated key"));
        f.keys.push_back(f.key);
        break;
      }
      case json::parse_event_t::value:
        break;
    }
    return true;
  };
  try {
    return json::parse(text.begin(), text.end(), cb);
  } catch (const json::parse_error& e) {
    // nlohmann's message starts with "[json.exception.parse_error.101] parse error at ...: "; keep the detail.
    std::string detail = e.what();
    if (auto pos = detail.find("] "); pos != std::string::npos) detail = detail.substr(pos + 2);
    if (auto pos = detail.find(": "); pos != std::string::npos && detail.rfind("parse error", 0) == 0)
      detail = detail.substr(pos + 2);
    // The detail quotes the last token read: bounded, and valid UTF-8 for the JSON error lines of --batch.
    detail = bounded_text(detail, 200);
    throw InputError(field, with_origin("malformed JSON at byte " + std::to_string(e.byte) + ": " + detail));
  } catch (const json::out_of_range& e) {
    // A number beyond the doubles (1e400): nlohmann reports it as out_of_range 406.
    std::string detail = e.what();
    if (auto pos = detail.find("] "); pos != std::string::npos) detail = detail.substr(pos + 2);
    detail = bounded_text(detail, 200);
    throw InputError(keyed_field(), with_origin(detail));
  }
}

std::string json_error_text(const std::exception& e) {
  const std::string what = e.what();
  const std::size_t tag = what.rfind("[json.exception.", 0) == 0 ? what.find("] ") : std::string::npos;
  return tag == std::string::npos ? what : what.substr(tag + 2);
}

const nlohmann::json& json_member(const nlohmann::json& j, const char* key, const std::string& at) {
  if (!j.is_object()) throw InputError(at, "not an object");
  auto it = j.find(key);
  if (it == j.end()) throw InputError(at + "." + key, "missing");
  return *it;
}

void require_schema(const nlohmann::json& doc, const char* schema) {
  if (!doc.is_object()) throw InputError("schema", "the document is not a JSON object");
  const auto it = doc.find("schema");
  if (it == doc.end()) throw InputError("schema", std::string("missing (expected \"") + schema + "\")");
  if (!it->is_string() || it->get<std::string>() != schema)
    throw InputError("schema", std::string("expected \"") + schema + "\", got " + json_echo(*it));
}

nlohmann::json read_json_file(const std::filesystem::path& path, const char* field, const std::string& field_prefix) {
  const std::string text = read_file(path, field);
  return parse_json(text, field, "in " + path.string(), field_prefix);
}

}  // namespace rocksph
