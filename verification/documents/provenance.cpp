#include "verification/documents/provenance.hpp"

#include <sys/utsname.h>

#include <array>
#include <cfenv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <thread>

#include "rocksph/build_info.hpp"
#include "solver/params.hpp"
#include "verification/documents/reference_dir.hpp"
#include "verification/documents/sha256.hpp"

namespace rocksph {

namespace {

std::string shell_quote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                        "_-+=./:,@%") == std::string::npos)
    return s;
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

// Runs a shell command, returns its stdout; ok = exit status 0.
std::string capture(const std::string& cmd, bool& ok) {
  ok = false;
  std::string out;
  FILE* f = ::popen(cmd.c_str(), "r");
  if (!f) return out;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) out.append(buf.data(), n);
  int status = ::pclose(f);
  ok = status == 0;
  return out;
}

std::string trim(std::string s) {
  auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string os_description() {
  std::string pretty = "unknown";
  std::ifstream in("/etc/os-release");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("PRETTY_NAME=", 0) == 0) {
      pretty = line.substr(12);
      if (pretty.size() >= 2 && (pretty.front() == '"' || pretty.front() == '\'')) pretty = pretty.substr(1, pretty.size() - 2);
      break;
    }
  }
  struct utsname u {};
  if (::uname(&u) == 0) pretty += std::string(", ") + u.sysname + " " + u.release + " " + u.machine;
  return pretty;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) {
      if (auto pos = line.find(':'); pos != std::string::npos) return trim(line.substr(pos + 1));
    }
  }
  return "unknown";
}

const char* rounding_name() {
  switch (std::fegetround()) {
    case FE_TONEAREST: return "FE_TONEAREST";
    case FE_UPWARD: return "FE_UPWARD";
    case FE_DOWNWARD: return "FE_DOWNWARD";
    case FE_TOWARDZERO: return "FE_TOWARDZERO";
    default: return "unknown";
  }
}

}  // namespace

