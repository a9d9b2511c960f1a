#include "verification/config.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "verification/atomic_file.hpp"

namespace rocksph {

namespace {

const char* platen_name(Platen p) { return p == Platen::bonded ? "bonded" : "frictionless"; }
const char* contact_name(Contact c) { return c == Contact::unilateral ? "unilateral" : "bilateral"; }

// Levenshtein distance, for "did you mean" on unknown keys.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diag = up;
    }
  }
  return row[b.size()];
}

[[noreturn]] void unknown_key(const std::string& field, const std::string& key,
                              const std::vector<std::string>& known) {
  std::string msg = "unknown key";
  std::size_t best = std::numeric_limits<std::size_t>::max();
  std::string suggestion;
  for (const auto& k : known) {
    std::size_t d = edit_distance(key, k);
    if (d < best) best = d, suggestion = k;
  }
  if (!suggestion.empty() && best <= std::max<std::size_t>(2, key.size() / 3)) {
    msg += " (did you mean \"" + suggestion + "\"?)";
  } else {
    msg += " (known:";
    for (std::size_t i = 0; i < known.size(); ++i) msg += (i ? ", " : " ") + known[i];
    msg += ")";
  }
  throw InputError(field, msg);
}

// One group of keys: each key knows how to read itself into the params.
class Group {
 public:
  Group(std::string name, const nlohmann::json& obj) : name_(std::move(name)), obj_(obj) {
    if (!obj_.is_object()) throw InputError(name_, "must be a JSON object");
  }

  void number(const char* key, double& out) {
    if (auto* v = find(key)) {
      if (!v->is_number()) throw InputError(field(key), "must be a number");
      out = v->get<double>();
    }
  }
  void integer(const char* key, int& out) {
    if (auto* v = find(key)) {
      if (!v->is_number_integer()) throw InputError(field(key), "must be an integer");
      if (v->is_number_unsigned()) {
        auto u = v->get<std::uint64_t>();
        if (u > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
          throw InputError(field(key), "integer out of range");
        out = static_cast<int>(u);
      } else {
        auto s = v->get<std::int64_t>();
        if (s < std::numeric_limits<int>::min() || s > std::numeric_limits<int>::max())
          throw InputError(field(key), "integer out of range");
        out = static_cast<int>(s);
      }
    }
  }
  void unsigned64(const char* key, std::uint64_t& out) {
    if (auto* v = find(key)) {
      if (!v->is_number_unsigned()) throw InputError(field(key), "must be a non-negative integer");
      out = v->get<std::uint64_t>();
    }
  }
  void boolean(const char* key, bool& out) {
    if (auto* v = find(key)) {
      if (!v->is_boolean()) throw InputError(field(key), "must be true or false");
      out = v->get<bool>();
    }
  }
  void platen(const char* key, Platen& out) {
    if (auto* v = find(key)) {
      const char* msg = "must be \"frictionless\" or \"bonded\"";
      if (!v->is_string()) throw InputError(field(key), msg);
      const auto& s = v->get_ref<const std::string&>();
      if (s == "frictionless") out = Platen::frictionless;
      else if (s == "bonded") out = Platen::bonded;
      else throw InputError(field(key), std::string(msg) + ", not \"" + s + "\"");
    }
  }
  void contact(const char* key, Contact& out) {
    if (auto* v = find(key)) {
      const char* msg = "must be \"bilateral\" or \"unilateral\"";
      if (!v->is_string()) throw InputError(field(key), msg);
      const auto& s = v->get_ref<const std::string&>();
      if (s == "bilateral") out = Contact::bilateral;
      else if (s == "unilateral") out = Contact::unilateral;
      else throw InputError(field(key), std::string(msg) + ", not \"" + s + "\"");
    }
  }
  // After every key has been declared: anything left over is unknown.
  void finish() const {
    for (const auto& [k, v] : obj_.items())
      if (std::find(known_.begin(), known_.end(), k) == known_.end()) unknown_key(field(k), k, known_);
  }

 private:
  std::string field(const std::string& key) const { return name_ + "." + key; }
  const nlohmann::json* find(const char* key) {
    known_.emplace_back(key);
    auto it = obj_.find(key);
    return it == obj_.end() ? nullptr : &*it;
  }
  std::string name_;
  const nlohmann::json& obj_;
  std::vector<std::string> known_;
};

}  // namespace

nlohmann::json params_to_json(const RunParams& p) {
  const auto& g = p.geometry;
  const auto& m = p.material;
  const auto& h = p.heterogeneity;
  const auto& l = p.loading;
  const auto& n = p.numerics;
  nlohmann::json j;
  j["geometry"] = {{"width", g.width},
                   {"height", g.height},
                   {"dx", g.dx},
                   {"h_over_dx", g.h_over_dx},
                   {"skin_over_dx", g.skin_over_dx},
                   {"lateral_roller", g.lateral_roller}};
  j["material"] = {{"density", m.density}, {"youngs", m.youngs}, {"poisson", m.poisson},
                   {"phi0_deg", m.phi0_deg}, {"phi1_deg", m.phi1_deg}, {"k1", m.k1},
                   {"k2", m.k2},           {"failure", m.failure}};
  j["heterogeneity"] = {{"weibull_m", h.weibull_m},
                        {"weibull_x0", h.weibull_x0},
                        {"mean_matched", h.mean_matched},
                        {"seed", h.seed},
                        {"uniform_cohesion", h.uniform_cohesion}};
  // Written only when set, for the reason given for loading.contact below.
  if (h.cell > 0) j["heterogeneity"]["cell"] = h.cell;
  j["loading"] = {{"platen_velocity", l.platen_velocity}, {"platen", platen_name(l.platen)}};
  // Written only when not the default: the goldens and every result from before the option have no
  // such key, and a missing key reads as bilateral, so they stay the same parameters key for key.
  if (l.contact != Contact::bilateral) j["loading"]["contact"] = contact_name(l.contact);
  if (l.bottom_contact != Contact::bilateral) j["loading"]["bottom_contact"] = contact_name(l.bottom_contact);
  j["numerics"] = {{"dt", n.dt},
                   {"steps", n.steps},
                   {"av_alpha", n.av_alpha},
                   {"av_beta", n.av_beta},
                   {"av_eta", n.av_eta},
                   {"gradient_correction", n.gradient_correction},
                   {"jaumann", n.jaumann},
                   {"curve_every", n.curve_every},
                   {"ae_bin", n.ae_bin}};
  return j;
}

