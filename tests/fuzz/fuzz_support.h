// Shared by the fuzz harnesses: a scratch file per process for loaders that read paths.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace forcesim::fuzz {

// Writes the input to a file of this process (in /dev/shm when there is one) and returns its path.
inline std::string WriteScratch(const uint8_t* data, size_t size, const std::string& name) {
  static const std::string dir = [] {
    const std::filesystem::path shm("/dev/shm");
    const auto base = std::filesystem::exists(shm) ? shm : std::filesystem::temp_directory_path();
    static const auto d = base / ("forcesim_fuzz_" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(d, ec);
    });
    return d.string();
  }();
  const std::string path = dir + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

}  // namespace forcesim::fuzz
