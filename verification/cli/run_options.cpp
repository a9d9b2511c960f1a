#include "verification/cli/run_options.hpp"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <charconv>
#include <system_error>

#include "verification/documents/config.hpp"
#include "verification/checks/paper.hpp"

namespace rocksph {

std::uint64_t parse_seed(const std::string& text, const std::string& option) {
  std::uint64_t v = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  auto [ptr, ec] = std::from_chars(b, e, v);
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(*b)) || ec != std::errc{} || ptr != e)
    throw InputError(option, "must be an integer in [0, 2^64), not \"" + text + "\"");
  return v;
}

std::uint64_t parse_byte_size(const std::string& text, const std::string& option) {
  const char* b = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(b, &end);
  double unit = 1;
  std::string suffix(end);
  if (suffix.size() == 1 || (suffix.size() == 2 && (suffix[1] == 'B' || suffix[1] == 'b'))) {
    switch (std::toupper(static_cast<unsigned char>(suffix[0]))) {
      case 'K': unit = 1024.0; break;
      case 'M': unit = 1024.0 * 1024; break;
      case 'G': unit = 1024.0 * 1024 * 1024; break;
      case 'T': unit = 1024.0 * 1024 * 1024 * 1024; break;
      default: unit = 0;
    }
  } else if (!suffix.empty()) {
    unit = 0;
  }
  const double bytes = v * unit;
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0])) || errno == ERANGE || unit == 0 ||
      !(bytes >= 1 && bytes < 1.8e19))
    throw InputError(option, "must be a size in bytes such as 500000, 64K, 2M or 1.5G, not \"" + text.substr(0, 40) + "\"");
  return static_cast<std::uint64_t>(bytes);
}

RunParams config_params(const RunOptions& o, bool* config_sets_shape) {
  if (o.max_memory) set_memory_limit(parse_byte_size(*o.max_memory, "--max-memory"));
  RunParams params;
  bool sets_shape = false;
  if (!o.config.empty()) {
    nlohmann::json cfg = read_json_file(o.config, "config");
    params = read_params(cfg);  // validated once, with the options over it (validate_options)
    if (cfg.is_object()) {
      auto h = cfg.find("heterogeneity");
      sets_shape = h != cfg.end() && h->is_object() &&
                   (h->contains("weibull_m") || h->value("uniform_cohesion", 0.0) > 0.0);
    }
  }
  if (config_sets_shape) *config_sets_shape = sets_shape;
  if (o.steps) {
    if (*o.steps < 0) throw InputError("--steps", "must be >= 0, not " + std::to_string(*o.steps));
    params.numerics.steps = *o.steps;
  }
  if (o.seed) params.heterogeneity.seed = parse_seed(*o.seed, "--seed");
  return params;
}

void validate_options(const RunParams& p, const RunOptions& o) {
  try {
    validate(p);
  } catch (const InputError& e) {
    struct Map {
      const char* field;
      const char* option;
      bool set;
    };
    const Map maps[] = {{"numerics.steps", "--steps", o.steps.has_value()},
                        {"heterogeneity.weibull_m", "--m", o.m.has_value()},
                        {"heterogeneity.seed", "--seed", o.seed.has_value()}};
    for (const auto& m : maps) {
      if (m.set && e.field == m.field) throw InputError(m.option, e.reason + " (" + m.field + ")");
    }
    throw;
  }
}

RunParams run_params(const RunOptions& o) {
  bool config_sets_shape = false;
  RunParams params = config_params(o, &config_sets_shape);
  if (o.scheme && o.m) throw InputError("scheme", "give either --scheme or --m, not both");
  if (!o.scheme && !o.m && !config_sets_shape)
    throw InputError("scheme", "give --scheme 1..4 or --m VALUE (or heterogeneity.weibull_m in --config)");
  if (o.scheme) params = scheme_params(*o.scheme, params);
  if (o.m) params = shape_params(*o.m, params);
  if (o.threads && *o.threads < 0) throw InputError("--threads", "must be >= 1 (0: all cores)");
  validate_options(params, o);
  return params;
}

int resolve_threads(const RunOptions& o, int default_threads) {
  if (o.threads && *o.threads < 0) throw InputError("--threads", "must be >= 1 (0: all cores)");
  return o.threads && *o.threads > 0 ? *o.threads : default_threads;
}

}  // namespace rocksph
