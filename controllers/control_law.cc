#include "controllers/control_law.h"

#include <algorithm>
#include <stdexcept>

namespace forcesim::controllers {
namespace {

// Constructed on first use, so that registration from other files' static initialisers works
// in any order.
std::map<std::string, ControlLawInfo>& Registry() {
  static std::map<std::string, ControlLawInfo> registry;
  return registry;
}

}  // namespace

bool RegisterControlLaw(const ControlLawInfo& info) {
  if (info.name.empty() || !info.make) throw std::logic_error("RegisterControlLaw: a law needs a name and a factory");
  if (!Registry().emplace(info.name, info).second)
    throw std::logic_error("RegisterControlLaw: control law '" + info.name + "' registered twice");
  return true;
}

const ControlLawInfo* FindControlLaw(const std::string& name) {
  const auto it = Registry().find(name);
  return it == Registry().end() ? nullptr : &it->second;
}

std::vector<std::string> ControlLawNames() {
  std::vector<std::string> names;
  for (const auto& [name, info] : Registry()) names.push_back(name);
  return names;
}

}  // namespace forcesim::controllers
