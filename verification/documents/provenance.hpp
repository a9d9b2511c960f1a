#pragma once
// Where a result came from: build, source revision, machine, threads, time, command line.
// Recorded in every result.json so that a number can be traced back and re-made.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace rocksph {

// Keys: version, git_commit, git_dirty (true/false, or "unknown" outside a git checkout),
// source_dir, compiler, cxx_flags, build_type, fp_flags, compiler_macros, sanitized, libraries
// {eigen, gsl, nlohmann_json, cli11, openssl, openmp}, os, cpu, hardware_threads, threads,
// date_utc, command. cxx_flags are the flags the build passed (cmake/provenance.cmake, from the
// list CMakeLists.txt compiles with); compiler_macros what the compiler itself reports.
// The source folder is $ROCKSPH_SOURCE_DIR when set, else the one the build was configured from; a
// binary not run from its build tree (copied, installed) records source_dir and git_commit as
// "unknown (installed build)" and git_dirty "unknown", and runs no git. "reference" is
// reference_provenance(): the reference folder used, how it was chosen and a digest of its files.
nlohmann::json provenance(int threads, const std::string& command_line);

// Now, as 2026-12-15T21:30:17Z.
std::string utc_now();

// The floating-point environment this build runs with, e.g.
// "-ffp-contract=off, no -ffast-math, FLT_EVAL_METHOD=0, rounding=FE_TONEAREST".
std::string fp_flags();

// The compiler's own account of this translation unit's code generation, from its predefined
// macros: {"__VERSION__": "...", "__clang_version__": "..." (clang only), "__OPTIMIZE__": true,
// "__FAST_MATH__": false, "__FINITE_MATH_ONLY__": 0, "__NO_MATH_ERRNO__": true, "__FMA__": false,
// "__FP_FAST_FMA": false, "__AVX__", "__AVX2__", "__SSE2__", "__FLT_EVAL_METHOD__": 0,
// "__SANITIZE_ADDRESS__", "_OPENMP": 201511, ...}; a flag macro is true when defined. Compiled with
// the same options as the solver (one list for every target), so it speaks for the solver too.
nlohmann::json compiler_macros();

// The command line of this process (from /proc/self/cmdline), shell-quoted where needed.
std::string process_command_line();

// SHA-256 as 64 lowercase hex digits (OpenSSL EVP).
std::string sha256_hex(std::string_view bytes);
// Of a file's contents; InputError("file", "cannot read PATH") when missing.
std::string sha256_file(const std::filesystem::path& path);

}  // namespace rocksph
