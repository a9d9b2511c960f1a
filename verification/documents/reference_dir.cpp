#include "verification/documents/reference_dir.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <cstdlib>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "rocksph/build_info.hpp"
#include "solver/params.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/documents/sha256.hpp"

namespace rocksph {

namespace fs = std::filesystem;

namespace {

std::string& option_value() {
  static std::string v;
  return v;
}

fs::path self_exe() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : p;
}

fs::path absolute_dir(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::canonical(p, ec);
  return ec ? fs::absolute(p, ec) : c;
}

// Whether the text is UTF-8: the JSON documents hold it as a string, and nlohmann::json refuses to
// write one that is not (a raw [json.exception.type_error.316] naming nothing, issue 24).
bool valid_utf8(const std::string& text) {
  try {
    (void)nlohmann::json(text).dump();
    return true;
  } catch (const nlohmann::json::type_error&) {
    return false;
  }
}

// A folder named by the user: it must be one, with a name every output's provenance can hold.
fs::path checked(const std::string& value, const char* field) {
  if (!valid_utf8(value))
    throw InputError(field, "is not valid UTF-8 (the folder's path is written into every output's provenance)");
  std::error_code ec;
  if (!fs::is_directory(value, ec))
    throw InputError(field, value + " is not a folder" + (fs::exists(value, ec) ? "" : " (it does not exist)"));
  return absolute_dir(value);
}

}  // namespace

void set_reference_option(const std::string& dir) { option_value() = dir; }

fs::path source_dir() {
  const char* env = std::getenv("ROCKSPH_SOURCE_DIR");
  if (env && *env) return env;
  return build::source_dir;
}

bool runs_from_build_tree() {
  const char* env = std::getenv("ROCKSPH_SOURCE_DIR");
  if (env && *env) return true;
  const fs::path exe = self_exe();
  if (exe.empty()) return false;
  // Compared as text: an installed binary must not even look into the build tree.
  const fs::path rel = exe.lexically_normal().lexically_relative(fs::path(build::binary_dir).lexically_normal());
  return !rel.empty() && *rel.begin() != "..";
}

ReferenceDir reference_dir() {
  if (!option_value().empty()) return {checked(option_value(), "--reference"), "option"};
  if (const char* env = std::getenv("ROCKSPH_REFERENCE_DIR"); env && *env)
    return {checked(env, "ROCKSPH_REFERENCE_DIR"), "environment"};
  if (const fs::path exe = self_exe(); !exe.empty()) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "rocksph" / "reference";
    std::error_code ec;
    if (fs::is_directory(installed, ec)) return {absolute_dir(installed), "installed"};
  }
  return {absolute_dir(source_dir() / "reference"), "source tree"};
}

std::string reference_digest(const fs::path& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path().lexically_relative(dir).generic_string());
  std::sort(files.begin(), files.end());
  Sha256 h;
  // Each file is streamed, so that one of any size is digested (read whole, a file over the 256 MiB
  // read bound once left the folder "unknown" and the run unverifiable).
  for (const auto& f : files) {
    const fs::path file = dir / f;
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError("reference", "cannot read " + file.string());
    const std::uintmax_t size = fs::file_size(file);
    h.update(f + '\0' + std::to_string(size) + '\0');
    bool ok = true;
    if (h.update(in, ok) != size || !ok) throw InputError("reference", file.string() + " changed or failed while it was read");
  }
  return h.hex();
}

nlohmann::json reference_provenance() {
  ReferenceDir r;
  try {
    r = reference_dir();
  } catch (const std::exception& e) {
    return {{"error", e.what()}};
  }
  static std::mutex mutex;
  static std::map<std::string, nlohmann::json> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(r.path.string());
  if (it == cache.end()) {
    nlohmann::json j = {{"path", r.path.string()}};
    std::error_code ec;
    if (!fs::is_directory(r.path, ec)) {
      j["sha256"] = "none (no such folder)";
      j["files"] = 0;
    } else {
      try {
        j["sha256"] = reference_digest(r.path);
        long n = 0;
        for (const auto& e : fs::recursive_directory_iterator(r.path)) n += e.is_regular_file() ? 1 : 0;
        j["files"] = n;
      } catch (const std::exception& e) {
        j["sha256"] = std::string("unknown (") + e.what() + ")";
      }
    }
    it = cache.emplace(r.path.string(), std::move(j)).first;
  }
  nlohmann::json out = it->second;
  out["chosen_by"] = r.chosen_by;
  return out;
}

}  // namespace rocksph
