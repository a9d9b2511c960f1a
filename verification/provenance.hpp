#pragma once
// Where a result came from: build, source revision, machine, threads, time, command line.
// Recorded in every result.json so that a number can be traced back and re-made.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace rocksph {

// Keys: version, git_commit, git_dirty (true/false, or "unknown" outside a git checkout),
// source_dir, compiler, cxx_flags, build_type, fp_flags, sanitized, libraries {eigen, gsl,
// nlohmann_json, cli11, openssl, openmp}, os, cpu, hardware_threads, threads, date_utc, command.
// The source folder is $ROCKSPH_SOURCE_DIR when set, else the one the build was configured from.
nlohmann::json provenance(int threads, const std::string& command_line);

// Now, as 2026-12-15T21:30:17Z.
std::string utc_now();

// The floating-point environment this build runs with, e.g.
// "-ffp-contract=off, no -ffast-math, FLT_EVAL_METHOD=0, rounding=FE_TONEAREST".
std::string fp_flags();

// The command line of this process (from /proc/self/cmdline), shell-quoted where needed.
std::string process_command_line();

// SHA-256 as 64 lowercase hex digits (OpenSSL EVP).
std::string sha256_hex(std::string_view bytes);
// Of a file's contents; InputError("file", "cannot read PATH") when missing.
std::string sha256_file(const std::filesystem::path& path);

}  // namespace rocksph