RunParams params_from_json(const nlohmann::json& j, RunParams p) {
  if (!j.is_object()) throw InputError("config", "must be a JSON object");
  static const std::vector<std::string> groups{"geometry", "material", "heterogeneity", "loading", "numerics"};
  for (const auto& [k, v] : j.items())
    if (std::find(groups.begin(), groups.end(), k) == groups.end()) unknown_key(k, k, groups);

  if (auto it = j.find("geometry"); it != j.end()) {
    Group g("geometry", *it);
    g.number("width", p.geometry.width);
    g.number("height", p.geometry.height);
    g.number("dx", p.geometry.dx);
    g.number("h_over_dx", p.geometry.h_over_dx);
    g.number("skin_over_dx", p.geometry.skin_over_dx);
    g.boolean("lateral_roller", p.geometry.lateral_roller);
    g.finish();
  }
  if (auto it = j.find("material"); it != j.end()) {
    Group g("material", *it);
    g.number("density", p.material.density);
    g.number("youngs", p.material.youngs);
    g.number("poisson", p.material.poisson);
    g.number("phi0_deg", p.material.phi0_deg);
    g.number("phi1_deg", p.material.phi1_deg);
    g.number("k1", p.material.k1);
    g.number("k2", p.material.k2);
    g.boolean("failure", p.material.failure);
    g.finish();
  }
  if (auto it = j.find("heterogeneity"); it != j.end()) {
    Group g("heterogeneity", *it);
    g.number("weibull_m", p.heterogeneity.weibull_m);
    g.number("weibull_x0", p.heterogeneity.weibull_x0);
    g.boolean("mean_matched", p.heterogeneity.mean_matched);
    g.unsigned64("seed", p.heterogeneity.seed);
    g.number("uniform_cohesion", p.heterogeneity.uniform_cohesion);
    g.number("cell", p.heterogeneity.cell);
    g.finish();
  }
  if (auto it = j.find("loading"); it != j.end()) {
    Group g("loading", *it);
    g.number("platen_velocity", p.loading.platen_velocity);
    g.platen("platen", p.loading.platen);
    g.contact("contact", p.loading.contact);
    g.contact("bottom_contact", p.loading.bottom_contact);
    g.finish();
  }
  if (auto it = j.find("numerics"); it != j.end()) {
    Group g("numerics", *it);
    g.number("dt", p.numerics.dt);
    g.integer("steps", p.numerics.steps);
    g.number("av_alpha", p.numerics.av_alpha);
    g.number("av_beta", p.numerics.av_beta);
    g.number("av_eta", p.numerics.av_eta);
    g.boolean("gradient_correction", p.numerics.gradient_correction);
    g.boolean("jaumann", p.numerics.jaumann);
    g.integer("curve_every", p.numerics.curve_every);
    g.integer("ae_bin", p.numerics.ae_bin);
    g.finish();
  }
  validate(p);
  return p;
}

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

nlohmann::json read_json_file(const std::filesystem::path& path, const char* field, const std::string& field_prefix) {
  const std::string text = read_file(path, field);
  return parse_json(text, field, "in " + path.string(), field_prefix);
}

RunParams load_config(const std::filesystem::path& path, RunParams base) {
  return params_from_json(read_json_file(path, "config"), base);
}

bool params_equal(const RunParams& a, const RunParams& b) {
  const auto &ga = a.geometry, &gb = b.geometry;
  const auto &ma = a.material, &mb = b.material;
  const auto &ha = a.heterogeneity, &hb = b.heterogeneity;
  const auto &la = a.loading, &lb = b.loading;
  const auto &na = a.numerics, &nb = b.numerics;
  return ga.width == gb.width && ga.height == gb.height && ga.dx == gb.dx && ga.h_over_dx == gb.h_over_dx &&
         ga.skin_over_dx == gb.skin_over_dx && ga.lateral_roller == gb.lateral_roller && ma.density == mb.density && ma.youngs == mb.youngs &&
         ma.poisson == mb.poisson && ma.phi0_deg == mb.phi0_deg && ma.phi1_deg == mb.phi1_deg &&
         ma.k1 == mb.k1 && ma.k2 == mb.k2 && ma.failure == mb.failure && ha.weibull_m == hb.weibull_m &&
         ha.weibull_x0 == hb.weibull_x0 && ha.mean_matched == hb.mean_matched && ha.seed == hb.seed &&
         ha.uniform_cohesion == hb.uniform_cohesion && ha.cell == hb.cell && la.platen_velocity == lb.platen_velocity &&
         la.platen == lb.platen && la.contact == lb.contact && la.bottom_contact == lb.bottom_contact && na.dt == nb.dt && na.steps == nb.steps && na.av_alpha == nb.av_alpha &&
         na.av_beta == nb.av_beta && na.av_eta == nb.av_eta && na.gradient_correction == nb.gradient_correction &&
         na.jaumann == nb.jaumann && na.curve_every == nb.curve_every && na.ae_bin == nb.ae_bin;
}

}  // namespace rocksph
