#include "models/robot_config/data_files.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace forcesim::robot {
namespace {

namespace fs = std::filesystem;

constexpr const char* kEnvironmentVariable = "ICUB_FORCESIM_DATA_DIR";
constexpr int kParentsSearched = 5;  // <prefix>/lib/python3/dist-packages/<module>/ is four below

bool HoldsModels(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "models", ec);
}

// The file of the program or shared library this function was linked into.
fs::path ThisBinary() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&ThisBinary), &info) == 0 || info.dli_fname == nullptr) return {};
  std::error_code ec;
  const fs::path path = fs::canonical(fs::path(info.dli_fname), ec);
  return ec ? fs::path(info.dli_fname) : path;
}

std::string Canonical(const fs::path& dir) {
  std::error_code ec;
  const fs::path resolved = fs::canonical(dir, ec);
  return (ec ? dir : resolved).string();
}

std::string FindDataDirectory() {
  if (const char* from_environment = std::getenv(kEnvironmentVariable); from_environment && *from_environment) {
    if (!HoldsModels(from_environment))
      throw std::runtime_error(std::string(kEnvironmentVariable) + "=" + from_environment +
                               ": expected the folder that holds the project's models/ and scenarios/");
    return Canonical(from_environment);
  }
  const fs::path binary = ThisBinary();
  fs::path dir = binary.parent_path();
  for (int up = 0; up <= kParentsSearched && !dir.empty(); ++up, dir = dir.parent_path()) {
    const fs::path candidate = dir / "share" / "icub_forcesim";
    if (HoldsModels(candidate)) return Canonical(candidate);
    if (dir == dir.root_path()) break;
  }
  throw std::runtime_error("the project's data (models/, scenarios/) not found: no share/icub_forcesim/ in " +
                           binary.parent_path().string() + " or its parents; set " + kEnvironmentVariable +
                           " to the folder that holds them");
}

}  // namespace

const std::string& DataDirectory() {
  static const std::string dir = FindDataDirectory();
  return dir;
}

std::string ModelsDirectory() {
  static const std::string dir = Canonical(fs::path(DataDirectory()) / "models");
  return dir;
}

std::string ShippedScenariosDirectory() {
  static const std::string dir = Canonical(fs::path(DataDirectory()) / "scenarios");
  return dir;
}

}  // namespace forcesim::robot