#include "controllers/control_law.h"

#include <algorithm>
#include <cmath>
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

Eigen::VectorXd GainOf(const ControlLawSetup& setup, const char* name, const std::string& law) {
  const auto it = setup.gains.find(name);
  if (it == setup.gains.end() || it->second.size() != static_cast<Eigen::Index>(setup.joints.size()))
    throw std::invalid_argument(law + ": expected gain " + name + " for each of " +
                                std::to_string(setup.joints.size()) + " joints");
  return it->second;
}

void ControlLaw::SetGain(const std::string& name, const Eigen::VectorXd& values) {
  for (auto& [bound, target] : bound_gains_) {
    if (bound != name) continue;
    if (values.size() != target->size())
      throw std::invalid_argument("SetGain " + name + ": expected " + std::to_string(target->size()) + " values, got " +
                                  std::to_string(values.size()));
    *target = values;  // same size: no allocation
    return;
  }
  throw std::invalid_argument("SetGain: gain '" + name + "' cannot change during a run");
}

Eigen::VectorXi DerivativeSamples(const Eigen::VectorXd& gain, const std::string& law) {
  Eigen::VectorXi samples(gain.size());
  for (Eigen::Index k = 0; k < gain.size(); ++k) {
    samples(k) = static_cast<int>(std::lround(gain(k)));
    if (samples(k) < 1 || std::abs(gain(k) - samples(k)) > 1e-9)
      throw std::invalid_argument(law + ": derivative_samples: expected a whole number >= 1, got " +
                                  std::to_string(gain(k)));
  }
  return samples;
}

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
