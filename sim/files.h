// File checks that never throw: std::filesystem's plain overloads throw filesystem_error for
// paths the system rejects (too long, a NUL byte), which a user's typo or a fuzzer can give; a
// loader then reports "not found" in its own words.
#pragma once

#include <filesystem>
#include <string>
#include <system_error>

namespace forcesim::sim {

inline bool IsRegularFile(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) && !ec;
}

inline bool IsDirectory(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::is_directory(path, ec) && !ec;
}

}  // namespace forcesim::sim