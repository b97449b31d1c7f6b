// What the video draws over the robot each frame: a green arrow per true contact force (and per
// pushed link without contacts, its push), a red dot per contact point, and an orange arrow per
// sub-graph whose external wrench the estimator places at a skin contact.
#pragma once

#include <vector>

#include "estimator/eog_data.h"
#include "scenarios/estimator_bridge.h"
#include "sim/offscreen_renderer.h"
#include "sim/truth_frame.h"

namespace forcesim::scenarios {

// estimate and map may be null (no estimator). Arrow length = force / newtons_per_meter [m].
// The estimate's link-frame force is drawn with the truth's link pose (display only).
void BuildForceOverlays(const sim::TruthFrame& truth, const sim::RobotLayout& layout,
                        const estimator::EogData* estimate, const SimEstimatorMap* map, double newtons_per_meter,
                        std::vector<sim::ArrowOverlay>& arrows, std::vector<sim::PointOverlay>& points);

}  // namespace forcesim::scenarios