std::string utc_now() {
  std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string fp_flags() {
  const std::string flags = build::cxx_flags;
  std::string s;
  if (flags.find("-ffp-contract=off") != std::string::npos) s = "-ffp-contract=off";
  else if (flags.find("-ffp-contract=fast") != std::string::npos) s = "-ffp-contract=fast";
  else s = "-ffp-contract default";
#ifdef __FAST_MATH__
  s += ", -ffast-math";
#else
  s += ", no -ffast-math";
#endif
#ifdef __NO_MATH_ERRNO__
  s += ", -fno-math-errno";
#endif
  if (flags.find("-fno-trapping-math") != std::string::npos) s += ", -fno-trapping-math";
  s += ", FLT_EVAL_METHOD=" + std::to_string(__FLT_EVAL_METHOD__);
  s += std::string(", rounding=") + rounding_name();
#ifdef __FP_FAST_FMA
  s += ", hardware FMA available";
#endif
  return s;
}

nlohmann::json compiler_macros() {
  nlohmann::json j;
#ifdef __VERSION__
  j["__VERSION__"] = __VERSION__;
#endif
#ifdef __clang_version__
  j["__clang_version__"] = __clang_version__;
#endif
#if defined(__GNUC__)
  j["__GNUC__"] = std::to_string(__GNUC__) + "." + std::to_string(__GNUC_MINOR__) + "." +
                  std::to_string(__GNUC_PATCHLEVEL__);
#endif
  j["__cplusplus"] = static_cast<long>(__cplusplus);
#define ROCKSPH_FLAG(name, defined_) j[name] = defined_
#ifdef __OPTIMIZE__
  ROCKSPH_FLAG("__OPTIMIZE__", true);
#else
  ROCKSPH_FLAG("__OPTIMIZE__", false);
#endif
#ifdef __FAST_MATH__
  ROCKSPH_FLAG("__FAST_MATH__", true);
#else
  ROCKSPH_FLAG("__FAST_MATH__", false);
#endif
#ifdef __FINITE_MATH_ONLY__
  j["__FINITE_MATH_ONLY__"] = __FINITE_MATH_ONLY__;
#endif
#ifdef __NO_MATH_ERRNO__
  ROCKSPH_FLAG("__NO_MATH_ERRNO__", true);
#else
  ROCKSPH_FLAG("__NO_MATH_ERRNO__", false);
#endif
#ifdef __FMA__
  ROCKSPH_FLAG("__FMA__", true);
#else
  ROCKSPH_FLAG("__FMA__", false);
#endif
#ifdef __FP_FAST_FMA
  ROCKSPH_FLAG("__FP_FAST_FMA", true);
#else
  ROCKSPH_FLAG("__FP_FAST_FMA", false);
#endif
#ifdef __SSE2__
  ROCKSPH_FLAG("__SSE2__", true);
#else
  ROCKSPH_FLAG("__SSE2__", false);
#endif
#ifdef __AVX__
  ROCKSPH_FLAG("__AVX__", true);
#else
  ROCKSPH_FLAG("__AVX__", false);
#endif
#ifdef __AVX2__
  ROCKSPH_FLAG("__AVX2__", true);
#else
  ROCKSPH_FLAG("__AVX2__", false);
#endif
#ifdef __AVX512F__
  ROCKSPH_FLAG("__AVX512F__", true);
#else
  ROCKSPH_FLAG("__AVX512F__", false);
#endif
#if defined(__SANITIZE_ADDRESS__)
  ROCKSPH_FLAG("__SANITIZE_ADDRESS__", true);
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  ROCKSPH_FLAG("__SANITIZE_ADDRESS__", true);
#else
  ROCKSPH_FLAG("__SANITIZE_ADDRESS__", false);
#endif
#else
  ROCKSPH_FLAG("__SANITIZE_ADDRESS__", false);
#endif
#undef ROCKSPH_FLAG
  j["__FLT_EVAL_METHOD__"] = __FLT_EVAL_METHOD__;
#ifdef _OPENMP
  j["_OPENMP"] = _OPENMP;
#endif
  return j;
}

std::string process_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string out;
  std::size_t start = 0;
  while (start < raw.size()) {
    std::size_t end = raw.find('\0', start);
    if (end == std::string::npos) end = raw.size();
    if (!out.empty()) out += ' ';
    out += shell_quote(raw.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

nlohmann::json provenance(int threads, const std::string& command_line) {
  nlohmann::json j;
  j["version"] = build::version;
  // The source tree's git state describes this binary only when it runs from the build tree it was
  // configured in: a copied or installed binary would report whatever that folder holds today.
  const bool from_build_tree = runs_from_build_tree();
  const std::string dir = from_build_tree ? source_dir().string() : std::string();
  j["source_dir"] = from_build_tree ? dir : "unknown (installed build)";
  bool ok = false;
  std::string commit =
      from_build_tree ? trim(capture("git -C " + shell_quote(dir) + " rev-parse HEAD 2>/dev/null", ok)) : std::string();
  if (!from_build_tree) {
    j["git_commit"] = "unknown (installed build)";
    j["git_dirty"] = "unknown";
  } else if (ok && commit.size() == 40) {
    j["git_commit"] = commit;
    std::string status = capture("git -C " + shell_quote(dir) + " status --porcelain 2>/dev/null", ok);
    if (ok) j["git_dirty"] = !trim(status).empty();
    else j["git_dirty"] = "unknown";
  } else {
    j["git_commit"] = "unknown";
    j["git_dirty"] = "unknown";
  }
  j["compiler"] = build::compiler;
  j["cxx_flags"] = build::cxx_flags;
  j["build_type"] = build::build_type;
  j["fp_flags"] = fp_flags();
  j["compiler_macros"] = compiler_macros();
  j["sanitized"] = build::sanitized;
  j["libraries"] = {{"eigen", build::eigen_version},
                    {"gsl", build::gsl_version},
                    {"nlohmann_json", build::nlohmann_json_version},
                    {"cli11", build::cli11_version},
                    {"openssl", build::openssl_version},
#ifdef _OPENMP
                    {"openmp", std::to_string(_OPENMP)}
#else
                    {"openmp", "none"}
#endif
  };
  j["os"] = os_description();
  j["cpu"] = cpu_model();
  j["hardware_threads"] = std::thread::hardware_concurrency();
  j["threads"] = threads;
  j["date_utc"] = utc_now();
  j["command"] = command_line;
  j["reference"] = reference_provenance();
  return j;
}

std::string sha256_hex(std::string_view bytes) {
  Sha256 h;
  h.update(bytes);
  return h.hex();
}

std::string sha256_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("file", "cannot read " + path.string());
  Sha256 h;
  bool ok = true;
  h.update(in, ok);
  if (!ok) throw InputError("file", "failed reading " + path.string());
  return h.hex();
}

}  // namespace rocksph
