#include "scenarios/session/model_errors.h"

#include "models/robot_config/input_error.h"

namespace forcesim::scenarios::session {

void ApplyModelErrors(const config::EstimatorScenarioSettings& s, const std::string& source,
                      estimator::RobotDescription& description) {
  auto link = [&](const std::string& field, const std::string& name) -> estimator::LinkDescription& {
    const int l = description.FindLink(name);
    if (l < 0) throw robot::InputError(source + ": estimator." + field + "." + name + ": unknown link in " + s.urdf);
    return description.links[l];
  };
  for (const auto& [name, factor] : s.mass_scale) {
    estimator::LinkDescription& l = link("mass_scale", name);
    l.mass *= factor;
    l.inertia_about_com_in_link *= factor;
  }
  for (const auto& [name, shift] : s.com_shift) link("com_shift", name).com_in_link += shift;
  for (const auto& [name, factor] : s.inertia_scale) link("inertia_scale", name).inertia_about_com_in_link *= factor;
}

}  // namespace forcesim::scenarios::session