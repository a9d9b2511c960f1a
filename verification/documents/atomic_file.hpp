#pragma once
// Outputs are written to a temporary file beside the target and renamed over it, so an interrupted
// run never leaves a half-written file in place of a good one.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace rocksph {

// Writes `content` to `path` atomically (creating parent folders): into a temporary beside it,
// created exclusively under an unpredictable name (O_EXCL | O_NOFOLLOW: a file or symlink planted
// there is never written through), then renamed over `path`. Throws std::runtime_error naming the
// path on failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// Refuses, as InputError(field, ...), an output file that write_file_atomic could not write: a
// folder in its place, a parent that cannot be made, a folder it cannot create a file in. Called
// before a long computation, so that a bad --out fails in its first second, not after an hour.
void check_can_write_file(const std::filesystem::path& path, const char* field);

// Every file read is bounded: a larger one (or an endless one, /dev/zero) is refused.
constexpr std::size_t kMaxReadBytes = std::size_t{256} << 20;  // 256 MiB

// Reads a whole file; throws InputError(field, "cannot read PATH: why") when missing, unreadable
// (a directory, a read error) or larger than max_bytes.
std::string read_file(const std::filesystem::path& path, const char* field = "file",
                      std::size_t max_bytes = kMaxReadBytes);

}  // namespace rocksph
