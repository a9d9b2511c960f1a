#pragma once
// Outputs are written to a temporary file beside the target and renamed over it, so an interrupted
// run never leaves a half-written file in place of a good one.
#include <filesystem>
#include <string_view>

namespace rocksph {

// Writes `content` to `path` atomically (creating parent folders). Throws std::runtime_error
// naming the path on failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// Reads a whole file; throws InputError(field, "cannot read PATH") when missing or unreadable.
std::string read_file(const std::filesystem::path& path, const char* field = "file");

}  // namespace rocksph
