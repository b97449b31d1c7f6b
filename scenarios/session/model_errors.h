// The estimator's model errors of a scenario (estimator.mass_scale, com_shift, inertia_scale):
// links of its URDF description perturbed before the EOG model is built, to measure how model
// error shows in the estimates (the real robot's Table 4.1 means of up to 5 N are model error).
#pragma once

#include <string>

#include "estimator/robot_description.h"
#include "scenarios/config/scenario.h"

namespace forcesim::scenarios::session {

// mass_scale multiplies a link's mass and inertia (the same body, denser); com_shift moves its
// centre of mass in the link frame, the inertia about it unchanged; inertia_scale multiplies its
// inertia about the centre of mass. Throws InputError naming `source` and the field for a link
// the description lacks.
void ApplyModelErrors(const config::EstimatorScenarioSettings& settings, const std::string& source,
                      estimator::RobotDescription& description);

}  // namespace forcesim::scenarios::session